"""gaitlab from Python: the models, simulator, return-map analysis, control and tasks of
gaitlab's C++ core (Tedrake 2004), and Gymnasium-style environments.

    import gaitlab
    walker = gaitlab.models.CompassGait(slope=0.0524)
    fp = gaitlab.analysis.find_fixed_point(walker.step_map(), [-0.22, 1.09, 0.38])
    print(fp.x, abs(fp.eigenvalues))

Submodules: models, sim, analysis, control, tasks, envs, io, viz. Arrays are float64, batch first,
fresh and C-contiguous; any array-like is accepted and a wrong shape is a ValueError naming the
argument. Long calls release the GIL and honour Ctrl-C between chunks.
"""
from . import _gaitlab
from . import models, sim, analysis, control, tasks, envs, io, viz

__version__ = _gaitlab.__version__
__all__ = ["models", "sim", "analysis", "control", "tasks", "envs", "io", "viz", "__version__"]
