"""The environments: gymnasium's check_env checks (repeated here, gymnasium not being in
Debian), the physics of each step, and the threaded vector env."""
import math

import numpy as np
import pytest

from gaitlab import envs

IDS = list(envs.ENVIRONMENTS)


def short(env_id):
    kw = {"gaitlab/Toddler-v0": {"max_episode_steps": 50},
          "gaitlab/ToddlerStride-v0": {"max_episode_steps": 3},
          "gaitlab/Hopper-v0": {"horizon": 0.5},
          "gaitlab/CompassGait-v0": {"max_episode_steps": 15}}[env_id]
    return envs.make(env_id, **kw)


@pytest.mark.parametrize("env_id", IDS)
def test_conformance(env_id):
    env = short(env_id)
    envs.check_env(env, steps=8)
    env.close()


def test_a_wrong_action_is_named():
    env = envs.make("gaitlab/CompassGait-v0")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="^action: expected shape"):
        env.step([0.0, 1.0])
    with pytest.raises(ValueError, match="^action: must be finite"):
        env.step([float("nan")])


def test_unknown_id_is_named():
    with pytest.raises(ValueError, match="env_id"):
        envs.make("gaitlab/Nope-v0")


def test_compass_gait_walks_passively_with_zero_torque_and_falls_when_pushed_back():
    env = envs.make("gaitlab/CompassGait-v0", reset_noise=0.0)
    obs, _ = env.reset(seed=0)
    total, strikes = 0.0, 0
    for _ in range(100):  # 5 s
        obs, r, term, trunc, info = env.step([0.0])
        total += r
        strikes += info["heel_strikes"]
        assert not term
    assert strikes >= 6 and total > 2.0  # about 0.4 m per step down the 3° slope
    env.reset(seed=0)
    fell = False
    for _ in range(100):
        *_, term, trunc, _ = env.step([-5.0])
        if term:
            fell = True
            break
    assert fell


def test_hip_torque_power_is_the_energy_rate():
    from gaitlab import models
    g = models.CompassGait()
    m = models.CompassGaitHipTorque(g, torque=2.0)
    x = g.section_lift([-0.2, 1.0, 0.4])
    h = 1e-6
    dx = m.derivative(x)
    dE = (g.energy(x + h * dx) - g.energy(x - h * dx)) / (2 * h)
    assert dE == pytest.approx(2.0 * (x[3] - x[2]), rel=1e-6)


def test_hopper_zero_residual_is_raiberts_controller():
    from gaitlab import tasks
    env = envs.make("gaitlab/Hopper-v0")
    drop = [0.0, 0.0, 2.5]
    env.reset(seed=0, options={"drop": drop})
    total, steps = 0.0, 0
    while True:
        _, r, term, trunc, info = env.step([0.0, 0.0])
        total += r
        steps += 1
        if term or trunc:
            break
    assert trunc and steps == 250 and info["status"] == "ok"
    # The same closed loop as the task's rollout, stopped every 20 ms: the same cost to the
    # integrator's tolerance.
    assert -total == pytest.approx(tasks.HopperTask().rollout(None, drop)["cost"], abs=0.05)


def test_toddler_walks_in_place_and_the_stride_env_sees_the_crossings():
    env = envs.make("gaitlab/Toddler-v0", slope=0.03)
    obs, _ = env.reset(seed=1, options={"roll_rate": 0.8})
    crossings = 0
    for _ in range(300):  # about 3 s of ticks holding the servos at zero
        obs, r, term, trunc, info = env.step(np.zeros(4))
        crossings += len(info["crossings"])
        assert not term
    assert crossings >= 2 and info["time"] == pytest.approx(3.0, abs=0.15)
    stride = envs.make("gaitlab/ToddlerStride-v0", slope=0.03)
    x, _ = stride.reset(seed=1, options={"roll_rate": 0.8})
    y, r, term, trunc, info = stride.step(np.zeros(35))
    assert info["outcome"] == "crossing" and 0.3 < y[0] < 1.5
    assert 0.5 < info["time"] < 2.5 and info["section"].shape == (9,)
    assert stride.desired_rate == 1.0  # the default x_d (the thesis's)
    assert r == pytest.approx(-0.5 * (y[0] - stride.desired_rate) ** 2, abs=1e-6)


def test_hopper_pushed_hard_falls_and_says_so():
    env = envs.make("gaitlab/Hopper-v0")
    env.reset(seed=0, options={"drop": [0.0, 0.0, 2.5]})
    for _ in range(250):
        _, r, term, trunc, info = env.step([1.0, 0.0])  # 50 N m on the hip, throughout
        if term:
            break
    assert term and info["status"] == "fell"
    with pytest.raises(ValueError, match="reset first"):
        env.step([0.0, 0.0])


def test_vector_env_is_batch_first_autoresets_and_is_thread_independent():
    def run(threads):
        v = envs.ThreadedVectorEnv([lambda: envs.make("gaitlab/CompassGait-v0",
                                                      max_episode_steps=5)] * 3, threads=threads)
        obs, info = v.reset(seed=10)
        assert obs.shape == (3, 4) and obs.dtype == np.float32
        out = []
        for k in range(7):
            obs, rew, term, trunc, info = v.step(np.full((3, 1), 0.5))
            out.append((obs.copy(), rew.copy(), term.copy(), trunc.copy()))
        v.close()
        return out
    one, two = run(1), run(3)
    for a, b in zip(one, two):
        for x, y in zip(a, b):
            assert np.array_equal(x, y)
    # Truncated at step 5; step 6 is the autoreset (reward 0), step 7 runs again.
    assert one[4][3].all() and not one[5][3].any() and (one[5][1] == 0).all()
    assert (one[6][1] != 0).all()
