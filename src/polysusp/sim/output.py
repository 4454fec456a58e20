"""The run file: one netCDF file per simulation (layout: docs/design.md, "Run file").

``build_run_dataset(...)`` assembles the xarray.Dataset, ``write_run_file(ds, path)`` writes it
atomically (temporary name in the same directory, fsync, ``os.replace``), so a partial file is
never taken for a finished one. Units: stresses in eta0 gammadot; per-particle stresslets
``6 pi S`` in eta0 gammadot a_ref^3; lengths in a_ref (the number-mean radius, or the radii as
given in an initial-configuration file). Every variable has CF-style ``units`` and
``long_name``.

What is reproducible: no dates or host names are stored, and everything except the attributes
of :data:`TIMING_ATTRS` (what the run cost: ``cpu_seconds``, ``wall_seconds``, ``n_attempts``,
set by :func:`polysusp.sim.run.run_simulation`) and of :data:`MACHINE_ATTRS` (where that cost
was measured: the processor and the versions of numba and numpy) is a function of the inputs
and the code (``polysusp_version``, ``git_commit``), so two runs of the same inputs, and a
resumed run and an uninterrupted one, give the same file once those attributes are removed
(:func:`without_timing`, what tests and any code comparing run files use); with them the bytes
differ from run to run.
"""

from __future__ import annotations

import platform
import subprocess
from functools import lru_cache
from importlib.metadata import version
from pathlib import Path

import numpy as np
import xarray as xr

from ..version import __version__
from ..files import atomic_write

#: time-series variables: name -> (units, long_name)
SERIES = {
    "eta_r": ("1", "relative viscosity sigma_xy / (eta0 gammadot), solvent included"),
    "N1": ("eta0 gammadot", "first normal stress difference sigma_xx - sigma_yy"),
    "N2": ("eta0 gammadot", "second normal stress difference sigma_yy - sigma_zz"),
    "Pi": ("eta0 gammadot", "particle pressure -(1/3) tr sigma^p"),
    "eta_r_hyd": ("1", "hydrodynamic part of eta_r (includes the solvent 1)"),
    "eta_r_con": ("1", "contact part of eta_r"),
    "N1_hyd": ("eta0 gammadot", "hydrodynamic part of N1"),
    "N1_con": ("eta0 gammadot", "contact part of N1"),
    "N2_hyd": ("eta0 gammadot", "hydrodynamic part of N2"),
    "N2_con": ("eta0 gammadot", "contact part of N2"),
    "Pi_hyd": ("eta0 gammadot", "hydrodynamic part of Pi"),
    "Pi_con": ("eta0 gammadot", "contact part of Pi"),
    "max_overlap": ("1", "largest overlap delta / abar over contacts"),
    "mean_overlap": ("1", "mean overlap delta / abar over contacts"),
    "contact_number": ("1", "contacts per particle, 2 n_contacts / N"),
    "layer_order": ("1", "layer structure factor S_y along the gradient (sim.structure): "
                         "2-3 disordered, > 6 layered"),
    "dt": ("1", "last adaptive time step before the sample, in strain (NaN at the first sample)"),
    "n_steps": ("1", "time steps taken since the start of the run"),
    "kn": ("6 pi eta0 a_ref gammadot", "normal spring constant in force at the sample"),
}

#: run-file attributes (and rheology.nc variables of the same names, per run) that record what a
#: run cost rather than what it computed; they differ between two runs of the same inputs
TIMING_ATTRS = ("cpu_seconds", "wall_seconds", "n_attempts")

#: run-file attributes naming where a run's cost was measured (:func:`machine_attrs`): the
#: same run costs different CPU on different processors and compilers, so a cost compared
#: across run files is compared only where these agree
MACHINE_ATTRS = ("cpu_model", "numba_version", "numpy_version")

#: stresslet components stored per particle (symmetric tensor)
COMPONENTS = ("xx", "xy", "xz", "yy", "yz", "zz")
_IDX = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


def tensor_components(s: np.ndarray) -> np.ndarray:
    """(N, 3, 3) tensors -> (N, 6) components in the order of :data:`COMPONENTS`."""
    s = np.asarray(s)
    return np.stack([s[:, i, j] for i, j in _IDX], axis=1)


@lru_cache(maxsize=1)
def git_commit() -> str:
    """Commit hash of the source tree holding this package (``-dirty`` if modified), or
    ``unknown`` outside a git checkout."""
    here = Path(__file__).resolve().parent
    try:
        rev = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True,
                             text=True, timeout=10, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", "."],
                               cwd=here.parent, capture_output=True, text=True, timeout=10,
                               check=True).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return rev + ("-dirty" if dirty else "")


