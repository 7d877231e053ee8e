"""Policy-search tasks: the hopper's (thesis 6.3–6.4).

    task = HopperTask()
    drops = task.sample_drops(50, seed=1)
    J = task.cost_batch(np.zeros((8, task.parameter_count)), drops, threads=2)
"""
from ._gaitlab import HopperTask

__all__ = ["HopperTask"]
