"""A bad config stops Snakemake before any job with one clear line, a non-zero exit, no output.

Each case applies a small config on top of config/smoke.yaml (campaign cases are added to the
smoke groups, so that every dataset keeps its runs) and runs ``snakemake -n``: a check that is
missing shows up as a dry run that succeeds. The runs are started together (three at a time)
by a module fixture; each case then only inspects its result. A few seeded random
schema-breaking configs go through Snakemake the same way (the fuzzing of the schema and the
campaign expansion itself is in tests/test_fuzz_inputs.py, in-process and much faster).
"""

from __future__ import annotations

import concurrent.futures as cf
import copy
import random
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

pytestmark = pytest.mark.workflow

REPO = Path(__file__).resolve().parents[2]
SMOKE = yaml.safe_load((REPO / "config" / "smoke.yaml").read_text())


def _with_group(group: dict) -> dict:
    """The smoke campaign plus one more group."""
    return {"campaign": {"groups": copy.deepcopy(SMOKE["campaign"]["groups"]) + [group]}}


def _bi(delta, zeta, **extra):
    return _with_group({"name": "bad", "bidisperse": {"delta": [delta], "zeta": [zeta]},
                        "phi": [0.6], **extra})


#: id -> (config applied on top of smoke.yaml, text the error line must contain)
CASES = {
    "unknown-key": ({"simulation": {"n_partciles": 40}}, "simulation.n_partciles"),
    "unknown-section": ({"simulaton": {"n_particles": 40}}, "simulaton"),
    "unknown-group-key": (_with_group({"name": "bad", "mono": True, "phi": [0.6], "phl": 1}),
                          "phl"),
    "wrong-type-int": ({"simulation": {"n_particles": "forty"}}, "simulation.n_particles"),
    "wrong-type-list": ({"simulation": {"seeds": 1}}, "simulation.seeds"),
    "phi-too-large": (_with_group({"name": "bad", "mono": True, "phi": [0.8]}), "phi"),
    "alpha-psd-window": ({"psd": {"cases": {"normal": [0.45]}}}, "psd.cases.normal"),
    "delta-below-1": (_bi(0.5, 0.5), "delta"),
    "zeta-above-1": (_bi(2, 1.5), "zeta"),
    "n-below-2": ({"simulation": {"n_particles": 1}}, "n_particles"),
    "strain-negative": ({"simulation": {"strain": -1}}, "simulation.strain"),
    "transient-longer": ({"simulation": {"strain": 1.0, "transient": 5.0}}, "transient"),
    "transient-longer-group": (_with_group({"name": "bad", "mono": True, "phi": [0.6],
                                            "strain": 0.5, "transient": 1.0}), "transient"),
}

#: cases whose check is missing at config time today (caught later, inside a job, or never
#: as one line): see the reasons
MISSING = {
    "alpha-campaign-window": (
        _with_group({"name": "bad", "normal": {"alpha": [0.6]}, "phi": [0.6]}), "alpha",
        ("campaign alpha beyond the truncation window (normal 0.6 cuts 32 %) is only refused "
        "by polysusp.psd.sampling.sample_psd inside the psd_sample job; "
        "polysusp.analysis.campaign.expand_campaign should apply the psd window check "
        "(psd.max_size_ratio, psd.max_truncated_mass) to campaign alphas at parse time")),
    "alpha-window-narrowed": (
        {"psd": {"max_size_ratio": 1.5}}, "alpha",
        ("psd.max_size_ratio 1.5 makes the smoke alphas impossible (lognormal 0.3 cuts 49 %), "
        "refused only inside the psd_sample job; the schema bounds alpha with the default "
        "window only (common.smk / campaign should check alpha against the configured window)")),
    "n-too-small-mono": (
        {"simulation": {"n_particles": 5}}, "particles",
        ("N = 5 gives a box shorter than 4 a_max; refused only by polysusp.sim.initial inside "
        "the simulate job; expand_campaign should check every job's N with the same rule")),
    "n-too-small-bidisperse": (
        _bi(4, 0.15, n_particles=20), "particles",
        ("N = 20 for delta = 4, zeta = 0.15 (about 146 needed) is refused only inside the "
        "simulate job by polysusp.sim.initial; expand_campaign should check it")),
    "phi-negative-dataset": (
        {"campaign": {"particle_stress": {"phi": -0.6}}}, "phi",
        ("campaign.particle_stress.phi (also pair_distribution.phi, claims.phi) has no bounds in "
         "the schema; the UserError of campaign.format_phi is raised inside the aggregate rules' "
         "input function and ends in an InputFunctionException traceback")),
    "dataset-without-runs": (
        {"campaign": {"groups": [{"name": "bad", "mono": True, "phi": [0.6]}]}}, "campaign",
        ("a campaign without the cases of pair_distribution.nc / particle_stress.nc ends in an "
        "InputFunctionException traceback (ValueError raised by polysusp.analysis.campaign.runs "
        "from the aggregate rules' input function) instead of one 'polysusp: config error' line")),
}


