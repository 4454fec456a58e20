"""The LF-DEM engine: one sheared Lees-Edwards cell of rigid spheres (docs/model.md §§2-7).

``Engine(x, a, box, params)`` owns one :class:`EngineState` (positions, strain, pair list,
contact springs, warm-start solution: all a restart needs) and advances it with the
predictor-corrector scheme of docs/model.md §6.1 and the adaptive step of 6.3; the parameters are a
frozen :class:`~polysusp.sim.params.ModelParams`, the rest is scratch recomputed every step. ``sample()`` returns the stress of the current configuration from a
fresh solve (so the first sample of a run is the state of the initial configuration).

Units: lengths in a_ref, time = strain (gammadot = 1), forces in 6 pi eta0 a_ref^2 gammadot;
stresses in :class:`Sample` are in eta0 gammadot (simulation units x 6 pi), per-particle
stresslets ``S_hyd``/``S_con`` in simulation units (6 pi eta0 gammadot a_ref^3).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, fields, replace

import numpy as np

from ..errors import SimulationError, UserError
from . import solver as _solver
from .box import le_offset, wrap_positions
from .contact import increment_stretch, update_contacts
from .engine_api import EngineSample
from .geometry import CONTACT, pair_geometry
from .neighbours import candidate_pairs, check_box, max_lub_range, needs_rebuild
from .params import ModelParams, pair_rate_factor
from .resistance import assemble
from .stress import particle_stresslets
from .threads import use_threads

SIX_PI = 6.0 * math.pi
#: ModelParams.springs -> the fraction of the step bound over which the sticking springs are
#: implicit (the h_spring of resistance.assemble): 0 explicit (LF_DEM), 1 at the end of the
#: step, 1/2 at its middle (docs/simulator.md "Dense runs")
IMPLICIT_FRACTION = {"explicit": 0.0, "implicit": 1.0, "midpoint": 0.5}


@dataclass
class Sample(EngineSample):
    """Instantaneous rheology of a configuration; stresses in eta0 gammadot: the fields of
    :class:`~polysusp.sim.engine_api.EngineSample`, then the sample's strain and the CG
    iterations of its solve."""

    strain: float
    solver_iterations: int


def _rheology(S_sum: np.ndarray, volume: float) -> tuple[float, float, float, float]:
    """(eta_r contribution, N1, N2, Pi) in eta0 gammadot of a summed stresslet (3x3)."""
    s = SIX_PI * S_sum / volume
    return s[0, 1], s[0, 0] - s[1, 1], s[1, 1] - s[2, 2], -(s[0, 0] + s[1, 1] + s[2, 2]) / 3.0


@dataclass
class EngineState:
    """The evolving state of one run: everything a bit-exact restart needs, and only that.

    :meth:`Engine.get_state` saves these fields (as a dict, for the checkpoint) and
    :meth:`Engine.from_state` restores them; nothing else in the engine survives a restart.
    x (N, 3) positions [a_ref]; a (N,) radii [a_ref] and box (Lx, Ly, Lz) [a_ref] (constant
    during a run); strain (accumulated, sets the Lees-Edwards offset); n_steps; vslip_max
    (largest sliding speed of the last corrector, bounds the next step, docs/model.md §6.3);
    pi, pj (M,) the pair list (i < j, sorted keys); xi (M, 3) tangential spring stretch and
    in_contact (M,) its contact flags (docs/model.md §4); Y (N, 6) last solution (warm start of
    the iterative solver); disp (N, 3) non-affine displacement since the pair list was built
    and strain_build the strain of that build (rebuild rule, docs/model.md §9.3).
    """

    x: np.ndarray
    a: np.ndarray
    box: tuple
    strain: float
    n_steps: int
    vslip_max: float
    pi: np.ndarray
    pj: np.ndarray
    xi: np.ndarray
    in_contact: np.ndarray
    Y: np.ndarray
    disp: np.ndarray
    strain_build: float

    def as_dict(self) -> dict:
        """Copies of the fields (box as an array): the engine part of a checkpoint."""
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            out[f.name] = np.array(v) if isinstance(v, (np.ndarray, tuple)) else v
        return out

    @classmethod
    def from_dict(cls, d: dict) -> EngineState:
        """Inverse of :meth:`as_dict` (fresh arrays of the engine's dtypes)."""
        return cls(
            x=np.array(d["x"], dtype=np.float64, order="C"),
            a=np.ascontiguousarray(d["a"], dtype=np.float64),
            box=tuple(float(v) for v in d["box"]),
            strain=float(d["strain"]), n_steps=int(d["n_steps"]),
            vslip_max=float(d["vslip_max"]),
            pi=np.ascontiguousarray(d["pi"], dtype=np.int64),
            pj=np.ascontiguousarray(d["pj"], dtype=np.int64),
            xi=np.array(d["xi"], dtype=np.float64),
            in_contact=np.array(d["in_contact"], dtype=np.uint8),
            Y=np.array(d["Y"], dtype=np.float64),
            disp=np.array(d["disp"], dtype=np.float64),
            strain_build=float(d["strain_build"]),
        )


@dataclass
class PairBuffers:
    """Scratch of one pair list (M pairs), recomputed from the state at every step:
    geometry (dvec, nvec, gap, kle, kind; :mod:`.geometry`), matrix-free pair blocks C and
    the active pairs of the last assembly (:mod:`.resistance`), and xi0, the stretch at
    the start of a step (predictor-corrector)."""

    dvec: np.ndarray
    nvec: np.ndarray
    gap: np.ndarray
    kle: np.ndarray
    kind: np.ndarray
    C: np.ndarray
    active: np.ndarray
    xi0: np.ndarray
    n_active: int = 0

    @classmethod
    def allocate(cls, M: int) -> PairBuffers:
        return cls(dvec=np.zeros((M, 3)), nvec=np.zeros((M, 3)), gap=np.zeros(M),
                   kle=np.zeros(M, dtype=np.int64), kind=np.zeros(M, dtype=np.int64),
                   C=np.zeros((M, 8)), active=np.zeros(M, dtype=np.int64), xi0=np.zeros((M, 3)))


@dataclass
class Workspace:
    """Per-particle scratch, allocated once (no per-step allocation): diagonal blocks D and
    their inverses, right-hand side b, the solver's work vectors and per-thread partial
    products (:mod:`.solver`), per-particle stresslets of the last sample, the positions at
    the start of a step; and diagnostics of the last step and solve (not state: a restart
    does not need them)."""

    D: np.ndarray
    Dinv: np.ndarray
    b: np.ndarray
    work: list
    buf: np.ndarray
    S_hyd: np.ndarray
    S_con: np.ndarray
    x0: np.ndarray
    last_dt: float = 0.0
    last_iterations: int = 0
    dilu: object = None  # solver.DiluSolver, made at the first solve with solver="dilu"

    @classmethod
    def allocate(cls, N: int, threads: int) -> Workspace:
        return cls(D=np.zeros((N, 6, 6)), Dinv=np.zeros((N, 6, 6)), b=np.zeros((N, 6)),
                   work=[np.zeros((N, 6)) for _ in range(4)], buf=np.zeros((threads, N, 6)),
                   S_hyd=np.zeros((N, 3, 3)), S_con=np.zeros((N, 3, 3)), x0=np.zeros((N, 3)))


class Engine:
    """Time stepping of one LF-DEM run (see module docstring).

    Three parts, kept apart: ``params`` (frozen :class:`ModelParams`; replaced as a whole by
    :meth:`set_stiffness`), ``state`` (:class:`EngineState`, what a checkpoint saves) and the
    scratch ``pairs`` (:class:`PairBuffers`) and ``work`` (:class:`Workspace`). ``r_max``,
    ``rate_factor`` (the step law's :func:`.params.pair_rate_factor`) and ``volume`` are
    constants of the run. ``threads`` > 1 selects the numba-parallel solver
    kernels and sets numba's thread count (:func:`.threads.use_threads`).
    """

    def __init__(self, x, a, box, params: ModelParams, strain: float = 0.0, contacts=None,
                 threads: int = 1):
        a = np.ascontiguousarray(a, dtype=np.float64)
        x = np.array(x, dtype=np.float64, order="C")
        N = a.shape[0]
        if x.shape != (N, 3):
            raise ValueError("x must be (N, 3) with N = len(a)")
        no_pairs = np.zeros(0, dtype=np.int64)
        state = EngineState(x=x, a=a, box=tuple(float(v) for v in box), strain=float(strain),
                            n_steps=0, vslip_max=0.0, pi=no_pairs, pj=no_pairs,
                            xi=np.zeros((0, 3)), in_contact=np.zeros(0, dtype=np.uint8),
                            Y=np.zeros((N, 6)), disp=np.zeros((N, 3)),
                            strain_build=float(strain))
        self._setup(state, params, threads)
        self._check_box_size()
        wrap_positions(self.state.x, *self.state.box, self.s_le)
        self._build_pairs(contacts)
        self._update_geometry()
        self._update_contacts()

    def _setup(self, state: EngineState, params: ModelParams, threads: int = 1):
        """Attach state and parameters; constants of the run and scratch buffers."""
        self.params = params
        self.state = state
        self.r_max = max_lub_range(state.a, params.lub_max_gap)
        self.rate_factor = pair_rate_factor(state.a)
        self.volume = state.box[0] * state.box[1] * state.box[2]
        self.work = Workspace.allocate(state.a.shape[0], use_threads(threads))
        self.pairs = PairBuffers.allocate(state.pi.shape[0])

    def _check_box_size(self):
        """Minimum image is exact only for box sides >= 2 r_max (docs/model.md §2.3).

        Below 2 r_max a particle can be within range of two images of another (tiny test
        boxes): warn. Below r_max a sphere would reach its own image: refuse (UserError).
        """
        side = min(self.box)
        if side < 2.0 * self.r_max:
            try:
                check_box(self.a, self.box, self.params.lub_max_gap)
            except UserError as exc:
                if side <= self.r_max:
                    raise
                warnings.warn(f"{exc} Interactions through a second periodic image are "
                              "ignored in this run.", RuntimeWarning, stacklevel=3)

    def set_stiffness(self, kn: float, kt: float | None = None) -> None:
        """Change the contact springs (and so the kn-dependent normal dashpot) mid-run."""
        self.params = replace(self.params, kn=float(kn), kt=None if kt is None else float(kt))

    # ------------------------------------------------------------------ state
    @property
    def x(self) -> np.ndarray:
        """Positions (N, 3) [a_ref] (the state's array, not a copy)."""
        return self.state.x

    @property
    def a(self) -> np.ndarray:
        """Radii (N,) [a_ref]."""
        return self.state.a

    @property
    def box(self) -> tuple:
        """(Lx, Ly, Lz) [a_ref]."""
        return self.state.box

    @property
    def N(self) -> int:
        return self.state.a.shape[0]

    @property
    def strain(self) -> float:
        """Accumulated strain."""
        return self.state.strain

    @property
    def n_steps(self) -> int:
        """Steps taken since the start of the run."""
        return self.state.n_steps

    @property
    def last_dt(self) -> float:
        """Length of the last step [strain] (0 before the first step of this process)."""
        return self.work.last_dt

    @property
    def last_iterations(self) -> int:
        """Solver iterations of the last solve (1 for the direct solver)."""
        return self.work.last_iterations

    @property
    def s_le(self) -> float:
        """Lees-Edwards offset of the current strain [a_ref]."""
        return le_offset(self.state.strain, self.state.box[0], self.state.box[1])

    def _build_pairs(self, contacts=None):
        """New Verlet list; carry contact springs over by pair key (docs/model.md §9.3)."""
        st = self.state
        old = contacts
        if old is None:
            on = st.in_contact != 0
            old = (st.pi[on] * self.N + st.pj[on], st.xi[on])
        pi, pj = candidate_pairs(st.x, st.a, st.box, self.s_le, self.params.skin,
                                 self.params.lub_max_gap)
        st.pi = np.ascontiguousarray(pi, dtype=np.int64)
        st.pj = np.ascontiguousarray(pj, dtype=np.int64)
        M = st.pi.shape[0]
        st.xi = np.zeros((M, 3))
        st.in_contact = np.zeros(M, dtype=np.uint8)
        self.pairs = PairBuffers.allocate(M)
        if old is not None and len(old[0]):
            keys = st.pi * self.N + st.pj
            old_keys, old_xi = np.asarray(old[0], dtype=np.int64), np.asarray(old[1])
            pos = np.searchsorted(keys, old_keys)
            ok = (pos < M) & (keys[np.minimum(pos, M - 1)] == old_keys)
            st.in_contact[pos[ok]] = 1
            st.xi[pos[ok]] = old_xi[ok]
        st.disp[:] = 0.0
        st.strain_build = st.strain

    def _update_geometry(self):
        st, pb = self.state, self.pairs
        return pair_geometry(st.x, st.a, st.pi, st.pj, *st.box, self.s_le,
                             self.params.lub_max_gap, pb.dvec, pb.nvec, pb.gap, pb.kle, pb.kind)

    def _update_contacts(self):
        p, st, pb = self.params, self.state, self.pairs
        return update_contacts(st.xi, st.in_contact, pb.kind, pb.nvec, pb.gap, st.a, st.pi,
                               st.pj, p.kn, p.kt, p.mu)

    # ------------------------------------------------------------------ solve
    def _solve(self, tol: float | None = None, h_spring: float = 0.0):
        """Assemble R_FU and b at the current geometry; solve for Y = (V, W).

        h_spring > 0: the sticking tangential springs implicit over that step (see
        :func:`polysusp.sim.resistance.assemble`)."""
        p, st, pb, w = self.params, self.state, self.pairs, self.work
        tol = p.solver_tol if tol is None else tol
        pb.n_active = assemble(st.a, st.pi, st.pj, pb.kind, pb.nvec, pb.dvec, pb.gap, st.xi,
                               p.roughness, p.lubrication == "tangential", p.sd_coeff,
                               p.dashpot_normal, p.dashpot_tangential, p.kn, p.kt, w.D, pb.C,
                               w.b, pb.active, h_spring, p.mu)
        if p.solver == "direct":
            st.Y = _solver.solve_direct(w.D, pb.C, st.pi, st.pj, pb.active, pb.n_active, w.b)
            w.last_iterations = 1
        else:
            bad = _solver.block_inverses(w.D, w.Dinv)
            if bad >= 0:
                raise SimulationError(
                    f"resistance block of particle {bad} is not positive definite at strain "
                    f"{st.strain:.6g} (step {st.n_steps}); this signals a bug or NaN input")
            if p.solver == "dilu" and w.buf.shape[0] == 1:
                if w.dilu is None:
                    w.dilu = _solver.DiluSolver(st.a.shape[0])
                it, res, _ = w.dilu.solve(w.D, pb.C, st.pi, st.pj, pb.active, pb.n_active,
                                          w.Dinv, w.b, st.Y, tol, p.solver_maxiter,
                                          p.solver_reduction)
            else:
                r, z, pp, q = w.work
                it, res = _solver.pcg(w.D, pb.C, st.pi, st.pj, pb.active, pb.n_active, w.buf,
                                      w.Dinv, w.b, st.Y, tol, p.solver_maxiter, r, z, pp, q,
                                      p.solver_reduction)
            if it < 0:
                raise SimulationError(
                    f"conjugate gradients did not converge (relative residual {res:.2e} after "
                    f"{p.solver_maxiter} iterations) at strain {st.strain:.6g}, step "
                    f"{st.n_steps}; try --solver direct or a smaller --disp-max")
            w.last_iterations = it
        if not np.all(np.isfinite(st.Y)):
            bad = int(np.argwhere(~np.isfinite(st.Y))[0, 0])
            raise SimulationError(f"non-finite velocity of particle {bad} at strain "
                                  f"{st.strain:.6g} (step {st.n_steps})")
        V = st.Y[:, :3].copy()
        W = st.Y[:, 3:].copy()
        return V, W

    # ------------------------------------------------------------------ step
    def _check_overlaps(self):
        st, pb = self.state, self.pairs
        on = pb.kind == CONTACT
        if not np.any(on):
            return
        abar = 0.5 * (st.a[st.pi[on]] + st.a[st.pj[on]])
        rel = -pb.gap[on] / abar
        k = int(np.argmax(rel))
        if rel[k] > self.params.max_overlap_abort:
            i, j = int(st.pi[on][k]), int(st.pj[on][k])
            raise SimulationError(
                f"overlap of particles {i} and {j} reached {rel[k]:.3f} of their mean radius "
                f"at strain {st.strain:.6g} (step {st.n_steps}), above the abort bound "
                f"{self.params.max_overlap_abort}; raise --kn or lower --disp-max")

    def _step_bound(self, speed: float, max_dt: float) -> float:
        """LF_DEM's step rule (docs/model.md §6.3) with the displacement
        ``ModelParams.step_disp`` of this system's ``pair_rate_factor``: step_disp / speed, at
        most step_disp and max_dt [strain]."""
        disp = self.params.step_disp(self.rate_factor)
        return min(disp / speed if speed > 0 else math.inf, disp, max_dt)

    def step(self, max_dt: float = math.inf) -> float:
        """Advance one predictor-corrector step (docs/model.md §6.1); return dt [strain]."""
        p, st = self.params, self.state
        Lx, Ly, Lz = st.box
        if needs_rebuild(float(np.sqrt((st.disp**2).sum(axis=1)).max()) if self.N else 0.0,
                         st.strain - st.strain_build, self.r_max, p.skin):
            self._build_pairs()
            self._update_geometry()
        pb = self.pairs
        # the implicit springs need the step before the solve: the bound from the last
        # corrector's sliding speed (the step taken below is never longer)
        h = IMPLICIT_FRACTION[p.springs] * self._step_bound(st.vslip_max, max_dt)
        Vm, Wm = self._solve(h_spring=h)
        dt = self._step_bound(max(float(np.sqrt((Vm**2).sum(axis=1)).max()), st.vslip_max),
                              max_dt)
        if not dt > 0:
            raise SimulationError(f"time step {dt} is not positive at strain {st.strain}")
        x, x0 = st.x, self.work.x0
        x0[:] = x
        pb.xi0[:] = st.xi
        # predictor (geometry of the start of the step is in dvec/nvec)
        increment_stretch(st.xi, pb.xi0, st.in_contact, st.pi, st.pj, st.a, pb.nvec, pb.dvec,
                          Vm, Wm, dt)
        st.strain += dt
        s_le = self.s_le
        x[:, 0] += dt * (x0[:, 1] + Vm[:, 0])
        x[:, 1] += dt * Vm[:, 1]
        x[:, 2] += dt * Vm[:, 2]
        wrap_positions(x, Lx, Ly, Lz, s_le)
        self._update_geometry()
        self._update_contacts()
        Vp, Wp = self._solve(h_spring=h)
        # corrector
        Va = 0.5 * (Vm + Vp)
        Wa = 0.5 * (Wm + Wp)
        st.vslip_max = increment_stretch(st.xi, pb.xi0, st.in_contact, st.pi, st.pj, st.a,
                                         pb.nvec, pb.dvec, Va, Wa, dt)
        x[:] = x0
        x[:, 0] += dt * (x0[:, 1] + Va[:, 0] + 0.5 * dt * Vm[:, 1])
        x[:, 1] += dt * Va[:, 1]
        x[:, 2] += dt * Va[:, 2]
        wrap_positions(x, Lx, Ly, Lz, s_le)
        self._update_geometry()
        self._update_contacts()
        self._check_overlaps()
        st.disp += dt * Va
        st.n_steps += 1
        self.work.last_dt = dt
        return dt

    # ------------------------------------------------------------------ output
    def sample(self) -> Sample:
        """Stress of the current configuration from a fresh solve (docs/model.md §7)."""
        p, st, pb, w = self.params, self.state, self.pairs, self.work
        V, W = self._solve(min(p.sample_tol, p.solver_tol))
        max_ov, sum_ov, n_c = particle_stresslets(
            st.a, st.pi, st.pj, pb.active, pb.n_active, pb.kind, pb.nvec, pb.dvec, pb.gap,
            st.xi, V, W, p.roughness, p.lubrication == "tangential",
            p.rot_stresslet == "jeffrey", p.dashpot_normal, p.dashpot_tangential, p.kn, p.kt,
            w.S_hyd, w.S_con)
        eh, n1h, n2h, pih = _rheology(w.S_hyd.sum(axis=0), self.volume)
        ec, n1c, n2c, pic = _rheology(w.S_con.sum(axis=0), self.volume)
        return Sample(
            strain=st.strain,
            eta_r=1.0 + eh + ec, N1=n1h + n1c, N2=n2h + n2c, Pi=pih + pic,
            eta_r_hyd=1.0 + eh, N1_hyd=n1h, N2_hyd=n2h, Pi_hyd=pih,
            eta_r_con=ec, N1_con=n1c, N2_con=n2c, Pi_con=pic,
            max_overlap=max_ov, mean_overlap=sum_ov / n_c if n_c else 0.0,
            contact_number=2.0 * n_c / self.N,
            S_hyd=w.S_hyd.copy(), S_con=w.S_con.copy(),
            solver_iterations=w.last_iterations,
        )

    def get_state(self) -> dict:
        """The :class:`EngineState` as a dict of copies (for the checkpoint; see
        :meth:`from_state`)."""
        return self.state.as_dict()

    @classmethod
    def from_state(cls, d: dict, params: ModelParams, threads: int = 1) -> Engine:
        """Rebuild an engine from :meth:`get_state` output, identical to the original."""
        eng = cls.__new__(cls)
        eng._setup(EngineState.from_dict(d), params, threads)
        eng._update_geometry()
        return eng
