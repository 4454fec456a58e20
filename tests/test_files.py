"""polysusp.files: atomic writes keep the old file on any failure, storage errors and corrupt
inputs become one line naming the file."""

import errno
import io

import numpy as np
import pytest
import xarray as xr

from polysusp import files
from polysusp.errors import UserError, exit_on_user_error


def _dataset():
    return xr.Dataset({"radius": ("particle", np.linspace(0.5, 1.5, 7))})


def test_atomic_write_replaces_and_leaves_no_temporary(tmp_path):
    p = tmp_path / "sub" / "a.txt"
    files.write_text(p, "one")
    files.write_text(p, "two")
    assert p.read_text() == "two"
    assert sorted(x.name for x in p.parent.iterdir()) == ["a.txt"]


def test_temporaries_of_a_killed_writer_are_removed_by_the_next_write(tmp_path):
    p = tmp_path / "fig.png"
    stale = tmp_path / ".fig.png.k1ll3d.tmp"  # what a SIGKILL between create and rename leaves
    stale.write_bytes(b"half")
    other = tmp_path / ".other.png.abc.tmp"  # another file's temporary is not touched
    other.write_bytes(b"x")
    files.write_text(p, "full")
    assert not stale.exists() and other.exists() and p.read_text() == "full"


def test_failed_write_keeps_previous_file(tmp_path):
    p = tmp_path / "ckpt"
    files.write_bytes(p, b"previous")

    def half_then_fail(tmp):
        with open(tmp, "wb") as fh:
            fh.write(b"half")
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError, match="boom"):  # not a storage error: propagates as is
        files.atomic_write(p, half_then_fail)
    assert p.read_bytes() == b"previous"
    assert [x.name for x in tmp_path.iterdir()] == ["ckpt"]


def test_disk_full_is_one_line_naming_the_path(tmp_path):
    p = tmp_path / "run.nc"
    files.write_bytes(p, b"previous")

    def no_space(tmp):
        raise OSError(errno.ENOSPC, "No space left on device")

    with pytest.raises(files.OutputError) as info:
        files.atomic_write(p, no_space)
    msg = str(info.value)
    assert str(p) in msg and "no space left" in msg and "\n" not in msg
    assert isinstance(info.value, UserError)
    assert p.read_bytes() == b"previous"


def test_permission_error_is_one_line():
    err = files.write_error("/nonexistent/y", PermissionError(errno.EACCES, "denied"))
    assert isinstance(err, files.OutputError) and "writable" in str(err)
    assert files.write_error("/nonexistent/y", ValueError("unrelated")) is None


def test_netcdf_round_trip(tmp_path):
    p = tmp_path / "d.nc"
    files.write_netcdf(_dataset(), p)
    back = files.read_netcdf(p, "dataset", variables=("radius",))
    xr.testing.assert_identical(back, _dataset())


@pytest.mark.parametrize("damage", ["truncate", "garble", "empty"])
def test_corrupt_netcdf_is_one_line_with_a_remedy(tmp_path, damage):
    p = tmp_path / "results" / "runs" / "seed~1.nc"
    files.write_netcdf(_dataset(), p)
    data = p.read_bytes()
    if damage == "truncate":
        p.write_bytes(data[: len(data) // 2])
    elif damage == "garble":
        p.write_bytes(data[:8] + bytes(255 - b for b in data[8:]))
    else:
        p.write_bytes(b"")
    with pytest.raises(files.InputFileError) as info:
        files.read_netcdf(p, "run file")
    msg = str(info.value)
    assert msg.startswith(f"run file {p} is truncated or not a netCDF file")
    assert f"rm {p}" in msg and "\n" not in msg


def test_missing_variable_and_missing_file(tmp_path):
    p = tmp_path / "d.nc"
    files.write_netcdf(_dataset(), p)
    with pytest.raises(files.InputFileError, match="no variable 'eta_r'"):
        files.read_netcdf(p, "dataset", variables=("radius", "eta_r"))
    with pytest.raises(files.InputFileError, match="does not exist"):
        files.read_netcdf(tmp_path / "none.nc")


def test_exit_on_user_error_prints_one_line():
    log = io.StringIO()
    with pytest.raises(SystemExit) as info:
        with exit_on_user_error(log):
            raise UserError("bad thing")
    assert info.value.code == "polysusp: error: bad thing"
    assert log.getvalue() == "polysusp: error: bad thing\n"
    with exit_on_user_error(log):  # nothing raised: nothing printed
        pass
    assert log.getvalue().count("\n") == 1


def test_digest_names_each_file_and_changes_with_its_contents(tmp_path):
    import hashlib

    a, b = tmp_path / "src" / "a.py", tmp_path / "src" / "b.py"
    a.parent.mkdir()
    a.write_text("x = 1\n")
    b.write_text("y = 2\n")
    out = tmp_path / "d" / "sources.sha256"
    files.write_digest([a, b], out, root=tmp_path)
    first = out.read_text()
    assert first.splitlines() == [f"{hashlib.sha256(b'x = 1' + bytes([10])).hexdigest()}  src/a.py",
                                  f"{hashlib.sha256(b'y = 2' + bytes([10])).hexdigest()}  src/b.py"]
    files.write_digest([a, b], out, root=tmp_path)
    assert out.read_text() == first
    b.write_text("y = 3\n")
    files.write_digest([a, b], out, root=tmp_path)
    assert out.read_text().splitlines()[0] == first.splitlines()[0]
    assert out.read_text().splitlines()[1] != first.splitlines()[1]
