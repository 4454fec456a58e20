"""``polysusp psd ...``: sample a size distribution, find an equivalent bidisperse system.

- ``polysusp psd sample --family {normal,lognormal} --alpha A [--n 1000] [--candidates 10000]
  [--seed S] -o FILE.nc`` writes the kept radii (variable ``radius`` on dim ``particle``).
- ``polysusp psd equivalent --alpha A --skewness S [--json]`` prints rho, a_l, a_s, delta, zeta.
"""

from __future__ import annotations

import json

from ..errors import UserError
from . import sampling
from .bidisperse import equivalent_bidisperse
from .distributions import FAMILIES
from .io import write_dataset

EQUIVALENT_KEYS = ("rho", "a_l", "a_s", "delta", "zeta")


def _sample(args) -> int:
    if not str(args.output).endswith(".nc"):
        raise UserError(f"output file {args.output} must end in .nc")
    ds = sampling.sample_psd(args.family, args.alpha, n=args.n, candidates=args.candidates,
                             seed=args.seed, resolution=args.resolution,
                             max_size_ratio=args.max_size_ratio,
                             max_truncated_mass=args.max_truncated_mass)
    write_dataset(ds, args.output)
    a = ds.attrs
    print(f"{a['case']}: N={a['n_particles']} candidate {a['candidate_index']} of {a['candidates']}, "
          f"alpha={a['alpha']:.4f} (target {a['alpha_target']:.4f}), "
          f"S={a['skewness']:.4f} (target {a['skewness_target']:.4f}), "
          f"a in [{a['a_min']:.2f}, {a['a_max']:.2f}], fit error {a['fit_error']:.3g} -> {args.output}")
    return 0


def _equivalent(args) -> int:
    eq = equivalent_bidisperse(args.alpha, args.skewness)
    if args.json:
        print(json.dumps({k: eq[k] for k in EQUIVALENT_KEYS}))
    else:
        print("  ".join(f"{k}={eq[k]:.6f}" for k in EQUIVALENT_KEYS))
    return 0


def register(subparsers) -> None:
    """Add ``psd sample`` and ``psd equivalent`` to the ``polysusp`` command line."""
    psd = subparsers.add_parser("psd", help="particle size distributions and equivalent bidisperse systems")
    sub = psd.add_subparsers(dest="psd_command", metavar="SUBCOMMAND")
    psd.set_defaults(func=lambda args: psd.print_help() or 2)

    s = sub.add_parser("sample", help="best-fitting sample of N radii from a truncated distribution")
    s.add_argument("--family", required=True, choices=FAMILIES, help="size distribution family")
    s.add_argument("--alpha", required=True, type=float, help="polydispersity std/mean (> 0)")
    s.add_argument("--n", type=int, default=sampling.N_PARTICLES, help="particles per sample (default 1000)")
    s.add_argument("--candidates", type=int, default=sampling.CANDIDATES,
                   help="candidate samples to choose from (default 10000)")
    s.add_argument("--seed", type=int, default=0, help="seed of the numpy Generator (default 0)")
    s.add_argument("--resolution", type=float, default=sampling.RESOLUTION,
                   help="radii are rounded to multiples of this (default 0.01)")
    s.add_argument("--max-size-ratio", type=float, default=sampling.MAX_SIZE_RATIO,
                   help="a_max/a_min of the truncation window (default 4)")
    s.add_argument("--max-truncated-mass", type=float, default=sampling.MAX_TRUNCATED_MASS,
                   help="largest probability the window may cut away (default 0.02)")
    s.add_argument("-o", "--output", required=True, help="output netCDF file (.nc)")
    s.set_defaults(func=_sample)

    e = sub.add_parser("equivalent", help="statistically equivalent bidisperse system of (alpha, S)")
    e.add_argument("--alpha", required=True, type=float, help="polydispersity std/mean (> 0)")
    e.add_argument("--skewness", required=True, type=float, help="skewness S")
    e.add_argument("--json", action="store_true", help="print one JSON object (rho, a_l, a_s, delta, zeta)")
    e.set_defaults(func=_equivalent)