def _random_broken_configs(n: int, seed: int = 7) -> dict:
    """Seeded schema-breaking edits of the smoke config: a wrong type or an unknown key."""
    rng = random.Random(seed)
    flat = [("simulation", k) for k in SMOKE["simulation"]] + [("psd", k) for k in SMOKE["psd"]]
    out = {}
    for i in range(n):
        section, key = rng.choice(flat)
        if rng.random() < 0.5:
            value = SMOKE[section][key]
            bad = "x" if isinstance(value, (int, float, list)) else 3.5
            out[f"random-{i}-type-{section}.{key}"] = ({section: {key: bad}}, f"{section}.{key}")
        else:
            junk = "".join(rng.choice("abcdefgh_") for _ in range(8))
            out[f"random-{i}-key-{section}.{junk}"] = ({section: {junk: 1}}, junk)
    return out


RANDOM = _random_broken_configs(2)
#: checks that were missing when the test was written and have since been added
FIXED = ("alpha-campaign-window", "alpha-window-narrowed", "n-too-small-mono",
         "n-too-small-bidisperse", "phi-negative-dataset", "dataset-without-runs")
CASES.update({k: MISSING.pop(k)[:2] for k in FIXED})
ALL = {**CASES, **RANDOM, **{k: v[:2] for k, v in MISSING.items()}}


def _dry_run(workdir: Path, override: dict) -> subprocess.CompletedProcess:
    workdir.mkdir(parents=True)
    cfg = workdir / "bad.yaml"
    cfg.write_text(yaml.safe_dump(override, sort_keys=False))
    cmd = [sys.executable, "-m", "snakemake", "-n", "--snakefile", str(REPO / "Snakefile"),
           "--directory", str(workdir), "--cores", "1", "--nocolor",
           "--configfile", str(REPO / "config" / "smoke.yaml"), str(cfg)]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=300, check=False)


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    root = tmp_path_factory.mktemp("bad_config")
    with cf.ThreadPoolExecutor(3) as pool:
        futures = {name: pool.submit(_dry_run, root / name, cfg) for name, (cfg, _) in ALL.items()}
        return {name: (f.result(), root / name) for name, f in futures.items()}


def _check(results, name):
    proc, workdir = results[name]
    needle = ALL[name][1]
    text = proc.stdout + proc.stderr
    errors = [ln for ln in text.splitlines() if ln.startswith("polysusp: config error:")]
    assert proc.returncode != 0, f"{name}: Snakemake accepted the config:\n{text[-1500:]}"
    assert proc.returncode == 2, text[-1500:]
    assert "Traceback" not in text and "Exception" not in text, text[-1500:]
    assert len(errors) == 1, text[-1500:]
    assert needle in errors[0], errors[0]
    assert not (workdir / "results").exists()


@pytest.mark.parametrize("name", list(CASES) + list(RANDOM))
def test_bad_config_one_line_error(results, name):
    _check(results, name)


if MISSING:  # every known missing check has been added (FIXED); new ones go into MISSING
    @pytest.mark.parametrize(
        "name",
        [pytest.param(k, marks=pytest.mark.xfail(strict=True, reason=v[2]))
         for k, v in MISSING.items()],
    )
    def test_bad_config_check_missing(results, name):
        _check(results, name)
