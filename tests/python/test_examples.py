"""The worked examples of examples/python run as a user runs them (small sizes)."""
import os
import subprocess
import sys

import numpy as np

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python")


def run(script, *args):
    out = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *args],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_compass_gait_basin_example():
    text = run("compass_gait_basin.py", "--points", "12", "--threads", "2")
    assert "stable: True" in text
    walks = float(text.split("initial conditions: ")[1].split("%")[0])
    assert 5 < walks < 95  # the slice holds both walking and falling starts


def test_toddler_actor_critic_example_learns():
    sys.path.insert(0, EXAMPLES)
    try:
        import toddler_actor_critic as ac
    finally:
        sys.path.pop(0)
    w, costs = ac.learn(strides=60, seed=1)
    assert np.all(np.isfinite(costs)) and len(costs) == 60
    assert np.any(w != 0)
    text = run("toddler_actor_critic.py", "--strides", "20")
    assert "20 strides" in text
