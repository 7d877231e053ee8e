"""Peer: scipy.linalg.solve_continuous_are / solve_discrete_are on random stabilisable systems
of sizes 2..50. Writes the systems and scipy's solutions to a text file that
bench/lqr_bench.cc reads (GAITLAB_LQR_SYSTEMS=<file>) to report its relative error against
scipy, and prints scipy's time per solve.
Run: /usr/bin/python3 bench/peers/lqr_scipy.py /tmp/lqr_systems.txt"""
import sys
import time

import numpy as np
import scipy.linalg as la

SIZES = [2, 5, 10, 20, 50]


def systems(seed=2026):
    rng = np.random.default_rng(seed)
    for n in SIZES:
        m = max(1, n // 4)
        for kind in ("continuous", "discrete"):
            A = rng.standard_normal((n, n))
            if kind == "discrete":
                A /= np.sqrt(n)  # spectral radius about 1
            B = rng.standard_normal((n, m))
            L = rng.standard_normal((n, n))
            Q = L @ L.T / n + 0.1 * np.eye(n)
            M = rng.standard_normal((m, m))
            R = M @ M.T + np.eye(m)
            yield kind, A, B, Q, R


def timed(f, *args):
    reps, start = 0, time.perf_counter()
    while True:
        X = f(*args)
        reps += 1
        if time.perf_counter() - start > 0.2 and reps >= 3:
            return X, (time.perf_counter() - start) / reps


def main(path):
    with open(path, "w") as out:
        for kind, A, B, Q, R in systems():
            solver = la.solve_continuous_are if kind == "continuous" else la.solve_discrete_are
            X, seconds = timed(solver, A, B, Q, R)
            n, m = B.shape
            out.write(f"{kind} {n} {m} {seconds:.9e}\n")
            for M in (A, B, Q, R, X):
                out.write(" ".join(f"{v:.17e}" for v in M.ravel()) + "\n")
            print(f"scipy {kind:10s} n={n:2d} m={m:2d}: {seconds * 1e6:10.1f} us")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "/tmp/lqr_systems.txt")
