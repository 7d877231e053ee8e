"""gaitlab from Python: the models, simulator, return-map analysis, control and tasks of
gaitlab's C++ core (Tedrake 2004), and Gymnasium-style environments.

    import gaitlab
    walker = gaitlab.models.CompassGait(slope=0.0524)
    fp = gaitlab.analysis.find_fixed_point(walker.step_map(), [-0.22, 1.09, 0.38])
    print(fp.x, abs(fp.eigenvalues))

Submodules: models, sim, analysis, control, tasks, envs, io, viz, and plot (pure matplotlib,
imported on first use; it and io work without the compiled module). Arrays are float64, batch first,
fresh and C-contiguous; any array-like is accepted and a wrong shape is a ValueError naming the
argument. Long calls release the GIL and honour Ctrl-C.
"""
import importlib

try:
    from . import _gaitlab
except ImportError as _error:  # a source tree or an unbuilt copy: the pure-Python parts still work
    _gaitlab = None
    _compiled_error = _error

_PURE = ("io", "plot")
_COMPILED = ("models", "sim", "analysis", "control", "tasks", "envs", "viz")

if _gaitlab is not None:
    from . import models, sim, analysis, control, tasks, envs, io, viz

    __version__ = _gaitlab.__version__
__all__ = ["models", "sim", "analysis", "control", "tasks", "envs", "io", "viz", "plot",
           "__version__"]


def __getattr__(name):
    """Submodules on first use: gaitlab.plot (it imports matplotlib) always, and a clear error
    for the compiled parts when gaitlab._gaitlab is not built."""
    if name in _PURE:
        return importlib.import_module("." + name, __name__)
    if name in _COMPILED or name == "__version__":
        raise ImportError(f"gaitlab.{name} needs the compiled module gaitlab._gaitlab, which did "
                          f"not import ({_compiled_error}); build it with scripts/build (docs/python.md)")
    raise AttributeError(f"module 'gaitlab' has no attribute {name!r}")
