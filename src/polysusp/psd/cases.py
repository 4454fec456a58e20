"""Case names of the size-distribution stage (docs/design.md, "Case naming").

``normal_a0.20``, ``lognormal_a0.30`` (alpha with two decimals), optional ``_N2000`` suffix
for a non-default particle number, and ``eqbi_`` prefix for the equivalent bidisperse system.
"""

from __future__ import annotations

import re

from ..errors import UserError
from .distributions import FAMILIES

_CASE_RE = re.compile(r"^(?P<eqbi>eqbi_)?(?P<family>normal|lognormal)_a(?P<alpha>\d+\.\d\d)(?:_N(?P<n>\d+))?$")

#: regular expression for Snakemake wildcard constraints (polydisperse cases, no eqbi_ prefix)
POLY_CASE_PATTERN = r"(normal|lognormal)_a\d+\.\d\d(_N\d+)?"


def case_name(family: str, alpha: float, n: int | None = None, equivalent: bool = False) -> str:
    """Name of a polydisperse (or, with ``equivalent``, equivalent bidisperse) case."""
    if family not in FAMILIES:
        raise UserError(f"unknown size distribution family {family!r}; use one of {', '.join(FAMILIES)}")
    name = f"{'eqbi_' if equivalent else ''}{family}_a{float(alpha):.2f}"
    return name if n is None else f"{name}_N{int(n)}"


def parse_case(name: str, default_n: int = 1000) -> dict:
    """Split a case name into ``family``, ``alpha``, ``n`` and ``equivalent`` (bool)."""
    m = _CASE_RE.match(name)
    if not m:
        raise UserError(
            f"{name!r} is not a size-distribution case name; expected e.g. normal_a0.20, "
            "lognormal_a0.30_N2000 or eqbi_normal_a0.20"
        )
    return {
        "family": m["family"],
        "alpha": float(m["alpha"]),
        "n": int(m["n"]) if m["n"] else default_n,
        "equivalent": bool(m["eqbi"]),
    }


def case_seed(base_seed: int, case: str) -> int:
    """Seed for one case: a 32-bit integer derived from ``base_seed`` and the case name.

    Deterministic (numpy SeedSequence of the base seed and the name's bytes), different for
    different cases, so that adding or removing cases does not change the others' samples.
    """
    import numpy as np

    if int(base_seed) < 0:
        raise UserError(f"seed must be >= 0, got {base_seed}")
    entropy = [int(base_seed), *case.encode()]
    return int(np.random.SeedSequence(entropy).generate_state(1)[0])
