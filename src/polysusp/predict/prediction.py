"""One prediction from one size distribution: what ``polysusp predict`` prints, as a value.

:func:`predict` reads the distribution (a table, radius list or ``.nc`` file; or radii given
directly), computes the estimates of :mod:`.estimates` with the phi_m map, the flow curve at
the requested volume fractions and, optionally, draws the figure; it returns a
:class:`Prediction`, whose :meth:`Prediction.to_dict` is exactly the object of
``polysusp predict --json`` (the command is a thin wrapper over this function).

Units: radii in ``radius_unit`` (m for tables, the input's unit for unitless radii); phi_m,
alpha, S dimensionless; N2 and Pi in eta_0 gammadot.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np

from ..errors import UserError

#: where the workflow writes the phi_m(delta, zeta) map (``snakemake -j2 phi_m_map``)
DEFAULT_MAP = "results/fits/phi_m_map.nc"
#: options of :func:`polysusp.predict.reader.read_table` (the ``--size-col`` ... options)
READER_OPTIONS = ("size_col", "value_col", "basis", "form", "bins", "unit", "size_kind")
#: what a missing map file does: raise a UserError, or add a note and go on without the map
IF_MISSING = ("error", "note")


@dataclass(frozen=True)
class Prediction:
    """phi_m estimates and flow curve of one size distribution (keys of ``--json``).

    mean_radius, a_l, a_s [radius_unit]: number-mean radius and the equivalent bidisperse
    radii; alpha, skewness (and their binning errors): number-weighted moments of the radius;
    delta = a_l/a_s, zeta = phi_l/phi, rho: the statistically equivalent bidisperse system;
    phi_m, phi_m_err: ours, from the map (None without one); phi_m_desmond_weeks,
    phi_m_friction_scaled: the other two estimates; desmond_weeks_in_range,
    binning_bound_holds: validity flags; input: how the file was read; map: the map's file,
    tier and error parts (None without a map); flow: one dict per phi (eta_r, eta_r_low,
    eta_r_high, N2, Pi [eta_0 gammadot], note), None when no phi was asked for; notes: lines
    of advice; plot: the figure written, or None.
    """

    mean_radius: float
    radius_unit: str
    alpha: float
    skewness: float
    alpha_binning_err: float
    skewness_binning_err: float
    delta: float
    zeta: float
    rho: float
    a_l: float
    a_s: float
    phi_m_desmond_weeks: float
    desmond_weeks_in_range: bool
    binning_bound_holds: bool
    input: dict
    phi_m: float | None
    phi_m_err: float | None
    phi_m_friction_scaled: float | None
    map: dict | None
    flow: list | None = None
    notes: tuple = ()
    plot: str | None = None

    def result(self) -> dict:
        """The fields as a dict in the JSON's order, values as computed (NaN kept); ``flow``
        and ``plot`` only when present, as the command prints them."""
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d["notes"] = list(self.notes)
        for key in ("flow", "plot"):
            if d[key] is None:
                del d[key]
        return d

    def to_dict(self) -> dict:
        """Exactly the object ``polysusp predict --json`` prints (NaN and inf as None)."""
        from .report import _clean

        return _clean(self.result())


def _read(psd, options: dict):
    """The :class:`~.reader.PSD` of a path, a PSD, or an array of radii."""
    from .reader import PSD, _radius_list, read_psd

    unknown = sorted(set(options) - set(READER_OPTIONS))
    if unknown:
        raise UserError(f"unknown size-distribution option {', '.join(map(repr, unknown))}; "
                        f"valid ones: {', '.join(READER_OPTIONS)}")
    if isinstance(psd, PSD):
        return psd
    if isinstance(psd, (str, Path)):
        return read_psd(psd, **options)
    extra = sorted(set(options) - {"unit", "size_kind"})
    if extra:
        raise UserError(f"radii given as an array take only the options unit and size_kind "
                        f"(got {', '.join(extra)})")
    try:
        values = np.asarray(psd, dtype=float)
    except (TypeError, ValueError):
        raise UserError("the size distribution must be a file path or an array of radii "
                        f"(got {type(psd).__name__})") from None
    if values.ndim != 1:
        raise UserError(f"radii must be a 1-d array (got shape {values.shape})")
    return _radius_list([float(v) for v in values], "radius", options.get("unit"),
                        options.get("size_kind"), "<array>")


def _phi_list(phi):
    if phi is None:
        return None
    phis = [float(p) for p in np.atleast_1d(np.asarray(phi, dtype=float))]
    return phis or None


def predict(psd, *, phi=None, phi_m_map=DEFAULT_MAP, if_missing: str = "error", plot=None,
            **reader_options) -> Prediction:
    """phi_m and the flow curve of the size distribution ``psd`` (module docstring).

    psd: a file (table, radius list or ``.nc`` radius file, as ``--psd``), a
    :class:`~.reader.PSD`, or an array of radii (``unit=`` names their length unit; without
    it they are unitless, e.g. in a_ref). phi: one volume fraction or several (None: no
    flow curve). phi_m_map: the map file, or None for the Desmond-Weeks estimates only;
    if_missing: ``"error"`` (one-line UserError naming the command that builds it) or
    ``"note"`` (go on without the map, as the command does). plot: a .pdf/.png file for the
    figure. reader_options: :data:`READER_OPTIONS` (``--size-col`` ...).
    """
    from .estimates import estimate, flow_curve

    if if_missing not in IF_MISSING:
        raise UserError(f"if_missing must be one of {', '.join(IF_MISSING)}, got {if_missing!r}")
    if plot and not str(plot).endswith((".pdf", ".png")):
        raise UserError(f"plot file {plot} must end in .pdf or .png")
    dist = _read(psd, reader_options)
    notes = []
    phi_map, attrs = None, {}
    if phi_m_map is not None:
        if Path(phi_m_map).exists():
            from ..analysis.phi_m_map import PhiMMap, read_map

            ds = read_map(phi_m_map)
            phi_map = PhiMMap.from_dataset(ds)
            attrs = {**ds.attrs, "file": str(phi_m_map)}
        elif if_missing == "error":
            raise UserError(f"no phi_m map at {phi_m_map}: build it with `snakemake -j2 "
                            "phi_m_map`, or give another map file (phi_m_map=None: the "
                            "Desmond-Weeks estimates only)")
        else:
            notes.append(f"no phi_m map at {phi_m_map}: build it with `snakemake -j2 phi_m_map` "
                         "(or give --map FILE); showing the Desmond-Weeks estimates only")
    result = estimate(dist, phi_map, attrs)
    if not result["desmond_weeks_in_range"]:
        notes.append(f"alpha = {result['alpha']:.3f} is beyond the polydispersities (<= 0.4) "
                     "of the Desmond-Weeks fit")
    if not result["binning_bound_holds"]:
        notes.append("the size classes are wider than 1.3 standard deviations of ln a: the "
                     "binning errors are not bounds there; export finer classes")
    phis = _phi_list(phi)
    if phis:
        result["flow"] = flow_curve(result, phis)
    result["notes"] = tuple(notes)
    if plot:
        from . import report

        report.plot(dist, result, plot)
        result["plot"] = str(plot)
    return Prediction(**result)
