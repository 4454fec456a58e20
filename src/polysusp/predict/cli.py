"""``polysusp predict --psd FILE [--phi ...] [--json] [--plot FILE.pdf]``: a thin wrapper over
:func:`polysusp.predict.prediction.predict` (also :func:`polysusp.predict` of the Python
interface); a missing map file is a note there, not an error."""

from __future__ import annotations

import argparse

from .prediction import DEFAULT_MAP
from .reader import BASES, BINS, FORMS, SIZE_KINDS

DESCRIPTION = """\
phi_m and the viscosity curve of a suspension from its measured particle size distribution.

Accepted inputs (--psd FILE):
  * a CSV / TSV / semicolon table exported by a particle sizer: one size column and one
    value column, any preamble lines before the header are skipped. Read from the header
    (options override it):
      size      diameter, or radius if the header says radius; unit in brackets
                (nm, um/µm, mm, cm, m), e.g. "Size Classes (um)", "Diameter (µm)"
      basis     volume ("Volume", q3, Q3), mass ("Mass", "Weight", wt; = volume for one
                density) or number ("Number", "Count", q0, Q0); required via --basis when
                the header does not say
      form      frequency (% or fraction per class; default), cumulative ("Cum", "Under",
                "Over", "Passing", Q3, Q0; undersize or oversize), density-log (per log10
                size: dQ/dlog x, q3lg), density-linear (per unit size: %/um)
      bins      edges: n+1 sizes are class edges and row i's value lies between the sizes
                of rows i and i+1, the last value empty or 0 (Malvern exports); centres:
                each size is a class centre; auto (default): edges if the last value is
                empty or 0, else centres. Cumulative values are read at the edges.
  * a table with a single column: a list of particle radii (or diameters if its header
    says diameter or size), one particle each;
  * a .nc radius file from `polysusp psd sample`.
Volume- and mass-based values become number weights w_i = V_i / a_i^3 (a_i the class's
geometric centre); the moments alpha (std/mean of the radius) and S are number-weighted.

phi_m estimates: ours (the campaign's phi_m(delta, zeta) map of Maron-Pierce fits, at the
equivalent bidisperse system), Desmond & Weeks 2014 (frictionless random close packing,
0.634 + 0.0658 alpha + 0.0857 S alpha^2) and friction-scaled (Desmond-Weeks times our
monodisperse phi_m / 0.634). eta_r = (1 - phi/phi_m)^-2; N2 = -A_N2 (1 - phi/phi_m)^-2,
Pi = A_Pi (1 - phi/phi_m)^-2 in units of eta_0 gammadot, amplitudes pooled over the map's
cases. Without a map file: `snakemake -j2 phi_m_map` builds one."""


def _run(args) -> int:
    from . import report
    from .prediction import predict

    opts = {k: getattr(args, k) for k in ("size_col", "value_col", "basis", "form", "unit",
                                         "size_kind") if getattr(args, k) is not None}
    result = predict(args.psd, phi=args.phi, phi_m_map=None if args.no_map else args.map,
                     if_missing="note", plot=args.plot, bins=args.bins, **opts)
    print(report.to_json(result.to_dict()) if args.json else report.table(result.result()))
    return 0


def register(subparsers) -> None:
    """Add ``predict``."""
    p = subparsers.add_parser("predict", help="phi_m and eta_r(phi) from a measured size distribution",
                              description=DESCRIPTION,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--psd", required=True, help="size-distribution table, radius list or .nc file")
    p.add_argument("--size-col", help="size column (header text or 0-based index)")
    p.add_argument("--value-col", help="value column (header text or 0-based index)")
    p.add_argument("--basis", choices=BASES, help="what the values count (default: from the header)")
    p.add_argument("--form", choices=FORMS, help="frequency, cumulative or density (default: header)")
    p.add_argument("--bins", choices=BINS, default="auto", help="sizes are class edges or centres")
    p.add_argument("--unit", help="length unit of the sizes (default: from the header)")
    p.add_argument("--size-kind", choices=SIZE_KINDS, help="sizes are diameters or radii")
    p.add_argument("--map", default=DEFAULT_MAP, help=f"phi_m map file (default {DEFAULT_MAP})")
    p.add_argument("--no-map", action="store_true", help="Desmond-Weeks estimates only")
    p.add_argument("--phi", type=float, nargs="+", help="volume fractions for eta_r, N2, Pi")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", help="draw the PSD and eta_r(phi) to this .pdf (or .png)")
    p.set_defaults(func=_run)
