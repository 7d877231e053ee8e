"""gaitlab.control: LQR against scipy and the closed form, linearisation, value iteration."""
import math

import numpy as np
import pytest

from gaitlab import control, models
from conftest import interrupt_after_start

scipy_linalg = pytest.importorskip("scipy.linalg")


def test_double_integrator_lqr_is_the_closed_form():
    A, B = control.linearize(models.DoubleIntegrator(), [0, 0], [0])
    np.testing.assert_allclose(A, [[0, 1], [0, 0]], atol=1e-9)
    np.testing.assert_allclose(B, [[0], [1]], atol=1e-9)
    K, S = control.lqr(A, B, np.eye(2), [[1.0]])
    np.testing.assert_allclose(K, [[1, math.sqrt(3)]], atol=1e-10)
    np.testing.assert_allclose(S, [[math.sqrt(3), 1], [1, math.sqrt(3)]], atol=1e-10)


def test_lqr_matches_scipys_riccati_solvers():
    rng = np.random.default_rng(2)
    A = rng.normal(size=(4, 4))
    B = rng.normal(size=(4, 2))
    Q = np.eye(4)
    R = np.diag([1.0, 2.0])
    K, S = control.lqr(A, B, Q, R)
    S_ref = scipy_linalg.solve_continuous_are(A, B, Q, R)
    np.testing.assert_allclose(S, S_ref, rtol=1e-8, atol=1e-8)
    np.testing.assert_allclose(K, np.linalg.solve(R, B.T @ S_ref), rtol=1e-8, atol=1e-8)
    Ad, Bd = control.discretize(A * 0.1, B, 0.1)
    Kd, Sd = control.dlqr(Ad, Bd, Q, R)
    np.testing.assert_allclose(Sd, scipy_linalg.solve_discrete_are(Ad, Bd, Q, R), rtol=1e-8,
                               atol=1e-8)


def test_lqr_shape_errors_name_the_matrix():
    with pytest.raises(ValueError, match="^Q: "):
        control.lqr(np.eye(2), np.ones((2, 1)), np.eye(3), [[1.0]])


def test_linearize_the_pendulum_at_the_upright_and_a_python_function():
    p = models.Pendulum()
    A, B = control.linearize(p, [0.0, 0.0], [0.0])
    np.testing.assert_allclose(A, [[0, 1], [9.8, 0]], atol=1e-8)
    A2, B2 = control.linearize(None, [0.0, 0.0], [0.0],
                               f=lambda x, u: p.derivative(x, u))
    np.testing.assert_allclose(A2, A, atol=1e-6)
    np.testing.assert_allclose(B2, B, atol=1e-6)


@pytest.mark.parametrize("threads", [1, 2])
def test_ctrl_c_stops_one_long_value_iteration_between_sweeps(threads):
    """One call, no chunks: the solve stops at its next sweep and KeyboardInterrupt is raised,
    and a solve after it runs to the end (the stop request was withdrawn)."""
    code = ("import sys, numpy as np, gaitlab\n"
            "from gaitlab import control, models\n"
            "cost = lambda X, U: (X ** 2).sum(axis=1)[:, None] + 0.1 * (U[:, 0] ** 2)[None, :]\n"
            "def solve(sweeps):\n"
            "    return control.value_iteration(models.DoubleIntegrator(max_force=1),\n"
            "        [(-2, 2, 301), (-2, 2, 301)], np.linspace(-1, 1, 3), cost, dt=0.1,\n"
            "        discount=0.999999, tolerance=1e-300, max_sweeps=sweeps,\n"
            f"        threads={threads})\n"
            "print('start', flush=True)\n"
            "try:\n"
            "    solve(10 ** 8)\n"
            "    print('ran to the end', flush=True)\n"
            "except KeyboardInterrupt:\n"
            "    print('interrupted', flush=True)\n"
            "print('after', solve(3)['sweeps'], flush=True)\n")
    out, took = interrupt_after_start(code, 1.0)
    assert took < 5, "not stopped within a few sweeps"
    assert out.split("\n")[:2] == ["interrupted", "after 3"], out


def test_value_iteration_on_the_double_integrator_pushes_toward_the_origin():
    def cost(X, U):
        return (X ** 2).sum(axis=1)[:, None] + 0.1 * (U[:, 0] ** 2)[None, :]

    axes = [(-2, 2, 41), (-2, 2, 41)]
    r = control.value_iteration(models.DoubleIntegrator(max_force=1), axes,
                                np.linspace(-1, 1, 3), cost, dt=0.1, discount=0.95,
                                tolerance=1e-6)
    assert r["value"].shape == (41, 41) and r["policy"].shape == (41, 41, 1)
    assert r["converged"]
    J = r["value"]
    assert J[20, 20] == J.min()  # the origin is the cheapest node
    assert r["policy"][30, 30, 0] == -1 and r["policy"][10, 10, 0] == 1
    r2 = control.value_iteration(models.DoubleIntegrator(max_force=1), axes,
                                 np.linspace(-1, 1, 3), cost, dt=0.1, discount=0.95,
                                 tolerance=1e-6, threads=2)
    assert np.array_equal(r2["value"], J)
