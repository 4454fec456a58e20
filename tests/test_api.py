"""The Python interface (polysusp.simulate / predict / equivalent) and the README's examples."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

import polysusp
from polysusp import api
from polysusp.cli import build_parser
from polysusp.cli import main as cli_main
from polysusp.errors import UserError

ROOT = Path(__file__).parents[1]
EXAMPLE = ROOT / "docs" / "examples" / "my_measurement.csv"


# --------------------------------------------------------------------------- package surface

def test_import_stays_cheap_and_exports_the_interface():
    code = ("import sys, polysusp; heavy = [m for m in ('numba', 'xarray', 'scipy') "
            "if m in sys.modules]; assert not heavy, heavy; print(polysusp.__version__)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == polysusp.__version__
    assert polysusp.simulate is api.simulate and polysusp.equivalent is api.equivalent
    assert {"simulate", "predict", "equivalent"} <= set(dir(polysusp))
    with pytest.raises(AttributeError):
        polysusp.no_such_thing  # noqa: B018


def test_predict_is_callable_although_it_is_a_subpackage():
    import polysusp.predict.cli  # noqa: F401  (binds polysusp.predict to the subpackage)

    assert callable(polysusp.predict)
    assert polysusp.predict.read_psd is not None
    with pytest.raises(UserError, match="snakemake -j2 phi_m_map"):
        polysusp.predict(EXAMPLE, phi_m_map="/nonexistent/map.nc")


# --------------------------------------------------------------------------- simulate

def test_simulate_case_name_in_memory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    ds = polysusp.simulate("bi_d2_z0.65", phi=0.45, n=50, strain=0.2, seed=2)
    assert isinstance(ds, xr.Dataset) and ds.sizes["particle"] == 50
    assert list(tmp_path.iterdir()) == []  # the temporary run file is gone
    assert ds.attrs["case"] == "bi_d2_z0.65" and ds.attrs["delta"] == 2.0
    assert ds.attrs["seed"] == 2 and ds.attrs["transient"] == pytest.approx(0.1)
    np.testing.assert_allclose(float(ds.radius.mean()), 1.0)
    after = ds.strain.values >= ds.attrs["transient"] - 1e-9
    assert ds.attrs["eta_r"] == pytest.approx(float(ds.eta_r.values[after].mean()), rel=1e-12)
    assert 0 < ds.attrs["eta_r_err"] < ds.attrs["eta_r"]
    assert ds.attrs["kn_rule"].endswith("StiffnessTuner during the transient")


def test_simulate_radius_array_model_kwargs_and_output(tmp_path):
    a = np.r_[np.full(20, 0.8), np.full(10, 1.4)]
    out = tmp_path / "run.nc"
    ds = polysusp.simulate(a, phi=0.4, strain=0.1, mu=0.5, kn=2.0e4, disp_max=3e-3,
                           sample_interval=0.02, output=out)
    assert ds.attrs["param_mu"] == 0.5 and ds.attrs["param_kn"] == 2.0e4
    assert ds.attrs["param_disp_max"] == 3e-3 and ds.attrs["kn_rule"] == "given"
    assert ds.attrs["radius_source"] == "array" and ds.sizes["time"] == 6
    np.testing.assert_array_equal(ds.radius, a)
    with xr.open_dataset(out) as f:
        xr.testing.assert_identical(f.eta_r, ds.eta_r)
        assert f.attrs["param_mu"] == 0.5
        assert "eta_r" not in f.attrs and "eta_r_err" not in f.attrs  # only the return value
    assert not (tmp_path / "run.nc.ckpt").exists()


def test_strain_zero_gives_the_initial_stress():
    ds = polysusp.simulate("mono", phi=0.3, n=20, strain=0)
    assert ds.sizes["time"] == 1 and ds.attrs["eta_r"] == float(ds.eta_r[0])
    assert np.isnan(ds.attrs["eta_r_err"])


@pytest.mark.parametrize("kwargs, words", [
    ({"frction": 0.5}, ("frction", "mu", "disp_max", "springs")),
    ({"extra": {}}, ("extra",)),
    ({"mu": -1}, ("mu",)),
    ({"springs": "soft"}, ("springs",)),
])
def test_bad_model_kwarg_is_one_line(kwargs, words):
    with pytest.raises(UserError) as exc:
        polysusp.simulate("mono", phi=0.5, n=10, strain=0.1, **kwargs)
    msg = str(exc.value)
    assert "\n" not in msg and all(w in msg for w in words)


@pytest.mark.parametrize("args, kwargs, word", [
    ("bi_2_0.65", {"n": 10}, "case name"),
    ("bi_d2_z0.650", {"n": 10}, "case name"),
    ("bi_d2_z0.65", {}, "n="),
    ("mono_N20", {"n": 10}, "disagrees"),
    ("normal_a0.40", {"n": 10}, "alpha"),
    (np.ones((3, 3)), {}, "1-d"),
    (np.ones(5), {"n": 6}, "disagrees"),
    ("mono", {"n": 10, "phi": 0.8}, "phi"),
    ("mono", {"n": 10, "output": "r.txt"}, ".nc"),
    ("mono", {"n": 10, "threads": 999}, "threads"),
])
def test_bad_arguments_are_one_line(args, kwargs, word):
    kwargs = {"phi": 0.5, "strain": 0.1, **kwargs}
    with pytest.raises(UserError, match=re.escape(word)) as exc:
        polysusp.simulate(args, **kwargs)
    assert "\n" not in str(exc.value)


def test_poly_and_equivalent_cases_are_the_psd_stage_radii():
    from polysusp.psd import equivalent_case, sample_psd
    from polysusp.psd.cases import case_seed

    schema = yaml.safe_load((ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text())
    assert schema["properties"]["psd"]["properties"]["seed"]["default"] == api.PSD_SEED
    a, meta = api.case_radii("normal_a0.20", 50)
    ref = sample_psd("normal", 0.2, 50, seed=case_seed(api.PSD_SEED, "normal_a0.20_N50"))
    np.testing.assert_array_equal(a, ref["radius"].values)
    assert meta["family"] == "normal" and meta["psd_seed"] == ref.attrs["seed"]
    b, meta = api.case_radii("eqbi_lognormal_a0.30_N60")
    np.testing.assert_array_equal(b, equivalent_case("lognormal", 0.3, 60)["radius"].values)
    assert meta["delta"] == pytest.approx(1.82, abs=0.01)  # paper Table 2
    ds = polysusp.simulate("eqbi_normal_a0.20", phi=0.3, n=30, strain=0)
    assert ds.attrs["family"] == "eqbi_normal" and np.unique(ds.radius).size == 2


def test_cli_and_api_build_the_same_run():
    from polysusp.sim.cli import build_spec
    from polysusp.sim.spec import run_spec

    args = build_parser().parse_args(["simulate", "--bidisperse", "2", "0.65", "--n", "40",
                                      "--phi", "0.55", "--strain", "1", "--seed", "1",
                                      "--mu", "0.5", "-o", "x.nc"])
    cli = build_spec(args)
    a, meta = api.case_radii("bi_d2_z0.65", 40)
    mine = run_spec(a, 0.55, 1.0, model={"mu": 0.5}, seed=1, metadata=meta)
    assert cli.fingerprint() == mine.fingerprint()
    assert cli.params == mine.params and cli.transient == mine.transient == 0.5
    assert cli.tune_kn and mine.tune_kn
    assert cli.metadata["kn_rule"] == mine.metadata["kn_rule"]


# --------------------------------------------------------------------------- equivalent

def test_equivalent_matches_psd_and_table2():
    from polysusp.psd import distribution, equivalent_bidisperse

    eq = polysusp.equivalent(alpha=0.2, skewness=0.0)
    assert (eq.delta, eq.zeta) == pytest.approx((1.50, 0.77), abs=0.01)  # Table 2, normal 0.20
    ref = equivalent_bidisperse(0.2, 0.0)
    assert {k: v for k, v in eq.to_dict().items() if k in ref} == ref
    s = distribution("lognormal", 0.2).skewness
    eq = polysusp.equivalent(0.2, s)
    assert (s, eq.delta, eq.zeta) == pytest.approx((0.61, 1.50, 0.65), abs=0.01)  # log-normal
    r = eq.radii(100)
    assert r.size == 100 and r.mean() == pytest.approx(1.0) and r.max() / r.min() == pytest.approx(eq.delta)
    with pytest.raises(UserError, match="alpha"):
        polysusp.equivalent(0.0, 0.0)


# --------------------------------------------------------------------------- predict

@pytest.fixture(scope="module")
def map_file(tmp_path_factory):
    """A small synthetic phi_m map (built as in tests/predict/test_cli.py, fewer nodes)."""
    from polysusp.analysis import synthetic as syn
    from polysusp.analysis.phi_m_map import build_map, write_map

    cases = ["mono"] + [f"bi_d{d:g}_z{z:.2f}" for d in (1.25, 1.5, 2, 3)
                        for z in (0.35, 0.65, 0.85)]
    rheo = syn.rheology(cases=cases, phis=(0.45, 0.5, 0.55, 0.58), n_seeds=2, seed=2)
    path = tmp_path_factory.mktemp("map") / "phi_m_map.nc"
    write_map(build_map(syn.maron_pierce(rheo), rheo), path)
    return path


def test_predict_gives_the_cli_json(map_file, capsys):
    assert cli_main(["predict", "--psd", str(EXAMPLE), "--phi", "0.5", "0.55", "--json",
                     "--map", str(map_file)]) == 0
    cli = json.loads(capsys.readouterr().out)
    res = polysusp.predict(EXAMPLE, phi=[0.5, 0.55], phi_m_map=map_file)
    assert res.to_dict() == cli
    assert res.phi_m == cli["phi_m"] and res.delta == cli["delta"] and len(res.flow) == 2
    one = api.predict(str(EXAMPLE), phi=0.55, phi_m_map=str(map_file))
    assert one.flow[0] == res.flow[1]


def test_predict_without_map_and_from_radii(map_file, capsys):
    assert cli_main(["predict", "--psd", str(EXAMPLE), "--json", "--no-map"]) == 0
    cli = json.loads(capsys.readouterr().out)
    res = polysusp.predict(EXAMPLE, phi_m_map=None)
    assert res.to_dict() == cli and res.phi_m is None and "flow" not in cli
    radii = api.equivalent(0.2, 0.0).radii(200)
    got = polysusp.predict(radii, phi=0.5, phi_m_map=map_file)
    assert (got.delta, got.zeta) == pytest.approx((1.5, 0.77), abs=0.01)
    assert got.radius_unit == "1" and got.flow[0]["eta_r"] > 1


@pytest.mark.parametrize("kwargs, word", [
    ({"phi_m_map": "/nonexistent/map.nc"}, "snakemake -j2 phi_m_map"),
    ({"colour": "red"}, "colour"),
    ({"plot": "x.svg"}, ".pdf"),
])
def test_predict_errors_are_one_line(kwargs, word):
    with pytest.raises(UserError, match=re.escape(word)) as exc:
        polysusp.predict(EXAMPLE, **kwargs)
    assert "\n" not in str(exc.value)


# --------------------------------------------------------------------------- README

def readme_python_blocks() -> list[str]:
    """The ```python blocks of README.md's section ``## Python interface``."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    m = re.search(r"^## Python interface\s*$(.*?)(?=^## |\Z)", text, re.M | re.S)
    assert m, "README.md has no section '## Python interface'"
    return re.findall(r"^```python\n(.*?)^```", m.group(1), re.M | re.S)


def test_readme_examples(tmp_path, monkeypatch, capsys):
    blocks = readme_python_blocks()
    assert len(blocks) >= 2 and any("polysusp.simulate" in b for b in blocks)
    monkeypatch.chdir(tmp_path)
    namespace: dict = {"__name__": "__readme__"}
    for block in blocks:
        exec(compile(block, "README.md", "exec"), namespace)
    printed = capsys.readouterr().out.split()
    assert len(printed) >= 4 and all(np.isfinite(float(v)) for v in printed[:4])
    assert list(tmp_path.iterdir()) == []
