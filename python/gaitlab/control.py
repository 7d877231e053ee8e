"""Optimal control (thesis chapter 2): LQR as pydrake returns it, linearisation, and value
iteration on a state grid."""
from __future__ import annotations

import numpy as np

from . import _gaitlab


def lqr(A, B, Q, R, *, discount_rate: float = 0.0):
    """Continuous infinite-horizon LQR: (K, S) with u = −Kx and cost-to-go xᵀSx (pydrake's
    LinearQuadraticRegulator order). discount_rate = 1/τ discounts the cost by e^{−t/τ}."""
    return _gaitlab.lqr(A, B, Q, R, discount_rate)


def dlqr(A, B, Q, R, *, discount: float = 1.0):
    """Discrete infinite-horizon LQR on Σ γⁿ(xᵀQx + uᵀRu): (K, S)."""
    return _gaitlab.dlqr(A, B, Q, R, discount)


def discretize(A, B, dt: float):
    """Zero-order-hold discretisation (A_d, B_d) over dt."""
    return _gaitlab.discretize(A, B, dt)


def linearize(model, x0, u0=None, *, h: float = 1e-6, f=None):
    """(A, B) of ẋ ≈ f(x0, u0) + A(x − x0) + B(u − u0) by central differences.

    model: a controlled gaitlab model (DoubleIntegrator, Pendulum, CartPole, Hopper), or None
    with ``f(x, u)`` a Python function (numpy arrays in and out).
    """
    if model is not None:
        if u0 is None:
            u0 = np.zeros(model.input_dim)
        return model.linearize(x0, u0, h)
    x0 = np.asarray(x0, dtype=float)
    u0 = np.atleast_1d(np.asarray(0.0 if u0 is None else u0, dtype=float))
    cols_a, cols_b = [], []
    for j in range(x0.size):
        d = np.zeros_like(x0)
        d[j] = h * max(1.0, abs(x0[j]))
        cols_a.append((np.asarray(f(x0 + d, u0)) - np.asarray(f(x0 - d, u0))) / (2 * d[j]))
    for j in range(u0.size):
        d = np.zeros_like(u0)
        d[j] = h * max(1.0, abs(u0[j]))
        cols_b.append((np.asarray(f(x0, u0 + d)) - np.asarray(f(x0, u0 - d))) / (2 * d[j]))
    return np.column_stack(cols_a), np.column_stack(cols_b)


def value_iteration(model, axes, actions, cost, *, dt: float = 0.1, discount: float = 0.9,
                    substeps: int = 1, tolerance: float = 1e-8, max_sweeps: int = 100000,
                    threads: int = 1, interpolation: str = "multilinear") -> dict:
    """Value iteration J(x) ← min_u g(x, u) dt + γ J(F(x, u)) on a grid (thesis 2.4.2), for the
    DoubleIntegrator or the Pendulum.

    axes: one (min, max, points) or (min, max, points, periodic) per state component.
    actions: (A, m) inputs (saturated to the model's limits).
    cost: g(X, U) for X (N, n) the grid nodes and U (A, m) the actions, returning (N, A), the
        cost per unit time — evaluated once, in numpy.
    Returns dict(value, policy, action_index, sweeps, max_change, converged, nodes) with value
    and action_index shaped like the grid and policy (grid..., m).
    """
    axes = [tuple(a) + (False,) if len(a) == 3 else tuple(a) for a in axes]
    if isinstance(model, _gaitlab.DoubleIntegrator):
        name = "value_iteration_double_integrator"
    elif isinstance(model, _gaitlab.Pendulum):
        name = "value_iteration_pendulum"
    else:
        raise ValueError(f"model: value iteration is bound for DoubleIntegrator and Pendulum, "
                         f"not {type(model).__name__}")
    nodes = getattr(_gaitlab, name + "_nodes")(model, axes)
    U = np.asarray(actions, dtype=float)
    if U.ndim == 1:
        U = U[:, None]
    table = np.ascontiguousarray(cost(nodes, U), dtype=float)
    if table.shape != (nodes.shape[0], U.shape[0]):
        raise ValueError(f"cost: expected shape {(nodes.shape[0], U.shape[0])}, got {table.shape}")
    r = getattr(_gaitlab, name)(model, axes, U, table, dt=dt, discount=discount,
                                substeps=substeps, tolerance=tolerance, max_sweeps=max_sweeps,
                                threads=threads, interpolation=interpolation)
    r["nodes"] = nodes
    return r
