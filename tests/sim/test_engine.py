"""Engine-level verification (docs/model.md §11.3-11.6)."""

import math

import numpy as np
import pytest

from polysusp.sim.engine import Engine
from polysusp.sim.params import LFDEM_SCHEME, ModelParams

from .conftest import REFERENCE
from .conftest import STATIC as STATIC_REF
from .conftest import STATIC_TEAM as STATIC

L_STATIC = STATIC_REF["box"]


def _static_engine(**kw):
    d = np.loadtxt(STATIC)
    return Engine(d[:, :3], d[:, 3], (L_STATIC,) * 3, ModelParams(mu=0.0, **kw))


@pytest.mark.parametrize(
    "kw,expected",
    [(c["params"], (c["eta_r"], c["N1"], c["N2"], c["Pi"])) for c in STATIC_REF["case"]],
)
def test_static_check_against_lfdem(kw, expected):
    """docs/model.md §11.4: stress of a 200-particle configuration to 6 digits (745 lubricated pairs)."""
    e = _static_engine(solver_tol=1e-12, **kw)
    s = e.sample()
    assert int((e.pairs.kind == 1).sum()) == STATIC_REF["lubricated_pairs"]
    got = (s.eta_r, s.N1, s.N2, s.Pi)
    np.testing.assert_allclose(got, expected, atol=1.5e-6)
    assert s.contact_number == 0.0


def test_power_identity_jeffrey_variant():
    """docs/model.md §11.6: V sigma_xy = E:R_SE:E - Y^T R_FU Y for the Jeffrey-consistent variant."""
    ref = REFERENCE["power_identity"]
    e = _static_engine(solver="direct", **ref["params"])
    s = e.sample()
    lhs = (s.eta_r - 1.0) * e.volume / (6 * math.pi)
    rhs = ref["strain_forcing_term"] - ref["dissipation_term"]
    assert ref["lhs"] == pytest.approx(rhs, abs=1e-5)
    assert lhs == pytest.approx(ref["lhs"], abs=2e-5)


@pytest.mark.parametrize("solver", ["pcg", "dilu"])
def test_cg_equals_direct_on_static_configuration(solver):
    a = _static_engine(sd_coeff=1.0, solver="direct").sample()
    b = _static_engine(sd_coeff=1.0, solver=solver, solver_tol=1e-10).sample()
    assert b.eta_r == pytest.approx(a.eta_r, rel=1e-8)
    np.testing.assert_allclose(b.S_hyd, a.S_hyd, atol=1e-7)


def test_sample_fields_are_the_interface_fields_and_the_driver_series():
    """engine.Sample extends engine_api.EngineSample (one list of fields); its scalars are
    the series the driver fills from a sample."""
    from dataclasses import fields

    from polysusp.sim.engine import Sample
    from polysusp.sim.engine_api import SAMPLE_SERIES, EngineSample
    from polysusp.sim.output import SERIES
    from polysusp.sim.run import SAMPLE_FIELDS

    names = [f.name for f in fields(EngineSample)]
    assert [f.name for f in fields(Sample)] == [*names, "strain", "solver_iterations"]
    assert list(SAMPLE_SERIES) == [n for n in names if n not in ("S_hyd", "S_con")]
    assert set(SAMPLE_SERIES) == set(SAMPLE_FIELDS) and set(SAMPLE_SERIES) <= set(SERIES)
    e = Engine(np.array([[5.0, 5.0, 5.0]]), np.array([1.0]), (20, 20, 20), ModelParams())
    assert isinstance(e.sample(), EngineSample)


def test_isolated_sphere_moves_affinely():
    e = Engine(np.array([[5.0, 5.0, 5.0]]), np.array([1.0]), (20, 20, 20), ModelParams())
    s = e.sample()
    assert s.eta_r == 1.0 and s.N1 == 0.0 and s.N2 == 0.0 and s.Pi == 0.0
    x0 = e.x.copy()
    e.step()
    assert np.allclose(e.x[0], x0[0] + [e.last_dt * x0[0, 1], 0, 0])


