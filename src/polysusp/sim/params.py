"""Model parameters of the LF-DEM engine (frozen), in simulation units.

Units (docs/model.md §1): lengths in the mean radius a_ref, time in 1/gammadot, forces in
F0 = 6 pi eta0 a_ref^2 gammadot, spring constants kn, kt in 6 pi eta0 a_ref gammadot (for a
pair of mean radius 1; the stiffness of a pair is kn * abar, docs/model.md §4.2).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from ..errors import UserError

LUBRICATION_MODELS = ("tangential", "normal")
ROT_STRESSLETS = ("lfdem", "jeffrey")
SOLVERS = ("pcg", "dilu", "direct")
SPRINGS = ("explicit", "implicit", "midpoint")
#: LF_DEM's scheme, the engine's defaults up to 8325d2a: explicit springs at
#: LF_DEM's step bound, tight solves, no warm-start reduction; ``ModelParams(**LFDEM_SCHEME)``
LFDEM_SCHEME = {"springs": "explicit", "disp_max": 1.0e-3, "step_kn": math.inf,
                "solver_tol": 1.0e-6, "solver_reduction": 1.0}


def pair_rate_factor(a) -> float:
    """The largest stiffness-to-resistance ratio of a pair of the radii ``a``, relative to two
    equal spheres: (a_min + a_max)^2 / (4 a_min a_max) (1 for equal radii, 1.5625 for a size
    ratio of 4): a pair's spring is k abar (abar its mean radius, docs/model.md §4.2) and its
    near-contact resistance scales with its reduced radius a_i a_j / (a_i + a_j), so this is
    the ratio abar / (2 a_red) of the most unequal pair. A heuristic, checked where it matters
    (docs/simulator.md "Validation": delta 4 at kn 5e4 converged with it, 2 % low without).
    Used by ``ModelParams.step_disp``; 1 for no radii."""
    a = np.asarray(a, dtype=np.float64)
    if a.size == 0:
        return 1.0
    lo, hi = float(a.min()), float(a.max())
    return (lo + hi) ** 2 / (4.0 * lo * hi)


@dataclass(frozen=True)
class ModelParams:
    """Physical and numerical settings of one run.

    mu: Coulomb friction coefficient (0 = frictionless, no tangential spring).
    kn, kt: normal / tangential spring constants [6 pi eta0 a_ref gammadot]; kt=None -> kn/2.
    tc: normal contact relaxation time [strain]; dashpot coefficient 4 kn tc (docs/model.md §3.11);
        tc <= 0 -> "lubrication at contact", dashpot 1/roughness.
    roughness: lubrication regularisation delta, in units of the pair's mean radius.
    lub_max_gap: lubrication cut-off xi_max in reduced gap (docs/model.md §3.2).
    sd_coeff: one-body Stokes drag factor (docs/model.md §3.8).
    disp_max: largest non-affine (or sliding) displacement per step [a_ref] (docs/model.md §6.3);
        2e-3 with the implicit springs (LF_DEM's 1e-3 with its explicit scheme), at kn up to
        step_kn.
    step_kn: the stiffness above which the step bound shrinks as step_kn / (kn g), g =
        :func:`pair_rate_factor` of the radii (``step_disp``), so that the stiffest springs'
        rate times dt stays where the step studies validated it (equal spheres at kn 5e4:
        disp_max 2e-3 converged to 0.2 %; at kn 1.5e5 an unscaled 2e-3 gives eta_r about 30 %
        low; bidisperse delta 4 at kn 5e4 about 2 % low without g; docs/simulator.md
        "Validation"); inf = LF_DEM's fixed bound.
    lubrication: "tangential" (full model) or "normal" (squeeze only).
    rot_stresslet: "lfdem" (Y^M in the rotational stresslet, LF_DEM's form) or "jeffrey" (Y^H).
    skin: Verlet skin added to the lubrication range of every pair [a_ref].
    solver: "pcg" (block-Jacobi preconditioned CG in numba), "dilu" (CG preconditioned by a
        block D-ILU factorisation, serial: a third to a half of the iterations, but dearer
        per iteration; it pays only with implicit springs) or "direct" (sparse LU).
    springs: "implicit" (default): the springs of sticking contacts linearly implicit (kt
        abar times the step bound enters R_FU in both stages of the predictor-corrector),
        stable and converged at disp_max 2e-3 (with the step law of step_kn); "explicit":
        LF_DEM's scheme, stable only for dt below ~2 R_t / (kt abar), which disp_max 1e-3
        keeps up to kn ~ 5e4; "midpoint": implicit over half
        the step bound. Matched runs: docs/simulator.md, "Dense runs".
    solver_tol: relative residual of the CG solves in the time steps (1e-3: at phi = 0.6 the
        trajectory of 1e-6 to three or four digits over 0.4 strain, at a third of the
        iterations; docs/simulator.md).
    solver_reduction: each CG solve of a step also reduces the residual of its warm start
        (the last solution) at least this much, down to 1e-10 (1 = off, the plain tolerance
        of 8325d2a). Without it a loose tolerance lets the solution lag behind a slowly
        changing system: the two-sphere encounters drift (docs/model.md §11.5).
    sample_tol: relative residual for the solve behind each stress sample (tight, so that a
        sampled stress does not depend on the stepping tolerance; samples are rare).
    max_overlap_abort: a run stops with SimulationError if some overlap/abar exceeds this.
    """

    mu: float = 0.2
    kn: float = 1.0e4
    kt: float | None = None
    tc: float = 1.0e-3
    roughness: float = 1.0e-3
    lub_max_gap: float = 0.5
    sd_coeff: float = 1.0
    disp_max: float = 2.0e-3
    step_kn: float = 5.0e4
    lubrication: str = "tangential"
    rot_stresslet: str = "lfdem"
    skin: float = 0.3
    solver: str = "pcg"
    springs: str = "implicit"
    solver_tol: float = 1.0e-3
    solver_reduction: float = 0.03
    sample_tol: float = 1.0e-10
    solver_maxiter: int = 20000
    max_overlap_abort: float = 0.3
    extra: dict = field(default_factory=dict, compare=False, hash=False)

    def __post_init__(self):
        if self.kt is None:
            object.__setattr__(self, "kt", 0.5 * self.kn)
        checks = [
            (self.mu >= 0, f"mu must be >= 0 (got {self.mu})"),
            (self.kn > 0, f"kn must be > 0 (got {self.kn})"),
            (self.kt >= 0, f"kt must be >= 0 (got {self.kt})"),
            (self.roughness > 0, f"roughness must be > 0 (got {self.roughness})"),
            (0 < self.lub_max_gap < 1, f"lub_max_gap must be in (0, 1) (got {self.lub_max_gap})"),
            (self.sd_coeff > 0, f"sd_coeff must be > 0 (got {self.sd_coeff})"),
            (self.disp_max > 0, f"disp_max must be > 0 (got {self.disp_max})"),
            (self.step_kn > 0, f"step_kn must be > 0 (got {self.step_kn})"),
            (self.skin > 0, f"skin must be > 0 (got {self.skin})"),
            (self.lubrication in LUBRICATION_MODELS,
             f"lubrication must be one of {LUBRICATION_MODELS} (got {self.lubrication!r})"),
            (self.rot_stresslet in ROT_STRESSLETS,
             f"rot_stresslet must be one of {ROT_STRESSLETS} (got {self.rot_stresslet!r})"),
            (self.solver in SOLVERS, f"solver must be one of {SOLVERS} (got {self.solver!r})"),
            (self.springs in SPRINGS, f"springs must be one of {SPRINGS} (got {self.springs!r})"),
            (self.solver_tol > 0, f"solver_tol must be > 0 (got {self.solver_tol})"),
            (0 < self.solver_reduction <= 1,
             f"solver_reduction must be in (0, 1] (got {self.solver_reduction})"),
            (self.sample_tol > 0, f"sample_tol must be > 0 (got {self.sample_tol})"),
        ]
        for ok, message in checks:
            if not ok:
                raise UserError(message)

    def step_disp(self, rate_factor: float = 1.0) -> float:
        """The step bound's displacement [a_ref]: disp_max, times step_kn / (kn rate_factor)
        where kn rate_factor exceeds step_kn; ``rate_factor`` is :func:`pair_rate_factor` of
        the radii (1 for equal spheres)."""
        return self.disp_max * min(1.0, self.step_kn / (self.kn * rate_factor))

    @property
    def dashpot_normal(self) -> float:
        """beta_n of docs/model.md §3.11: 4 kn tc, or 1/roughness when tc <= 0."""
        return 4.0 * self.kn * self.tc if self.tc > 0 else 1.0 / self.roughness

    @property
    def dashpot_tangential(self) -> float:
        """beta_t of docs/model.md §3.11: ln(1/roughness) (tangential model or friction on), else 0."""
        if self.lubrication == "tangential" or self.mu > 0:
            return math.log(1.0 / self.roughness)
        return 0.0

    def as_attrs(self) -> dict:
        """Flat dict of parameters for netCDF attributes."""
        d = asdict(self)
        d.pop("extra")
        return {f"param_{k}": v for k, v in d.items()}
