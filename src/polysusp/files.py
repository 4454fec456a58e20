"""Files of the pipeline: atomic creation, and one clear line when a write or a read fails.

The lowest layer (it imports nothing of polysusp but :mod:`.errors`), used by ``sim``,
``psd``, ``analysis`` and ``figures`` alike.

* :func:`atomic_write` creates a file so that a reader, a crash or a full disk never leaves a
  half-written file under the final name: the previous file (a checkpoint, a run file) stays
  intact until the new one is complete, fsynced and renamed over it.
* A write that fails for lack of space (or permission) raises :class:`OutputError`: one
  sentence naming the path and the cause, what is intact and what to do.
* :func:`write_digest` writes the sha256 of a set of files, one line each: a workflow rule
  declares that one file as input instead of the whole set (the sources of a stage).
* :func:`read_netcdf` loads a netCDF file fully into memory; a missing, truncated or garbled
  file raises :class:`InputFileError` naming the file, what is wrong and how to regenerate it.
"""

from __future__ import annotations

import errno
import os
import shutil
import tempfile
from pathlib import Path

from .errors import UserError

#: below this many free bytes a failed write is attributed to a full disk even when the
#: library that failed (HDF5, matplotlib) did not pass the errno on
NEARLY_FULL_BYTES = 1 << 20


class OutputError(UserError):
    """A file could not be written (no space left, no permission); earlier files are intact."""


class InputFileError(UserError):
    """An input file exists but cannot be read (truncated, garbled, wrong content)."""


def _free_bytes(folder: Path) -> int | None:
    try:
        return shutil.disk_usage(folder).free
    except OSError:
        return None


def write_error(path, exc: BaseException) -> OutputError | None:
    """The :class:`OutputError` for a failed write of ``path``, or ``None`` if ``exc`` is not a
    storage problem (then the original exception should propagate)."""
    path = Path(path)
    code = getattr(exc, "errno", None)
    free = _free_bytes(path.parent)
    if code in (errno.ENOSPC, errno.EDQUOT) or (free is not None and free < NEARLY_FULL_BYTES):
        return OutputError(
            f"could not write {path}: no space left on the device ({free if free is not None else '?'}"
            " bytes free); earlier files are intact: free some space and run the same command again")
    if code in (errno.EACCES, errno.EPERM, errno.EROFS):
        return OutputError(f"could not write {path}: {os.strerror(code)}; make its folder writable "
                           "and run the same command again")
    return None


def atomic_write(path, write) -> Path:
    """Create ``path`` atomically: ``write(tmp)`` fills a temporary file in the same folder,
    which is fsynced and renamed over ``path`` (the rename made durable too). On any error the
    temporary file is removed and ``path`` is untouched; a storage error (disk full, no
    permission) becomes an :class:`OutputError`."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        remove_stale_temporaries(path)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)  # see _temporary_pattern
        os.close(fd)
    except OSError as exc:
        err = write_error(path, exc)
        if err is None:
            raise
        raise err from None
    try:
        write(tmp)
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException as exc:
        if os.path.exists(tmp):
            os.unlink(tmp)
        err = write_error(path, exc) if isinstance(exc, Exception) else None
        if err is None:
            raise
        raise err from None
    try:  # make the rename itself durable
        dfd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(dfd)
        finally:
            os.close(dfd)
    except OSError:
        pass
    return path


def _temporary_pattern(path: Path) -> str:
    return f".{path.name}.*.tmp"


def remove_stale_temporaries(path) -> int:
    """Delete the temporary files that an earlier writer of ``path`` left behind when it was
    killed (SIGKILL, power loss) between creating and renaming them; returns how many.
    One writer per path at a time is assumed, as in the workflow (one job per output)."""
    path = Path(path)
    removed = 0
    for stale in path.parent.glob(_temporary_pattern(path)):
        stale.unlink(missing_ok=True)
        removed += 1
    return removed


def write_bytes(path, data: bytes) -> Path:
    """Atomically write ``data`` to ``path``."""
    return atomic_write(path, lambda tmp: Path(tmp).write_bytes(data))


def write_text(path, text: str) -> Path:
    """Atomically write ``text`` (UTF-8) to ``path``."""
    return write_bytes(path, text.encode("utf-8"))


def write_netcdf(ds, path, **kwargs) -> Path:
    """Atomically write the xarray dataset ``ds`` to ``path`` (netCDF4 engine)."""
    kwargs.setdefault("engine", "netcdf4")
    return atomic_write(path, lambda tmp: ds.to_netcdf(tmp, **kwargs))


def write_digest(paths, out, root=None) -> Path:
    """Write ``out`` atomically: one line ``<sha256>  <path>`` per file of ``paths`` in the
    order given, each path relative to ``root`` when given. The same files with the same
    contents give the same bytes."""
    import hashlib

    lines = []
    for path in map(Path, paths):
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
        name = path.relative_to(root) if root is not None else path
        lines.append(f"{digest}  {name.as_posix()}\n")
    return write_text(out, "".join(lines))


def regenerate_hint(path) -> str:
    """How to get a pipeline file back: delete it and let Snakemake make it again."""
    p = Path(path)
    if "results" in p.parts:
        return f"delete it (rm {p}) and run snakemake again to regenerate it"
    return "replace it with a good copy"


def read_netcdf(path, what: str = "netCDF file", variables=None):
    """Load the netCDF file ``path`` fully into memory (the file is closed afterwards).

    what: how the file is named in errors ("run file", "dataset", ...). variables: names that
    must be present. A missing, truncated or garbled file, or one without ``variables``,
    raises :class:`InputFileError` naming the file, what is wrong and how to regenerate it.
    """
    import xarray as xr

    path = Path(path)
    if not path.is_file():
        raise InputFileError(f"{what} {path} does not exist")
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            ds = ds.load()
    except Exception as exc:  # noqa: BLE001 (HDF5/netCDF report corruption as OSError, ValueError, RuntimeError)
        reason = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise InputFileError(f"{what} {path} is truncated or not a netCDF file ({reason}); "
                             f"{regenerate_hint(path)}") from None
    missing = [v for v in (variables or ()) if v not in ds.variables]
    if missing:
        names = ", ".join(repr(v) for v in missing)
        raise InputFileError(f"{what} {path} has no variable {names} (an incomplete or foreign "
                             f"file); {regenerate_hint(path)}")
    return ds
