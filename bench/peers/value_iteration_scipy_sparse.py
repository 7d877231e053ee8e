"""Peer 2 (the strong one): the successors' interpolation precomputed once as one sparse matrix
per action (scipy.sparse CSR) and each sweep J <- min_a (c_a + gamma P_a J). Prints sweeps,
seconds (sweeps only, and the set-up) and backups/s; single-threaded (scipy's sparse matvec is).
Run: /usr/bin/python3 bench/peers/value_iteration_scipy_sparse.py"""
import time

import numpy as np
import scipy.sparse as sp

from value_iteration_common import GAMMA, TOL, cost, problem, stencil, successor


def solve(points=101, actions=21):
    xs, X, V, us = problem(points, actions)
    n = X.size
    t0 = time.perf_counter()
    mats, costs = [], []
    rows = np.arange(n)
    for u in us:
        Xn, Vn = successor(X, V, u)
        idx, w = stencil(xs, Xn, Vn)
        P = sp.csr_matrix((np.concatenate(w), (np.tile(rows, 4), np.concatenate(idx))),
                          shape=(n, n))
        mats.append((GAMMA * P).tocsr())
        costs.append(cost(X, V, u))
    setup = time.perf_counter() - t0
    J = np.zeros(n)
    sweeps = 0
    start = time.perf_counter()
    while True:
        best = costs[0] + mats[0] @ J
        for P, c in zip(mats[1:], costs[1:]):
            np.minimum(best, c + P @ J, out=best)
        sweeps += 1
        change = np.max(np.abs(best - J))
        J = best
        if change <= TOL:
            break
    seconds = time.perf_counter() - start
    return J, sweeps, seconds, setup, sweeps * n * len(us) / seconds


if __name__ == "__main__":
    J, sweeps, seconds, setup, rate = solve()
    print(f"scipy.sparse 101x101x21: sweeps {sweeps}  time {seconds:.3f} s (+ set-up "
          f"{setup:.3f} s)  {rate / 1e6:.1f} M backups/s  J(0)={J[J.size // 2]:.9f}")
