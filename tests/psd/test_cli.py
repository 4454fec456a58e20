"""``polysusp psd`` commands: outputs and one-line errors."""

import json

import pytest
import xarray as xr

from polysusp.cli import main


def test_sample(tmp_path, capsys):
    out = tmp_path / "s.nc"
    assert main(["psd", "sample", "--family", "lognormal", "--alpha", "0.2", "--n", "200",
                 "--candidates", "30", "--seed", "4", "-o", str(out)]) == 0
    with xr.open_dataset(out) as ds:
        assert ds.radius.dims == ("particle",) and ds.sizes["particle"] == 200
        assert ds.attrs["seed"] == 4 and ds.attrs["family"] == "lognormal"
    assert "lognormal_a0.20_N200" in capsys.readouterr().out


def test_equivalent_json(capsys):
    assert main(["psd", "equivalent", "--alpha", "0.2", "--skewness", "0", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d) == {"rho", "a_l", "a_s", "delta", "zeta"}
    assert d["delta"] == pytest.approx(1.5) and d["rho"] == pytest.approx(0.5)


@pytest.mark.parametrize("argv", [
    ["psd", "sample", "--family", "normal", "--alpha", "0", "-o", "x.nc"],
    ["psd", "sample", "--family", "normal", "--alpha", "0.35", "-o", "x.nc"],
    ["psd", "sample", "--family", "normal", "--alpha", "0.1", "--n", "1", "-o", "x.nc"],
    ["psd", "equivalent", "--alpha", "-1", "--skewness", "0"],
])
def test_user_errors_are_one_line(argv, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("polysusp: error:") and "\n" not in err and "Traceback" not in err


def test_unknown_family_exits_nonzero(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["psd", "sample", "--family", "gamma", "--alpha", "0.1", "-o", "x.nc"])
    assert exc.value.code == 2
    assert "invalid choice" in capsys.readouterr().err
