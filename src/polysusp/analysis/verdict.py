"""Three-valued verdict of a claim from our interval (plus ``not run``).

A claim is tested on one number ``value`` with a one-standard-error ``error`` of ``dof``
degrees of freedom. Our interval is ``value -+ t error`` with t the Student quantile of the
two-sided level of the normal 2 sigma (:func:`polysusp.stats.t_factor`: 2 for infinitely many
degrees of freedom, 4.53 for 2); an error with dof < 1 decides nothing (inconclusive). A
claim may give its interval explicitly (the quantiles of redrawn vertices of the minimum). A :class:`Criterion` holds, in the value's units,

* ``paper``: the paper's value as a closed range (lo, hi) (a point is (x, x); an ordering is
  (0, inf)), widened on both sides by ``tol`` (grid step, rounding of the stated number);
* ``null``: the alternative the data must tell apart from the paper, as closed ranges
  (no reduction: (-inf, 0); a minimum at zeta <= 0.5 or none inside (0, 1): (-inf, 0.5) and
  (1, inf); "equal" claims: a difference of the size of the effect, (-inf, -D), (D, inf)).

Verdicts: ``not run`` (no value), ``contradicted`` (the interval misses the widened paper
range), ``reproduced`` (it meets the widened paper range and misses every null range),
``inconclusive`` (anything else, also a value without an error or with dof < 1).

``needed_error`` is the error at which an interval centred on the paper's value would miss
the null: half the gap between the (unwidened) paper range and the nearest null range. Where
the two touch (orderings, thresholds) the gap is taken from ``size`` (a magnitude the paper
implies) or, without one, from our value; NaN if that lies in the null. ``decision_error`` is
the same centred on our value: the error at which the measured value, if it stayed, would be
decided either way (what a plan from measured errors needs).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..stats import t_factor

VERDICTS = ("reproduced", "contradicted", "inconclusive", "not run")
INF = math.inf


def _finite(x) -> bool:
    return x is not None and math.isfinite(float(x))


def _gap(lo: float, hi: float, rng: tuple[float, float]) -> float:
    """Distance between the closed ranges [lo, hi] and rng (0 if they meet)."""
    return max(rng[0] - hi, lo - rng[1], 0.0)


def _meets(lo: float, hi: float, rng: tuple[float, float]) -> bool:
    return lo <= rng[1] and hi >= rng[0]


@dataclass(frozen=True)
class Criterion:
    """Paper range, its tolerance and the null ranges of one claim (module docstring)."""

    paper: tuple[float, float]
    null: tuple[tuple[float, float], ...]
    tol: float = 0.0
    size: float | None = None

    def __post_init__(self):
        if not self.paper[0] <= self.paper[1] or self.tol < 0:
            raise ValueError(f"bad paper range {self.paper} or tolerance {self.tol}")
        for n in self.null:
            if not n[0] <= n[1]:
                raise ValueError(f"bad null range {n}")

    def verdict(self, value: float, error: float, dof: float = INF,
                interval: tuple[float, float] | None = None) -> str:
        """One of :data:`VERDICTS` for ``value`` +- ``error`` (one standard error with ``dof``
        degrees of freedom), or for the given ``interval`` (lo, hi)."""
        if not _finite(value):
            return "not run"
        if not _finite(error) or error < 0 or not dof >= 1.0:
            return "inconclusive"
        if interval is not None:
            lo, hi = interval
        else:
            lo, hi = value - t_factor(dof) * error, value + t_factor(dof) * error
        if not _meets(lo, hi, (self.paper[0] - self.tol, self.paper[1] + self.tol)):
            return "contradicted"
        if any(_meets(lo, hi, n) for n in self.null):
            return "inconclusive"
        return "reproduced"

    def needed_error(self, value: float = math.nan) -> float:
        """Largest error at which the 2-sigma interval around the paper's value misses the
        null (module docstring); NaN where it cannot."""
        if not self.null:
            return math.nan
        gap = min(_gap(*self.paper, n) for n in self.null)
        if gap <= 0.0:
            ref = self.size if self.size is not None else value
            if not _finite(ref):
                return math.nan
            gap = min(_gap(ref, ref, n) for n in self.null)
        return gap / 2.0 if gap > 0.0 else math.nan

    def decision_error(self, value: float) -> float:
        """Largest error at which an interval centred on *our* value would decide the claim:
        half the larger of its distance to the widened paper range (below it: contradicted)
        and to the nearest null range (below it: reproduced, the interval then also meets the
        paper range); NaN without a value or where both distances are 0."""
        if not _finite(value):
            return math.nan
        to_paper = _gap(value, value, (self.paper[0] - self.tol, self.paper[1] + self.tol))
        to_null = min((_gap(value, value, n) for n in self.null), default=0.0)
        gap = max(to_paper, to_null)
        return gap / 2.0 if gap > 0.0 else math.nan

    def describe(self) -> str:
        """The criterion in words."""
        def rng(r):
            if r[0] == r[1]:
                return f"{r[0]:g}"
            return f"[{r[0]:g}, {r[1]:g}]".replace("inf", "oo")

        paper = rng(self.paper) + (f" +- {self.tol:g}" if self.tol else "")
        null = " or ".join(rng(n) for n in self.null) or "none"
        return (f"reproduced if our interval (2 sigma, Student t) meets {paper} and misses {null}; "
                f"contradicted if it misses {paper}")