def test_stress_symmetric_momentum_conserved_and_relabelling_invariant():
    e = _static_engine(sd_coeff=1.0, solver_tol=1e-12)
    s = e.sample()
    for S in (s.S_hyd, s.S_con):
        assert np.allclose(S, np.transpose(S, (0, 2, 1)))
    # sum_i a_i V_i = 0 (uniform one-body drag, pairwise forces only)
    momentum = (e.a[:, None] * e.state.Y[:, :3]).sum(axis=0)
    assert np.abs(momentum).max() < 1e-8
    d = np.loadtxt(STATIC)
    perm = np.random.default_rng(0).permutation(len(d))
    e2 = Engine(d[perm, :3], d[perm, 3], (L_STATIC,) * 3,
                ModelParams(mu=0.0, sd_coeff=1.0, solver_tol=1e-12))
    s2 = e2.sample()
    assert s2.eta_r == pytest.approx(s.eta_r, rel=1e-10)
    np.testing.assert_allclose(s2.S_hyd, s.S_hyd[perm], atol=1e-8)


def test_lees_edwards_invariance_under_translation():
    """docs/model.md §11.6: at strain with s_LE != 0, shifting all particles by (0, Ly/2, 0) and
    re-wrapping describes the same sheared lattice."""
    d = np.loadtxt(STATIC)
    strain = 0.37
    p = ModelParams(mu=0.0, sd_coeff=1.0, solver_tol=1e-12)
    e1 = Engine(d[:, :3], d[:, 3], (L_STATIC,) * 3, p, strain=strain)
    x2 = d[:, :3] + [0.0, L_STATIC / 2, 0.0]
    e2 = Engine(x2, d[:, 3], (L_STATIC,) * 3, p, strain=strain)
    s1, s2 = e1.sample(), e2.sample()
    assert e1.s_le > 0
    assert int((e1.pairs.kind == 1).sum()) == int((e2.pairs.kind == 1).sum())
    assert s2.eta_r == pytest.approx(s1.eta_r, rel=1e-9)
    assert s2.N2 == pytest.approx(s1.N2, rel=1e-7)
    np.testing.assert_allclose(e2.state.Y, e1.state.Y, atol=1e-8)


@pytest.mark.parametrize("ai,aj,h,expected",
                         [(*c["radii"], c["gap"], c["speed"]) for c in REFERENCE["squeeze"]])
def test_two_sphere_squeeze_speed(ai, aj, h, expected):
    """docs/model.md §11.3: approach speed under equal and opposite forces F = 1 (normal model)."""
    x = np.array([[10.0, 10.0, 10.0], [10.0 + ai + aj + h, 10.0, 10.0]])
    e = Engine(x, np.array([ai, aj]), (40, 40, 40), ModelParams(lubrication="normal", mu=0.0))
    e._solve()  # assemble at the current geometry
    e.work.b[:] = 0.0
    e.work.b[0, 0], e.work.b[1, 0] = 1.0, -1.0  # push together along x (n points from 0 to 1)
    from polysusp.sim.solver import solve_direct

    Y = solve_direct(e.work.D, e.pairs.C, e.state.pi, e.state.pj, e.pairs.active,
                     e.pairs.n_active, e.work.b)
    w = Y[0, 0] - Y[1, 0]
    assert w == pytest.approx(expected, rel=2e-6)


# docs/model.md §11.5 milestones for a_B = 1 (d_max = 1e-3): strain -> (dx, dy, gap or None)
MILESTONES_EQUAL = {m["strain"]: (m["dx"], m["dy"], m.get("gap"))
                    for m in REFERENCE["encounter"]["milestone"]}


#: the engine's defaults (implicit springs, disp_max 2e-3, CG tolerance 1e-3 with the
#: warm-start reduction) and LF_DEM's settings (explicit, 1e-3, tight solves)
SCHEMES = {"defaults": {},
           "lfdem": LFDEM_SCHEME}


@pytest.mark.parametrize("scheme", SCHEMES)
@pytest.mark.parametrize("aB,dy_ref,contact", [(c["aB"], c["dy_final"], c["contact"])
                                                for c in REFERENCE["encounter"]["case"]])
