"""The analytic models of the thesis, compiled: parameters as keyword arguments (defaults are
the C++ Params structs' member initialisers: ``Model.defaults()``), named state
(``Model.state_names``), ``derivative``, ``energy`` where the model defines one, ``guards`` and
``reset`` for hybrid models, ``return_map(axis=, offset=, direction=)`` (a hyperplane
Poincaré section) and, for the walkers, ``step_map()`` (the post-impact section).

    >>> w = CompassGait(slope=0.05)
    >>> w.params["slope"]
    0.05
"""
from ._gaitlab import (CartPole, CompassGait, CompassGaitHipTorque, CurvedFoot,
                       DoubleIntegrator, FrontalPlane, Hopper, Pendulum, RimlessWheel, VanDerPol)

__all__ = ["VanDerPol", "DoubleIntegrator", "Pendulum", "CartPole", "RimlessWheel",
           "CompassGait", "CompassGaitHipTorque", "CurvedFoot", "FrontalPlane", "Hopper"]
