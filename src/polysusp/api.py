"""The Python interface: :func:`simulate`, :func:`predict`, :func:`equivalent`.

The command-line tools and these functions are thin wrappers over the same code
(``polysusp simulate`` and :func:`simulate` build the run with
:func:`polysusp.sim.spec.run_spec`; ``polysusp predict`` and :func:`predict` are
:func:`polysusp.predict.prediction.predict`), so a notebook and the command line give the
same numbers::

    import polysusp
    ds = polysusp.simulate("bi_d2_z0.65", phi=0.55, n=100, strain=1.0, seed=1)
    print(ds.attrs["eta_r"], ds.attrs["eta_r_err"])

Units (as in the whole package): lengths in a_ref, the number-mean radius; strain (= time in
1/gammadot) dimensionless; stresses in eta_0 gammadot (eta_r dimensionless); spring constants
in 6 pi eta_0 a_ref gammadot.

This module is the top layer: it may import every stage (psd, sim, stats, predict); only
``polysusp/__init__.py`` refers to it (lazily). ``polysusp.predict`` is the subpackage of
that name, made callable as :func:`predict` (importing any of its modules binds the name).
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from .errors import UserError
from .predict.prediction import DEFAULT_MAP

#: base seed of the size-distribution stage (config ``psd.seed``, schema default): the
#: radii of a sampled case are those ``results/psd/<case>.nc`` holds under the default config
PSD_SEED = 2018

__all__ = ["Equivalent", "equivalent", "predict", "simulate"]


# --------------------------------------------------------------------------- radii of a case

def case_radii(case: str, n: int | None = None) -> tuple[np.ndarray, dict]:
    """(radii [a_ref], run attributes) of the case named ``case`` (:mod:`polysusp.case`
    grammar) with ``n`` particles (default: the name's ``_N`` suffix).

    ``mono``: n radii 1; ``bi_d{delta}_z{zeta}``: :func:`polysusp.psd.bidisperse_radii`;
    ``normal_a{alpha}``/``lognormal_a{alpha}``: the best-fitting sample of
    :func:`polysusp.psd.sample_psd` with the psd stage's defaults and per-case seed;
    ``eqbi_...``: :func:`polysusp.psd.equivalent_case` (analytic alpha and S, as the paper).
    """
    from .case import Case

    c = Case.parse(case)
    if n is not None and c.n is not None and int(n) != c.n:
        raise UserError(f"n={n} disagrees with the case name {case} (N{c.n}); drop one of them")
    n = c.n if n is None else n
    if n is None:
        raise UserError(f"give the number of particles: n=... or an _N suffix ({case}_N500)")
    if isinstance(n, bool) or int(n) != n or int(n) < 2:
        raise UserError(f"n must be an integer >= 2 (got {n!r})")
    n = int(n)
    meta = {"case": c.name, "family": c.family, "radius_source": f"case:{case}"}
    if c.family == "mono":
        return np.ones(n), meta
    if c.family == "bidisperse":
        from .psd import bidisperse_radii

        a, zeta_real = bidisperse_radii(c.delta, c.zeta, n)
        meta.update(delta=float(c.delta), zeta=float(c.zeta), zeta_realised=float(zeta_real))
        return a, meta
    from .psd.cases import case_seed
    from .psd.sampling import N_PARTICLES

    poly = Case(c.poly_family, alpha=c.alpha).with_n(n, N_PARTICLES)
    meta["alpha"] = float(c.alpha)
    if c.equivalent:
        from .psd import equivalent_case

        ds = equivalent_case(c.poly_family, c.alpha, n, source="analytic",
                             case=poly.as_equivalent().name)
        meta.update(delta=float(ds.attrs["delta"]), zeta=float(ds.attrs["zeta_target"]),
                    zeta_realised=float(ds.attrs["zeta"]))
    else:
        from .psd import sample_psd

        seed = case_seed(PSD_SEED, poly.name)
        ds = sample_psd(c.poly_family, c.alpha, n, seed=seed, case=poly.name)
        meta.update(psd_seed=seed, alpha_realised=float(ds.attrs["alpha"]),
                    skewness_realised=float(ds.attrs["skewness"]))
    return np.asarray(ds["radius"].values, dtype=np.float64), meta


def _radii(radii_or_case, n) -> tuple[np.ndarray, dict]:
    if isinstance(radii_or_case, str):
        return case_radii(radii_or_case, n)
    try:
        a = np.asarray(radii_or_case, dtype=np.float64)
    except (TypeError, ValueError):
        raise UserError("radii_or_case must be a case name (e.g. 'bi_d2_z0.65') or an array of "
                        f"radii (got {type(radii_or_case).__name__})") from None
    if a.ndim != 1:
        raise UserError(f"radii must be a 1-d array (got shape {a.shape})")
    if n is not None and int(n) != a.size:
        raise UserError(f"n={n} disagrees with the {a.size} radii given; drop n")
    return a, {"radius_source": "array", "family": "array"}


# --------------------------------------------------------------------------- simulate

def run_average(ds, name: str = "eta_r") -> tuple[float, float, float]:
    """(mean, standard error, degrees of freedom) of the series ``name`` of a run dataset
    after its transient (0 degrees of freedom: the error may not decide anything).

    The interface's one call of the project's time-average estimator
    (:func:`polysusp.stats.time_average`), with the run's ``transient`` attribute and its
    ``strain`` coordinate. A run with fewer than 2 samples after the transient (strain 0)
    gives the mean of what there is, a NaN error and 0 degrees of freedom.
    """
    from .stats import time_average

    values = np.asarray(ds[name].values, dtype=float)
    strain = np.asarray(ds["strain"].values, dtype=float)
    transient = float(ds.attrs.get("transient", 0.0))
    try:
        est = time_average(values, strain, transient)
    except UserError:
        kept = values[(strain >= transient - 1e-9) & np.isfinite(values)]
        return (float(kept.mean()) if kept.size else math.nan), math.nan, 0.0
    return float(est.mean), float(est.err), float(est.dof)


def simulate(radii_or_case, *, phi: float, strain: float, n: int | None = None, seed: int = 1,
             transient: float | None = None, target_error: float | None = None,
             max_strain: float | None = None, sample_interval: float | None = None,
             snapshots: int = 0, output=None, progress: bool = False, threads: int = 1,
             **model):
    """Shear a suspension with LF-DEM and return its run file as an ``xarray.Dataset``.

    radii_or_case: an array of radii [a_ref, the number-mean radius: give radii with mean 1]
        or a case name (``mono``, ``bi_d2_z0.65``, ``normal_a0.20``, ``lognormal_a0.30``,
        ``eqbi_normal_a0.20``, optionally ``_N<n>``; radii as the psd stage makes them).
    phi: volume fraction, in (0, 0.74).
    strain: run length [strain]; 0 gives the stress of the random initial configuration.
    n: number of particles of a case (required unless the name has ``_N<n>``).
    seed: seed of the random initial configuration.
    transient: strain discarded from the averages (default 2, or half a run of <= 2 strain).
    target_error, max_strain: stop once the relative standard error of the mean eta_r is
        <= target_error (checked after ``strain``), at the latest at max_strain [strain].
    sample_interval: strain between samples (default that of ``polysusp simulate``, 0.01).
    snapshots: number of configurations stored in the run (evenly spaced, the last at the end).
    output: also keep the run file there (``.nc``); default: a temporary file, deleted.
    progress: show a progress bar on stderr. threads: numba threads.
    **model: :class:`polysusp.sim.params.ModelParams` fields, e.g. ``mu=0.5`` (friction),
        ``kn`` [6 pi eta_0 a_ref gammadot] (default: polysusp.sim.stiffness.
        initial_stiffness(phi), tuned during the transient), ``disp_max`` [a_ref],
        ``springs``, ``solver``; recorded as run attributes ``param_<name>``.

    Returns the run dataset (loaded into memory; layout in docs/design.md, "Run file":
    series such as ``eta_r``, ``N1``, ``N2``, ``Pi`` [eta_0 gammadot] on ``time`` with
    coordinate ``strain``), with two attributes the file does not hold: ``eta_r`` and
    ``eta_r_err``, ``eta_r_dof``: the time average of eta_r after the transient, its standard
    error and that error's degrees of freedom
    (:func:`run_average`; NaN for strain 0). Bad arguments raise a one-line
    :class:`polysusp.errors.UserError`; numerical failure :class:`polysusp.errors.SimulationError`.
    """
    import xarray as xr

    from .sim.run import run_simulation
    from .sim.spec import run_spec
    from .sim.threads import thread_count

    thread_count(threads)
    a, meta = _radii(radii_or_case, n)
    options = {} if sample_interval is None else {"sample_interval": sample_interval}
    spec = run_spec(a, phi, strain, model=model, transient=transient, metadata=meta,
                    seed=seed, snapshots=snapshots, target_error=target_error,
                    max_strain=max_strain, **options)
    if output is not None:
        out = Path(output)
        if out.suffix != ".nc":
            raise UserError(f"output must end in .nc (got {out}).")
        ds = xr.load_dataset(run_simulation(spec, out, threads=threads, progress=progress))
    else:
        with tempfile.TemporaryDirectory(prefix="polysusp-") as tmp:
            path = run_simulation(spec, Path(tmp) / "run.nc", threads=threads,
                                  progress=progress)
            ds = xr.load_dataset(path)
    ds.attrs["eta_r"], ds.attrs["eta_r_err"], ds.attrs["eta_r_dof"] = run_average(ds, "eta_r")
    return ds


# --------------------------------------------------------------------------- equivalent

@dataclass(frozen=True)
class Equivalent:
    """The statistically equivalent bidisperse system of a size distribution.

    alpha, skewness: the distribution's polydispersity std(a)/<a> and skewness [-];
    delta = a_l/a_s [-]; zeta = phi_l/phi, volume fraction of large particles [-];
    rho: number fraction of large particles [-]; a_l, a_s: large and small radii [a_ref].
    """

    alpha: float
    skewness: float
    delta: float
    zeta: float
    rho: float
    a_l: float
    a_s: float

    def radii(self, n: int) -> np.ndarray:
        """Radii [a_ref] of ``n`` particles of this system (mean exactly 1; the integer number
        of large particles whose volume fraction is closest to zeta)."""
        from .psd import bidisperse_radii

        return bidisperse_radii(self.delta, self.zeta, n)[0]

    def to_dict(self) -> dict:
        """The fields as a plain dict."""
        return asdict(self)


def equivalent(alpha: float, skewness: float) -> Equivalent:
    """The bidisperse system with the same mean, polydispersity ``alpha`` = std(a)/<a> and
    skewness ``skewness`` [-] (Pednekar et al. 2018, eqs. 1-3; Table 2).

    A thin wrapper over :func:`polysusp.psd.equivalent_bidisperse`; radii in a_ref (mean 1).
    UserError when no such system with positive radii exists.
    """
    from .psd import equivalent_bidisperse

    eq = equivalent_bidisperse(alpha, skewness)
    return Equivalent(alpha=float(alpha), skewness=float(skewness),
                      **{k: float(eq[k]) for k in ("delta", "zeta", "rho", "a_l", "a_s")})


# --------------------------------------------------------------------------- predict

def predict(psd, *, phi=None, phi_m_map=DEFAULT_MAP, plot=None, **reader_options):
    """phi_m and the flow curve of a measured size distribution (``polysusp predict``).

    psd: a size-distribution table (what ``polysusp predict --psd FILE`` accepts: an
        instrument export, a radius list, a ``.nc`` radius file) or an array of radii
        (unitless, e.g. in a_ref, or in the length unit ``unit=``).
    phi: a volume fraction or a list of them for eta_r(phi), N2 and Pi [eta_0 gammadot].
    phi_m_map: the campaign's phi_m(delta, zeta) map; a missing file is a one-line
        UserError (``snakemake -j2 phi_m_map`` builds it); None: Desmond-Weeks estimates only.
    plot: also draw the distribution and eta_r(phi) to this .pdf or .png.
    reader_options: size_col, value_col, basis, form, bins, unit, size_kind (the command's
        ``--size-col`` ... options).

    Returns a :class:`polysusp.predict.prediction.Prediction` whose fields are the keys of
    ``polysusp predict --json`` (``.phi_m``, ``.phi_m_err``, ``.delta``, ``.zeta``,
    ``.flow`` ...) and whose ``.to_dict()`` is exactly that JSON object. Radii (mean_radius,
    a_l, a_s) are in ``radius_unit`` (m for tables).
    """
    from .predict.prediction import predict as _predict

    return _predict(psd, phi=phi, phi_m_map=phi_m_map, if_missing="error", plot=plot,
                    **reader_options)
