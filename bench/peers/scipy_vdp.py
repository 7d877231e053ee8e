#!/usr/bin/python3
"""The scipy peer: the Van der Pol return map (mu = 0.2) written the way a scipy user would,
with scipy.integrate.solve_ivp and a terminal event on the section x = 0, xdot > 0.

Same problem as bench/vdp_setup.h: rtol = atol = 1e-10, the same starting velocities, each
evaluation one return from (0, v0). Both RK45 and DOP853 are timed; the faster is reported.
Run with Debian's /usr/bin/python3 (python3-scipy). Prints one JSON object on stdout.
"""
import json
import math
import sys
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp

# Keep in step with bench/vdp_setup.h.
MU = 0.2
TOLERANCE = 1e-10
FIXED_POINT_VELOCITY = 2.0070786528575
STARTS = [1.0, 1.5, FIXED_POINT_VELOCITY, 2.5, 3.0]
FIXED_POINT_START = 2
MAX_RETURN_TIME = 50.0


def vdp(t, y):
    return [y[1], -MU * (y[0] * y[0] - 1.0) * y[1] - y[0]]


def rising_section():
    """The event x = 0 crossed upward, armed only once the trajectory has been seen at x < 0.

    solve_ivp counts g going from 0 to > 0 as an upward crossing, so an event that is simply
    x would fire at once at the start, which lies on the section. Until armed the event
    reports -1: negative like x on the approach to the return, so arming adds no crossing.
    """
    armed = False

    def event(t, y):
        nonlocal armed
        if not armed:
            if y[0] >= 0:
                return -1.0
            armed = True
        return y[0]

    event.terminal = True
    event.direction = 1
    return event


def return_once(v0, method):
    sol = solve_ivp(vdp, (0.0, MAX_RETURN_TIME), [0.0, v0], method=method, rtol=TOLERANCE,
                    atol=TOLERANCE, events=rising_section())
    if sol.status != 1 or len(sol.t_events[0]) != 1:
        raise RuntimeError(f"{method}: no return from v0 = {v0}: {sol.message}")
    return sol.y_events[0][0][1], sol.t_events[0][0], sol.nfev


def measure(method, seconds):
    velocities = [return_once(v0, method)[0] for v0 in STARTS]  # also a warm-up
    # CPU time, like Google Benchmark's items_per_second for the single-threaded C++ contenders.
    evals = 0
    start_cpu, start_wall = time.process_time(), time.perf_counter()
    while True:
        for v0 in STARTS:
            return_once(v0, method)
        evals += len(STARTS)
        elapsed = time.process_time() - start_cpu
        if elapsed >= seconds:
            break
    wall = time.perf_counter() - start_wall
    nfev = sum(return_once(v0, method)[2] for v0 in STARTS) / len(STARTS)
    return {
        "name": f"scipy solve_ivp {method}",
        "evals_per_s": evals / elapsed,
        "return_velocity": velocities[FIXED_POINT_START],
        "return_velocities": velocities,
        "rhs_evals_per_return": nfev,
        "evaluations": evals,
        "cpu_seconds": elapsed,
        "wall_seconds": wall,
    }


def main():
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 3.0
    runs = [measure(m, seconds) for m in ("RK45", "DOP853")]
    best = max(runs, key=lambda r: r["evals_per_s"])
    out = dict(best)
    out["methods"] = runs
    out["scipy_version"] = scipy.__version__
    out["numpy_version"] = np.__version__
    out["python_version"] = sys.version.split()[0]
    json.dump(out, sys.stdout, indent=2)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
