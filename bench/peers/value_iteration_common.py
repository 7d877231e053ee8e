"""The fig2-1 value-iteration problem shared by the numpy and scipy.sparse peers: the double
integrator on a 101 x 101 grid over [-5, 5]^2, 21 actions in [-10, 10], dt = 0.1 (exact ZOH
successor), g = x^2/2 + v^2/2 + u^2/10 times dt, gamma = 0.9, Jacobi sweeps until
max |dJ| <= 1e-8, bilinear interpolation clamped at the edges: the same as
bench/value_iteration_bench.cc."""
import numpy as np

LO, HI, DT, GAMMA, TOL = -5.0, 5.0, 0.1, 0.9, 1e-8


def problem(points=101, actions=21):
    xs = np.linspace(LO, HI, points)
    X, V = np.meshgrid(xs, xs, indexing="ij")  # last axis (velocity) fastest, as in gaitlab
    us = np.linspace(-10.0, 10.0, actions)
    return xs, X.ravel(), V.ravel(), us


def successor(X, V, u):
    return X + V * DT + 0.5 * u * DT * DT, V + u * DT


def cost(X, V, u):
    return (0.5 * X * X + 0.5 * V * V + u * u / 10.0) * DT


def stencil(xs, Xn, Vn):
    """Bilinear corner indices and weights of successors on the grid, clamped at its edges."""
    n = len(xs)
    h = xs[1] - xs[0]
    sx = np.clip((Xn - xs[0]) / h, 0, n - 1)
    sv = np.clip((Vn - xs[0]) / h, 0, n - 1)
    ix = np.minimum(sx.astype(np.int64), n - 2)
    iv = np.minimum(sv.astype(np.int64), n - 2)
    fx, fv = sx - ix, sv - iv
    base = ix * n + iv
    idx = [base, base + 1, base + n, base + n + 1]
    w = [(1 - fx) * (1 - fv), (1 - fx) * fv, fx * (1 - fv), fx * fv]
    return idx, w