def test_two_sphere_encounter_in_shear(aB, dy_ref, contact, scheme):
    """docs/model.md §11.5: reversible equal pair, irreversible 1:4 pair (mu = 0), with the
    engine's defaults and with LF_DEM's settings (milestones printed for disp_max 1e-3)."""
    x = np.array([[16.0, 30.25, 30.0], [23.0 + aB, 29.75, 30.0]])
    e = Engine(x, np.array([1.0, aB]), (60, 60, 60),
               ModelParams(mu=0.0, kn=1e4, kt=5e3, tc=1e-3, **SCHEMES[scheme]))
    touched = False
    stops = sorted(MILESTONES_EQUAL) + [25.0] if aB == 1.0 else [25.0]
    for stop in stops:
        while e.strain < stop - 1e-12:
            e.step(max_dt=stop - e.strain)
            touched |= bool(e.state.in_contact.any())
        d = e.x[1] - e.x[0]
        d[0] -= 60.0 * np.round(d[0] / 60.0)
        if stop in MILESTONES_EQUAL:
            dx, dy, h = MILESTONES_EQUAL[stop]
            assert d[0] == pytest.approx(dx, abs=2e-3) and d[1] == pytest.approx(dy, abs=2e-3)
            if h is not None:
                assert np.linalg.norm(d) - 2.0 == pytest.approx(h, rel=0.03)
    dy = e.x[1, 1] - e.x[0, 1]
    assert dy == pytest.approx(dy_ref, abs=3e-4)
    assert touched == contact


def test_frictional_run_coulomb_never_violated_and_restart_is_exact():
    d = np.loadtxt(STATIC)
    p = ModelParams(mu=0.2, kn=2000.0, disp_max=2e-3)
    e = Engine(d[:, :3], d[:, 3], (L_STATIC,) * 3, p)
    for _ in range(150):
        e.step()
        on = e.state.in_contact != 0
        abar = 0.5 * (e.a[e.state.pi[on]] + e.a[e.state.pj[on]])
        fn = p.kn * abar * (-e.pairs.gap[on])
        ft = p.kt * abar * np.linalg.norm(e.state.xi[on], axis=1)
        assert np.all(ft <= p.mu * fn * (1 + 1e-12) + 1e-15)
        # stretch stays in the tangent plane
        assert np.all(np.abs((e.state.xi[on] * e.pairs.nvec[on]).sum(axis=1)) < 1e-12)
    assert on.sum() > 0
    s = e.sample()
    assert s.max_overlap > 0 and s.contact_number > 0
    # contact, dashpot and lubrication forces are pairwise: sum of b's forces is zero, so
    # sum_i a_i V_i = -(sum of the solver residual) <= sqrt(N) tol |b|
    assert np.abs(e.work.b[:, :3].sum(axis=0)).max() < 1e-9 * np.abs(e.work.b).max()
    bound = np.sqrt(e.N) * p.solver_tol * np.linalg.norm(e.work.b)
    assert np.abs((e.a[:, None] * e.state.Y[:, :3]).sum(axis=0)).max() < bound
    state = e.get_state()
    e2 = Engine.from_state(state, p)
    for _ in range(20):
        e.step()
        e2.step()
    assert np.array_equal(e.x, e2.x) and e.strain == e2.strain
    assert np.array_equal(e.state.xi, e2.state.xi)


@pytest.mark.parametrize("kn", [2.0e4, 5.0e4, 2.0e5])
def test_step_shrinks_as_step_kn_over_kn_above_step_kn(kn):
    """ModelParams.step_disp: above step_kn the step bound is step_kn / (kn g) of the fixed
    bound (LF_DEM's, step_kn = inf), at or below it the same; g = 2.4^2 / 5.6 for the static
    configuration's radii 1 and 1.4. With explicit springs the solve does not depend on the
    bound, so the first step's dt shows the ratio to rounding."""
    d = np.loadtxt(STATIC)
    g = 2.4**2 / (4 * 1.4)

    def first_dt(step_kn):
        p = ModelParams(mu=0.2, kn=kn, springs="explicit", step_kn=step_kn)
        assert p.step_disp() == p.disp_max * min(1.0, step_kn / kn)
        e = Engine(d[:, :3], d[:, 3], (L_STATIC,) * 3, p)
        assert e.rate_factor == pytest.approx(g, rel=1e-12)
        return e.step()

    expected = min(1.0, 5.0e4 / (kn * g))
    assert first_dt(5.0e4) / first_dt(math.inf) == pytest.approx(expected, rel=1e-12)