@lru_cache(maxsize=1)
def machine_attrs() -> dict[str, str]:
    """:data:`MACHINE_ATTRS` of this process: the processor's model name (Linux
    ``/proc/cpuinfo``, else :func:`platform.processor`; ``unknown`` if neither names one) and
    the installed versions of numba and numpy."""
    model = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    model = model or platform.processor() or "unknown"
    return {"cpu_model": model, "numba_version": version("numba"),
            "numpy_version": version("numpy")}


def attr_value(v):
    """Value accepted as a netCDF attribute (bools -> int, None -> 'none', sequences -> arrays)."""
    if v is None:
        return "none"
    if isinstance(v, (bool, np.bool_)):
        return int(v)
    if isinstance(v, (int, float, str, np.integer, np.floating)):
        return v
    if isinstance(v, (list, tuple, np.ndarray)):
        arr = np.asarray(v)
        if arr.dtype.kind in "US":
            return ", ".join(str(e) for e in arr.ravel())
        if arr.dtype.kind == "b":
            arr = arr.astype(np.int8)
        return arr
    return str(v)


def build_run_dataset(*, strain, series: dict, radius, stress_hyd, stress_con, n_avg: int,
                      pair: xr.Dataset | None, snapshot_x, snapshot_strain, attrs: dict
                      ) -> xr.Dataset:
    """Assemble the run Dataset.

    strain (T,): sample strains; series: name -> (T,) arrays (keys of :data:`SERIES`);
    radius (N,) [a_ref]; stress_hyd/stress_con (N, 6): time-averaged 6 pi S after the transient
    [eta0 gammadot a_ref^3]; n_avg: number of samples in that average; pair: the
    :meth:`PairHistogram.result` Dataset (or None); snapshot_x (K, N, 3) [a_ref];
    snapshot_strain (K,); attrs: run attributes (parameters, seed, ...).
    """
    data = {}
    for name, (units, long_name) in SERIES.items():
        values = np.asarray(series[name])
        data[name] = ("time", values, {"units": units, "long_name": long_name})
    comp_attrs = {"units": "eta0 gammadot a_ref3", "n_samples": int(n_avg)}
    data["radius"] = ("particle", np.asarray(radius, dtype=np.float64),
                      {"units": "a_ref", "long_name": "particle radius"})
    data["stress_hyd"] = (("particle", "component"), np.asarray(stress_hyd, dtype=np.float64), {
        **comp_attrs, "long_name": "time-averaged hydrodynamic stresslet 6 pi S^H after the transient"})
    data["stress_con"] = (("particle", "component"), np.asarray(stress_con, dtype=np.float64), {
        **comp_attrs, "long_name": "time-averaged contact stresslet 6 pi S^C after the transient"})
    data["snapshot_x"] = (("snapshot", "particle", "xyz"), np.asarray(snapshot_x, dtype=np.float64),
                          {"units": "a_ref", "long_name": "particle positions (x flow, y gradient, z vorticity)"})
    data["snapshot_strain"] = ("snapshot", np.asarray(snapshot_strain, dtype=np.float64),
                               {"units": "1", "long_name": "strain of the snapshot"})
    ds = xr.Dataset(
        data,
        coords={
            "strain": ("time", np.asarray(strain, dtype=np.float64),
                       {"units": "1", "long_name": "accumulated shear strain (= time * gammadot)"}),
            "component": ("component", np.array(COMPONENTS),
                          {"long_name": "symmetric tensor component (x flow, y gradient, z vorticity)"}),
            "xyz": ("xyz", np.array(["x", "y", "z"]), {"long_name": "Cartesian axis"}),
        },
    )
    if pair is not None:
        ds = xr.merge([ds, pair], combine_attrs="drop_conflicts")
    base = {"title": "polysusp LF-DEM run", "Conventions": "CF-1.8",
            "polysusp_version": __version__, "git_commit": git_commit(), **machine_attrs()}
    ds.attrs = {k: attr_value(v) for k, v in {**base, **attrs}.items()}
    return ds


def without_timing(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` without the attributes and variables named in :data:`TIMING_ATTRS` and
    :data:`MACHINE_ATTRS` (a new Dataset; ``ds`` is unchanged): what must be identical between
    two runs of the same inputs, resumed or not, on any machine, and between datasets
    aggregated from them."""
    drop = TIMING_ATTRS + MACHINE_ATTRS
    out = ds.drop_vars([name for name in drop if name in ds.variables])
    out.attrs = {k: v for k, v in ds.attrs.items() if k not in drop}
    return out


def write_run_file(ds: xr.Dataset, path) -> Path:
    """Write ``ds`` to ``path`` through a temporary file and an atomic rename."""
    encoding = {name: {"zlib": True, "complevel": 4} for name in ds.data_vars
                if ds[name].dtype.kind in "fiu"}
    return atomic_write(path, lambda tmp: ds.to_netcdf(tmp, engine="netcdf4", format="NETCDF4",
                                                       encoding=encoding))
