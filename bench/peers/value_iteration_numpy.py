"""Peer 1: plain vectorised numpy value iteration on the fig2-1 problem, recomputing the
successors' interpolation every sweep. Prints sweeps, seconds and backups/s.
Run: /usr/bin/python3 bench/peers/value_iteration_numpy.py"""
import time

import numpy as np

from value_iteration_common import GAMMA, TOL, cost, problem, stencil, successor


def solve(points=101, actions=21):
    xs, X, V, us = problem(points, actions)
    J = np.zeros(X.size)
    sweeps = 0
    start = time.perf_counter()
    while True:
        best = np.full(X.size, np.inf)
        for u in us:
            Xn, Vn = successor(X, V, u)
            idx, w = stencil(xs, Xn, Vn)
            q = cost(X, V, u) + GAMMA * sum(wk * J[ik] for ik, wk in zip(idx, w))
            np.minimum(best, q, out=best)
        sweeps += 1
        change = np.max(np.abs(best - J))
        J = best
        if change <= TOL:
            break
    seconds = time.perf_counter() - start
    return J, sweeps, seconds, sweeps * X.size * len(us) / seconds


if __name__ == "__main__":
    J, sweeps, seconds, rate = solve()
    print(f"numpy 101x101x21: sweeps {sweeps}  time {seconds:.3f} s  "
          f"{rate / 1e6:.1f} M backups/s  J(0)={J[J.size // 2]:.9f}")
