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
    w, costs = ac.learn(strides=200, seed=2)
    assert np.all(np.isfinite(costs)) and len(costs) == 200
    # From w = 0 (the passive rocking, whose roll rate at the section decays) the cost per stride
    # falls to well under half: the policy learns to pump the roll toward x_d.
    assert costs[-40:].mean() < 0.5 * costs[:40].mean()
    text = run("toddler_actor_critic.py", "--strides", "20")
    assert "20 strides" in text
