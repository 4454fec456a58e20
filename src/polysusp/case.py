"""Case names: the one grammar of every stage (docs/design.md, "Case naming").

A case is one suspension: ``mono``; bidisperse ``bi_d{delta:g}_z{zeta:.2f}``; polydisperse
``normal_a{alpha:.2f}`` or ``lognormal_a{alpha:.2f}``; the equivalent bidisperse system of a
polydisperse one, ``eqbi_normal_a{alpha:.2f}`` / ``eqbi_lognormal_a{alpha:.2f}``; each with an
optional ``_N{n}`` suffix when its particle number differs from the tier's default.
delta = a_l/a_s [-], zeta = phi_l/phi [-], alpha = std(a)/<a> [-] (Pednekar et al. 2018).

:class:`Case` is the value (frozen, hashable; families spelled as the datasets' ``family``
coordinate); :meth:`Case.parse` reads a name (one-line UserError if it is not one, or not in
canonical form), :attr:`Case.name` writes it, and ``parse(name).name == name`` for every
valid name. :data:`CASE_PATTERN` and :data:`POLY_CASE_PATTERN` are the Snakemake wildcard
constraints built from the same pieces as the parser.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace

from .errors import UserError

#: case families, spelled as the datasets' ``family`` coordinate
FAMILIES = ("mono", "bidisperse", "normal", "lognormal", "eqbi_normal", "eqbi_lognormal")
#: size-distribution families of polysusp.psd (sampled cases)
POLY_FAMILIES = ("normal", "lognormal")
#: equivalent bidisperse families (radii from the psd stage's equivalent system)
EQUIVALENT_FAMILIES = ("eqbi_normal", "eqbi_lognormal")

_DELTA = r"\d+(?:\.\d+)?"
_TWO_DECIMALS = r"\d\.\d\d"
_POLY = r"(?:normal|lognormal)_a" + _TWO_DECIMALS
#: the particle-number suffix of a case name run at another N than the tier's (``_N400``)
N_SUFFIX = r"_N\d+"
_N = rf"(?:{N_SUFFIX})?"

#: wildcard constraint of every case name (simulate rules)
CASE_PATTERN = rf"(?:mono|bi_d{_DELTA}_z{_TWO_DECIMALS}|(?:eqbi_)?{_POLY}){_N}"
#: wildcard constraint of the sampled polydisperse cases (psd rules; no ``eqbi_`` prefix)
POLY_CASE_PATTERN = _POLY + _N

_CASE_RE = re.compile(
    rf"^(?:(?P<mono>mono)|bi_d(?P<delta>{_DELTA})_z(?P<zeta>{_TWO_DECIMALS})"
    rf"|(?P<fam>(?:eqbi_)?(?:normal|lognormal))_a(?P<alpha>{_TWO_DECIMALS}))"
    r"(?:_N(?P<n>\d+))?$"
)


def _two_decimals(value: float, what: str) -> float:
    """``value`` as written in a name (two decimals); UserError if that loses digits."""
    text = f"{float(value):.2f}"
    if not math.isfinite(float(value)) or abs(float(text) - float(value)) > 1e-9:
        raise UserError(f"{what} {value} has more than two decimals; case names keep two, "
                        f"use e.g. {text}")
    return float(text)


@dataclass(frozen=True)
class Case:
    """One suspension of the campaign.

    ``family`` in :data:`FAMILIES`; ``delta`` [-] and ``zeta`` [-] for ``bidisperse`` only,
    ``alpha`` [-] for the polydisperse and equivalent families only (None elsewhere); ``n``
    the particle number named by an ``_N`` suffix, None for the tier's default. A bidisperse
    case with zeta 0 or 1, or delta 1, is the monodisperse case and becomes ``mono``.
    Invalid values raise UserError (one line).
    """

    family: str
    delta: float | None = None
    zeta: float | None = None
    alpha: float | None = None
    n: int | None = None

    def __post_init__(self):
        fam = self.family
        if fam not in FAMILIES:
            raise UserError(f"unknown case family {fam!r}; use one of {', '.join(FAMILIES)}")
        if self.n is not None:
            if int(self.n) != self.n or int(self.n) < 1:
                raise UserError(f"case particle number must be a positive integer, got {self.n}")
            object.__setattr__(self, "n", int(self.n))
        if fam == "bidisperse":
            if self.delta is None or self.zeta is None:
                raise UserError("a bidisperse case needs both delta and zeta")
            delta, zeta = float(self.delta), float(self.zeta)
            if not (0.0 <= zeta <= 1.0) or not delta >= 1.0 or not math.isfinite(delta):
                raise UserError(f"bidisperse case needs delta >= 1 and 0 <= zeta <= 1, got "
                                f"{self.delta}, {self.zeta}")
            zeta = _two_decimals(zeta, "zeta")
            if zeta in (0.0, 1.0) or delta == 1.0:
                object.__setattr__(self, "family", "mono")
                delta = zeta = None
            object.__setattr__(self, "delta", delta)
            object.__setattr__(self, "zeta", zeta)
        elif self.delta is not None or self.zeta is not None:
            raise UserError(f"case family {fam} takes no delta or zeta")
        if fam in POLY_FAMILIES + EQUIVALENT_FAMILIES:
            if self.alpha is None or not 0.0 < float(self.alpha) < 1.0:
                raise UserError(f"case family {fam} needs a polydispersity 0 < alpha < 1, "
                                f"got {self.alpha}")
            object.__setattr__(self, "alpha", float(f"{float(self.alpha):.2f}"))
        elif self.alpha is not None:
            raise UserError(f"case family {fam} takes no alpha")

    @classmethod
    def parse(cls, name: str) -> Case:
        """The case named ``name``; UserError (one line) unless it is a canonical case name."""
        m = _CASE_RE.match(str(name))
        if not m:
            raise UserError(
                f"case name {name!r} is not one of mono, bi_d<delta>_z<zeta>, normal_a<alpha>, "
                "lognormal_a<alpha>, eqbi_<family>_a<alpha> (optionally with _N<n>), "
                "e.g. bi_d2_z0.65, lognormal_a0.30_N2000"
            )
        n = int(m["n"]) if m["n"] else None
        if m["mono"]:
            case = cls("mono", n=n)
        elif m["delta"]:
            case = cls("bidisperse", delta=float(m["delta"]), zeta=float(m["zeta"]), n=n)
        else:
            case = cls(m["fam"], alpha=float(m["alpha"]), n=n)
        if case.name != name:
            raise UserError(f"case name {name!r} is not in canonical form; write {case.name}")
        return case

    @property
    def name(self) -> str:
        """The case name, e.g. ``bi_d2_z0.65``, ``eqbi_normal_a0.20_N2000``."""
        if self.family == "mono":
            base = "mono"
        elif self.family == "bidisperse":
            base = f"bi_d{self.delta:g}_z{self.zeta:.2f}"
        else:
            base = f"{self.family}_a{self.alpha:.2f}"
        return base if self.n is None else f"{base}_N{self.n}"

    def __str__(self) -> str:
        return self.name

    @property
    def equivalent(self) -> bool:
        """True for an equivalent bidisperse system (``eqbi_`` prefix)."""
        return self.family in EQUIVALENT_FAMILIES

    @property
    def poly_family(self) -> str | None:
        """``normal``/``lognormal`` for a polydisperse case or its equivalent, else None."""
        return self.family.removeprefix("eqbi_") if self.alpha is not None else None

    @property
    def from_psd(self) -> bool:
        """True when the radii come from the size-distribution stage (results/psd/)."""
        return self.alpha is not None

    def with_n(self, n: int | None, default_n: int | None = None) -> Case:
        """This case with particle number ``n`` named (None when ``n == default_n``)."""
        if n is not None and default_n is not None and int(n) == int(default_n):
            n = None
        return replace(self, n=n)

    def as_equivalent(self) -> Case:
        """The equivalent bidisperse case of a polydisperse one (``eqbi_`` prefix)."""
        if self.family not in POLY_FAMILIES:
            raise UserError(f"case {self.name} is not polydisperse; only normal and lognormal "
                            "cases have an equivalent bidisperse system")
        return replace(self, family="eqbi_" + self.family)

    def coords(self) -> dict:
        """Nominal ``family``, ``delta``, ``zeta``, ``alpha`` as the datasets spell them: NaN
        where not applicable, mono as delta 1 and alpha 0."""
        nan = math.nan
        out = {"family": self.family, "delta": nan, "zeta": nan, "alpha": nan}
        if self.family == "mono":
            out.update(delta=1.0, alpha=0.0)
        elif self.family == "bidisperse":
            out.update(delta=self.delta, zeta=self.zeta)
        else:
            out.update(alpha=self.alpha)
        return out
