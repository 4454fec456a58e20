"""The CG stopping rule (solver._stopping_tol): the plain tolerance and the warm-start
reduction, for block-Jacobi CG and D-ILU CG (issue 11, docs/simulator.md)."""

import numpy as np
import pytest

from polysusp.sim.solver import (
    RESIDUAL_FLOOR,
    DiluSolver,
    block_inverses,
    matvec,
    pcg,
    solve_direct,
)

from .conftest import random_resistance_system


@pytest.fixture(scope="module")
def system():
    rng = np.random.default_rng(11)
    N = 12
    D, C, pi, pj, active, na, b = random_resistance_system(rng, N, 30, spread=3, contact_every=5,
                                                           beta_n=8.0, kn=2000.0, kt=1000.0)
    Dinv = np.zeros_like(D)
    assert block_inverses(D, Dinv) == -1
    exact = solve_direct(D, C, pi, pj, active, na, b)
    return D, C, pi, pj, active, na, b, Dinv, exact, rng


def relative_residual(system, y):
    D, C, pi, pj, active, na, b = system[:7]
    out = np.zeros_like(y)
    matvec(D, C, pi, pj, active, na, y, out)
    return np.linalg.norm(b - out) / np.linalg.norm(b)


def solve(system, kind, y, tol, reduction):
    D, C, pi, pj, active, na, b, Dinv = system[:8]
    N = D.shape[0]
    if kind == "pcg":
        work = [np.zeros((N, 6)) for _ in range(4)]
        it, res = pcg(D, C, pi, pj, active, na, np.zeros((1, N, 6)), Dinv, b, y, tol, 5000,
                      *work, reduction)
    else:
        it, res, used = DiluSolver(N).solve(D, C, pi, pj, active, na, Dinv, b, y, tol, 5000,
                                            reduction)
        assert used == "dilu"
    return it, res


def warm_start(system, rel):
    """The exact solution perturbed so that its relative residual is about ``rel``."""
    exact, rng = system[8], system[9]
    y = exact + rng.normal(size=exact.shape)
    r1 = relative_residual(system, y)
    return exact + (y - exact) * (rel / r1)


@pytest.mark.parametrize("kind", ["pcg", "dilu"])
def test_plain_rule_accepts_a_warm_start_within_tolerance(system, kind):
    y = warm_start(system, 1e-4)
    y0 = y.copy()
    it, res = solve(system, kind, y, 1e-3, 1.0)
    assert it == 0 and np.array_equal(y, y0) and res == pytest.approx(1e-4, rel=1e-6)


@pytest.mark.parametrize("kind", ["pcg", "dilu"])
def test_reduction_improves_a_warm_start_within_tolerance(system, kind):
    """reduction 0.03: a start already at 1e-4 < tol = 1e-3 is still improved 30-fold."""
    y = warm_start(system, 1e-4)
    it, res = solve(system, kind, y, 1e-3, 0.03)
    assert it > 0 and res <= 0.03 * 1e-4
    assert relative_residual(system, y) == pytest.approx(res, rel=1e-3, abs=1e-13)


@pytest.mark.parametrize("kind", ["pcg", "dilu"])
def test_reduction_never_asks_beyond_the_floor_or_the_tolerance(system, kind):
    # an essentially exact start: no iterations, no failure
    it, res = solve(system, kind, system[8].copy(), 1e-3, 0.03)
    assert it == 0 and res <= RESIDUAL_FLOOR
    # a poor start: the plain tolerance binds (0.03 of the start's residual is looser)
    y = warm_start(system, 0.5)
    it, res = solve(system, kind, y, 1e-3, 0.03)
    assert it > 0 and res <= 1e-3
    # a tolerance tighter than the floor is honoured
    y = warm_start(system, 1e-4)
    it, res = solve(system, kind, y, 1e-12, 0.03)
    assert res <= 1e-12