def test_pair_rate_factor_is_one_for_equal_spheres_and_grows_with_the_size_ratio():
    """(a_min + a_max)^2 / (4 a_min a_max): 1 for equal radii, 25/16 for a ratio of 4, the same
    for any scale and for the ratio inverted, and set by the extremes alone."""
    from polysusp.sim.params import pair_rate_factor

    assert pair_rate_factor(np.full(7, 1.3)) == 1.0
    assert pair_rate_factor([1.0, 4.0]) == pytest.approx(25 / 16, rel=1e-15)
    assert pair_rate_factor([0.3, 1.2, 0.5, 0.9]) == pytest.approx(25 / 16, rel=1e-15)
    assert pair_rate_factor([2.0, 3.0]) == pytest.approx(pair_rate_factor([1.0, 1.5]), rel=1e-15)


@pytest.mark.parametrize("kn", [2.0e4, 3.5e4, 1.0e5])
def test_step_shrinks_with_the_pair_rate_factor_of_unequal_spheres(kn):
    """Radii 1:4 (rate factor 25/16): the bound is step_kn / (kn 25/16) of the fixed one where
    kn 25/16 exceeds step_kn (kn 3.5e4, 1e5), the fixed one below (kn 2e4)."""
    from polysusp.sim.initial import random_configuration

    a = np.where(np.arange(40) % 8 == 0, 4.0, 1.0)
    x, box = random_configuration(a, 0.3, 2)

    def first_dt(step_kn):
        p = ModelParams(mu=0.2, kn=kn, springs="explicit", step_kn=step_kn)
        e = Engine(x, a, box, p)
        assert e.rate_factor == pytest.approx(25 / 16, rel=1e-15)
        return e.step()

    expected = min(1.0, 5.0e4 / (kn * 25 / 16))
    assert first_dt(5.0e4) / first_dt(math.inf) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("springs", ["implicit", "midpoint"])
def test_implicit_springs_follow_the_explicit_scheme_in_half_the_steps(springs):
    """Dense frictional start (N = 60, phi = 0.6, kn = 5e4): implicit sticking springs at
    the engine's defaults (disp_max 2e-3, CG tolerance 1e-3 with the warm-start reduction)
    track LF_DEM's settings (explicit predictor-corrector, disp_max 1e-3, tight solves):
    mean eta_r over strain 0.02-0.06 within 1 % (measured -0.28 % implicit, -0.58 % midpoint)
    with at most 60 % of the steps (45 against 93)."""
    from polysusp.sim.engine import IMPLICIT_FRACTION
    from polysusp.sim.params import SPRINGS

    assert tuple(IMPLICIT_FRACTION) == SPRINGS
    from polysusp.sim.initial import random_configuration

    a = np.ones(60)
    x, box = random_configuration(a, 0.6, 3)

    def run(**kw):
        e = Engine(x, a, box, ModelParams(mu=0.2, kn=5e4, **kw))
        eta = []
        while e.strain < 0.06 - 1e-12:
            e.step(max_dt=0.06 - e.strain)
            if e.strain > 0.02:
                eta.append(e.sample().eta_r)
        return np.mean(eta), e.n_steps

    ref, n_ref = run(**SCHEMES["lfdem"])
    new, n_new = run(springs=springs)
    print(f"{springs}: {new / ref - 1:+.2%}, steps {n_new} vs {n_ref}")
    assert new == pytest.approx(ref, rel=0.01)
    assert n_new < 0.6 * n_ref
