"""Maron-Pierce fits eta_r = (1 - phi/phi_m)^-2 per case, and the phi/phi_m collapse.

Method (Maron & Pierce 1956; Pednekar et al. 2018 Eq. 1):

1. start value: eta_r^{-1/2} = 1 - phi/phi_m is linear in phi; a weighted least-squares line
   through (0, 1) (weights from the propagated errors) gives 1/phi_m;
2. weighted nonlinear least squares of eta_r itself (``scipy.optimize.curve_fit`` with
   ``sigma`` = standard errors, ``absolute_sigma=True``, phi_m > max phi). The reported
   ``phi_m_err`` is the square root of the covariance from the stated errors (not rescaled
   by chi2_red; ``chi2_red`` = chi^2 / (n - 1) tells whether the form and the errors agree).
   Its degrees of freedom ``phi_m_dof`` are the Welch-Satterthwaite combination of the
   points' (``eta_r_dof``), each weighted by its share J_i / sigma_i of the fit (J the
   derivative of the model by phi_m): 0 if a point that enters has none. A point whose
   error may not decide (``eta_r_dof`` 0: too few independent samples, or one seed at
   phi >= 0.58, :mod:`polysusp.stats`) is left out of the case's fits when at least
   ``min_points`` decidable points remain (:func:`fit_points`), so that one such point does
   not take the degrees of freedom of a fit whose other points are sound; otherwise every
   point enters and the fit has 0 degrees of freedom.

For the normal stresses and the particle pressure the same singular form with a free
amplitude, ``|X| = A (1 - phi/phi_m)^-2``, is fitted the same way (start from the line
|X|^{-1/2} = A^{-1/2} (1 - phi/phi_m)). Points with non-finite values are dropped; if no
usable errors remain the fit is unweighted and the errors come from the residuals.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import xarray as xr
from scipy.optimize import OptimizeWarning, curve_fit

from ..errors import UserError
from ..stats import welch_dof
from . import select

#: observables fitted with a free amplitude (sign folded away: N2 < 0, Pi > 0)
AMPLITUDE_FITS = ("N2", "Pi")


@dataclass(frozen=True)
class FitResult:
    """phi_m [1], its standard error, amplitude (1 for eta_r), chi2_red, points used."""

    phi_m: float
    phi_m_err: float
    amp: float
    amp_err: float
    chi2_red: float
    n_points: int
    weighted: bool


NAN_FIT = FitResult(np.nan, np.nan, np.nan, np.nan, np.nan, 0, False)


def maron_pierce(phi, phi_m, amp: float = 1.0):
    """A (1 - phi/phi_m)^-2 (NaN for phi >= phi_m)."""
    phi = np.asarray(phi, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        x = 1.0 - phi / phi_m
        return np.where(x > 0, amp / np.where(x > 0, x, 1.0) ** 2, np.nan)


def _clean(phi, y, err):
    phi, y, err = (np.asarray(v, float) for v in (phi, y, err))
    ok = np.isfinite(phi) & np.isfinite(y) & (y > 0)
    phi, y, err = phi[ok], y[ok], err[ok]
    weighted = bool(phi.size) and bool(np.all(np.isfinite(err) & (err > 0)))
    return phi, y, (err if weighted else None), weighted


def fit_maron_pierce(phi, eta, err, min_points: int = 3) -> FitResult:
    """Fit eta_r = (1 - phi/phi_m)^-2 (one parameter). NaN result if too few points."""
    phi, eta, err, weighted = _clean(phi, eta, err)
    if phi.size < max(min_points, 2):
        return _fit_fail(phi.size, weighted)
    y = eta**-0.5
    sy = 0.5 * eta**-1.5 * err if weighted else np.ones_like(y)
    w = 1.0 / sy**2
    k = np.sum(w * phi * (1.0 - y)) / np.sum(w * phi**2)  # 1 - y = k phi, k = 1/phi_m
    lo = phi.max() * (1.0 + 1e-9)
    p0 = min(max(1.0 / k if k > 0 else 2 * lo, lo * 1.001), 0.999)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", OptimizeWarning)
            popt, pcov = curve_fit(lambda p, m: maron_pierce(p, m), phi, eta, p0=[p0],
                                   sigma=err, absolute_sigma=weighted, bounds=([lo], [1.0]))
    except (RuntimeError, ValueError):
        return _fit_fail(phi.size, weighted)
    model = maron_pierce(phi, popt[0])
    res = (eta - model) / (err if weighted else 1.0)
    dof = phi.size - 1
    chi2 = float(np.sum(res**2) / dof) if weighted else np.nan
    return FitResult(float(popt[0]), float(np.sqrt(pcov[0, 0])), 1.0, 0.0, chi2,
                     int(phi.size), weighted)


def fit_amplitude_form(phi, y, err, min_points: int = 3) -> FitResult:
    """Fit |y| = A (1 - phi/phi_m)^-2 (two parameters A, phi_m). NaN if too few points."""
    phi = np.asarray(phi, float)
    y = np.abs(np.asarray(y, float))
    phi, y, err, weighted = _clean(phi, y, err)
    if phi.size < max(min_points, 3):
        return _fit_fail(phi.size, weighted)
    z = y**-0.5
    sz = 0.5 * y**-1.5 * err if weighted else np.ones_like(z)
    c1, c0 = np.polyfit(phi, z, 1, w=1.0 / sz)
    lo = phi.max() * (1.0 + 1e-9)
    pm0 = -c0 / c1 if c1 < 0 and c0 > 0 else 1.1 * lo
    pm0 = min(max(pm0, lo * 1.001), 1.5)
    a0 = float(np.median(y * (1.0 - phi / pm0) ** 2))
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", OptimizeWarning)
            popt, pcov = curve_fit(lambda p, m, a: maron_pierce(p, m, a), phi, y, p0=[pm0, a0],
                                   sigma=err, absolute_sigma=weighted,
                                   bounds=([lo, 0.0], [1.5, np.inf]))
    except (RuntimeError, ValueError):
        return _fit_fail(phi.size, weighted)
    model = maron_pierce(phi, *popt)
    dof = phi.size - 2
    chi2 = float(np.sum(((y - model) / err) ** 2) / dof) if weighted and dof > 0 else np.nan
    perr = np.sqrt(np.diag(pcov))
    return FitResult(float(popt[0]), float(perr[0]), float(popt[1]), float(perr[1]), chi2,
                     int(phi.size), weighted)


def _fit_fail(n: int, weighted: bool) -> FitResult:
    return FitResult(np.nan, np.nan, np.nan, np.nan, np.nan, int(n), weighted)


def collapse_residuals(rheo: xr.Dataset, phi_m: xr.DataArray) -> xr.DataArray:
    """ln eta_r - ln MP(phi/phi_m) on the (case, phi) grid (NaN where no data or no fit)."""
    model = maron_pierce(rheo["phi"].values[None, :], phi_m.values[:, None])
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.log(rheo["eta_r"].values) - np.log(model)
    r = np.where(rheo["mask"].values, r, np.nan)
    return xr.DataArray(r, dims=("case", "phi"), coords={"case": rheo["case"], "phi": rheo["phi"]},
                        attrs={"units": "1", "long_name": "ln eta_r - ln (1 - phi/phi_m)^-2"})


def phi_m_dof(phi, err, dof, phi_m: float) -> float:
    """Degrees of freedom of the Maron-Pierce phi_m fitted to points at ``phi`` with standard
    errors ``err`` and degrees of freedom ``dof`` (module docstring, item 2)."""
    phi, err, dof = (np.asarray(v, float) for v in (phi, err, dof))
    if not np.isfinite(phi_m) or phi.size == 0:
        return 0.0
    jac = 2.0 * (1.0 - phi / phi_m) ** -3 * phi / phi_m**2
    return welch_dof(jac / err, dof)


def fit_points(mask, eta, dof, min_points: int = 3) -> np.ndarray:
    """Which points of one case enter its fits: those of ``mask`` with a positive finite
    ``eta``, and of these only the decidable ones (``dof`` >= 1) if at least ``min_points``
    of them remain (module docstring, item 2); ``dof`` None: all of them."""
    ok = np.asarray(mask, bool) & np.isfinite(eta) & (np.asarray(eta, float) > 0)
    if dof is None:
        return ok
    decidable = ok & (np.asarray(dof, float) >= 1.0)
    return decidable if decidable.sum() >= min_points else ok


def fit_rheology(rheo: xr.Dataset, min_points: int = 3, source: str = "rheology dataset"
                 ) -> xr.Dataset:
    """Per-case fits of the rheology dataset -> dataset on ``case`` (docs/design.md).

    Variables: phi_m, phi_m_err, chi2_red, n_points (eta_r), the same with suffix ``_N2`` and
    ``_Pi`` plus ``amp_<X>`` / ``amp_<X>_err``, ``rms_log_residual`` per case. Attribute
    ``collapse_rms_log_residual``: RMS of ln eta_r - ln MP(phi/phi_m) over all fitted
    (case, phi) points (the spread of the phi/phi_m collapse).
    """
    if "eta_r" not in rheo or "mask" not in rheo:
        raise UserError("rheology dataset lacks eta_r or mask; build it with polysusp aggregate")
    cases = rheo["case"].values
    phi = rheo["phi"].values
    out: dict[str, np.ndarray] = {}

    def put(key, i, val, n):
        out.setdefault(key, np.full(n, np.nan))[i] = val

    n = len(cases)
    for i, c in enumerate(cases):
        sel = rheo.sel(case=c)
        dof = sel["eta_r_dof"].values if "eta_r_dof" in sel else None
        m = fit_points(sel["mask"].values, sel["eta_r"].values, dof, min_points)
        f = fit_maron_pierce(phi[m], sel["eta_r"].values[m], sel["eta_r_err"].values[m],
                             min_points)
        put("phi_m", i, f.phi_m, n)
        put("phi_m_err", i, f.phi_m_err, n)
        if dof is not None:
            put("phi_m_dof", i, phi_m_dof(phi[m], sel["eta_r_err"].values[m], dof[m],
                                          f.phi_m), n)
        put("chi2_red", i, f.chi2_red, n)
        put("n_points", i, f.n_points, n)
        for name in AMPLITUDE_FITS:
            g = fit_amplitude_form(phi[m], sel[name].values[m], sel[name + "_err"].values[m],
                                   min_points)
            put(f"phi_m_{name}", i, g.phi_m, n)
            put(f"phi_m_{name}_err", i, g.phi_m_err, n)
            put(f"amp_{name}", i, g.amp, n)
            put(f"amp_{name}_err", i, g.amp_err, n)
            put(f"chi2_red_{name}", i, g.chi2_red, n)
    long = {"phi_m": "Maron-Pierce jamming fraction from eta_r",
            "phi_m_err": "standard error of phi_m", "chi2_red": "reduced chi^2 of the eta_r fit",
            "phi_m_dof": "degrees of freedom of phi_m_err (0: may not decide a verdict)",
            "n_points": "number of phi values fitted (decidable ones, fit_points)"}
    for name in AMPLITUDE_FITS:
        long[f"phi_m_{name}"] = f"jamming fraction from |{name}| = A (1 - phi/phi_m)^-2"
        long[f"phi_m_{name}_err"] = f"standard error of phi_m_{name}"
        long[f"amp_{name}"] = f"amplitude A of the |{name}| fit"
        long[f"amp_{name}_err"] = f"standard error of amp_{name}"
        long[f"chi2_red_{name}"] = f"reduced chi^2 of the |{name}| fit"
    data = {}
    for k, v in out.items():
        units = "eta0 gammadot" if k.startswith("amp_") else "1"
        arr = v.astype(int) if k == "n_points" else v
        data[k] = xr.Variable(("case",), arr, {"units": units, "long_name": long[k]})
    ds = xr.Dataset(data, coords={"case": cases, **select.case_coordinates(rheo)})
    res = collapse_residuals(rheo, ds["phi_m"])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        rms_case = np.sqrt(np.nanmean(res.values**2, axis=1))
    ds["rms_log_residual"] = xr.Variable(("case",), rms_case, {
        "units": "1", "long_name": "RMS of ln eta_r - ln MP(phi/phi_m) over the case's points"})
    finite = res.values[np.isfinite(res.values)]
    ds.attrs = {
        "method": __doc__.split("\n\n")[1].replace("\n", " "),
        "collapse_rms_log_residual": float(np.sqrt(np.mean(finite**2))) if finite.size else np.nan,
        "collapse_n_points": int(finite.size),
        "tier": rheo.attrs.get("tier", "unknown"),
        "provenance": f"fitted from {source}",
    }
    return ds


def write_fits(ds: xr.Dataset, nc_path: str, csv_path: str) -> None:
    """Write the fit dataset to netCDF and CSV (one row per case)."""
    from ..files import write_netcdf, write_text

    write_netcdf(ds, nc_path)
    write_text(csv_path, ds.to_dataframe().to_csv(float_format="%.6g"))
