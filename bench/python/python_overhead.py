"""The overhead of calling gaitlab from Python (issue 17's targets), against bench/python/
cpp_peer.cc doing the same work in C++:
  (each the best of --repeats runs, default 3, on both sides)
  - 10⁴ compass-gait step-map evaluations (one batch call), 1 and 2 threads;
  - HopperTask.cost_batch of 8 weight vectors over 20 drops, 1 and 2 threads;
  - Toddler-v0 steps per second through step() and simulated time over wall time.

    PYTHONPATH=build/python python3 bench/python/python_overhead.py [--repeats 7] [--peer build/gaitlab_python_bench_peer]
"""
import argparse
import json
import os
import subprocess
import time

import numpy as np

import gaitlab
from gaitlab import envs


def timed(f, repeats=3):
    """The best wall time of `repeats` calls, and the last result."""
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        r = f()
        best = min(best, time.perf_counter() - t0)
    return best, r


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser()
    parser.add_argument("--peer", default=os.path.join(here, "..", "..", "build",
                                                        "gaitlab_python_bench_peer"))
    parser.add_argument("--toddler-steps", type=int, default=3000)
    parser.add_argument("--repeats", type=int, default=3, help="best of this many runs, both sides")
    args = parser.parse_args()
    out = {}

    walker = gaitlab.models.CompassGait()
    step = walker.step_map(t_max=3.0)
    fp = gaitlab.analysis.find_fixed_point(step, [-0.22, 1.09, 0.38])
    i = np.arange(10000)
    X = fp.x + 0.05 * np.column_stack([np.sin(1.1 * i), np.sin(2.3 * i), np.sin(3.7 * i)])
    for threads in (1, 2):
        out[f"compass_map_10k_s_{threads}"], _ = timed(lambda: step.batch(X, threads=threads),
                                                       args.repeats)

    task = gaitlab.tasks.HopperTask()
    drops = task.sample_drops(20, seed=1)
    n = task.parameter_count
    j, k = np.arange(8)[:, None], np.arange(n)[None, :]
    W = 0.01 * (((31 * j + 17 * k) % 101) / 50.0 - 1.0)
    for threads in (1, 2):
        t, J = timed(lambda: task.cost_batch(W, drops, threads=threads), args.repeats)
        out[f"hopper_cost_batch_s_{threads}"] = t
        out[f"hopper_cost_sum_{threads}"] = float(sum(J.tolist()))  # row means, in order

    env = envs.make("gaitlab/Toddler-v0", max_episode_steps=10**9)
    env.reset(seed=1, options={"roll_rate": 0.8})
    a = np.zeros(4)
    t0 = time.perf_counter()
    for _ in range(args.toddler_steps):
        _, _, term, _, info = env.step(a)
        if term:
            env.reset()
    wall = time.perf_counter() - t0
    out["toddler_steps_per_s"] = args.toddler_steps / wall
    out["toddler_real_time_factor"] = info["time"] / wall

    peer = None
    if os.path.exists(args.peer):
        peer = json.loads(subprocess.run([args.peer, str(args.repeats)], capture_output=True, text=True,
                                         check=True).stdout)
    print(f"{'':34s} {'python':>10s} {'c++':>10s} {'ratio':>7s}")
    for key in ("compass_map_10k_s_1", "compass_map_10k_s_2", "hopper_cost_batch_s_1",
                "hopper_cost_batch_s_2"):
        c = peer[key] if peer else float("nan")
        print(f"{key:34s} {out[key]:10.4f} {c:10.4f} {out[key] / c:7.3f}")
    if peer:
        print("hopper costs identical to C++:", out["hopper_cost_sum_1"] == peer["hopper_cost_sum_1"]
              and out["hopper_cost_sum_2"] == peer["hopper_cost_sum_2"])
    print(f"Toddler-v0: {out['toddler_steps_per_s']:.0f} steps/s, "
          f"{out['toddler_real_time_factor']:.1f}× real time")
    return out


if __name__ == "__main__":
    main()
