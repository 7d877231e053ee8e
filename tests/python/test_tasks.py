"""gaitlab.tasks.HopperTask: rollouts and the batched cost of policy search."""
import numpy as np
import pytest

from gaitlab import tasks


@pytest.fixture(scope="module")
def task():
    return tasks.HopperTask()


def test_raibert_alone_is_the_zero_network(task):
    drop = [0.0, 0.0, 2.5]
    assert task.parameter_count == 302
    a = task.rollout(None, drop)
    b = task.rollout(np.zeros(302), drop)
    assert a == b
    assert not a["fell"] and a["duration"] == pytest.approx(5.0)
    assert a["cost"] < 0  # C = ∫(α g − 1) dt: hopping near the target earns a negative cost


def test_cost_batch_is_the_mean_of_rollouts_and_thread_independent(task):
    drops = task.sample_drops(4, seed=7)
    assert drops.shape == (4, 3)
    rng = np.random.default_rng(0)
    W = rng.normal(scale=0.05, size=(3, 302))
    one = task.cost_batch(W, drops, threads=1)
    two = task.cost_batch(W, drops, threads=2)
    assert one.shape == (3,) and np.array_equal(one, two)
    by_hand = np.mean([task.rollout(W[1], d)["cost"] for d in drops])
    assert one[1] == by_hand


def test_shapes_are_checked(task):
    with pytest.raises(ValueError, match="^W: "):
        task.cost_batch(np.zeros((2, 301)), task.sample_drops(1, 1))
    with pytest.raises(ValueError, match="^w: "):
        task.rollout(np.zeros(3), [0, 0, 2.5])
    with pytest.raises(ValueError, match="horizon"):
        tasks.HopperTask(horizon=-1)
