"""Simulation of any gaitlab model (or a model written in Python) with gaitlab's hybrid
simulator: Dormand–Prince 5(4) (or RK4), guards located to a time tolerance, resets, reported
failures."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _gaitlab

STATUSES = ("reached-final-time", "stop-condition-met", "terminated-by-model", "zeno-chatter",
            "step-size-underflow", "non-finite-state", "event-budget-exhausted",
            "step-budget-exhausted")


@dataclass
class Events:
    """Located events: time (E,), guard index (E,), state before and after the reset (E, n)."""
    t: np.ndarray
    guard: np.ndarray
    before: np.ndarray
    after: np.ndarray

    def __len__(self) -> int:
        return len(self.t)


@dataclass
class SimulationResult:
    """A run: samples t (N,) and x (N, n) (both sides of every event), the events, how it ended
    (status, one of STATUSES) and where (t_end, x_end), and the integrator's counters."""
    t: np.ndarray
    x: np.ndarray
    events: Events
    status: str
    t_end: float
    x_end: np.ndarray
    steps: int
    rejected_steps: int
    event_count: int

    @property
    def ok(self) -> bool:
        """True when the run ended as asked (final time, stop, or the model's own end)."""
        return self.status in STATUSES[:3]


def _wrap(d: dict) -> SimulationResult:
    return SimulationResult(
        t=d["t"], x=d["x"],
        events=Events(d["event_t"], d["event_guard"], d["event_before"], d["event_after"]),
        status=d["status"], t_end=d["t_end"], x_end=d["x_end"], steps=d["steps"],
        rejected_steps=d["rejected_steps"], event_count=d["event_count"])


def simulate(model, x0, t_final: float, *, t0: float = 0.0, u=None, **options) -> SimulationResult:
    """Simulates ``model`` from state ``x0`` at ``t0`` to ``t_final``.

    model: a gaitlab.models object (full speed, the GIL released), or any Python object with
        ``derivative(t, x)`` (and, for a hybrid model, ``guards(t, x)``, ``guard_directions``
        ('rising' or 'falling' per guard) and ``reset(i, t, x)`` returning the new state or
        (state, terminate)): the slow path, a Python call per derivative.
    u: the held input of a controlled model (DoubleIntegrator, Pendulum, CartPole, Hopper).
    options: rtol, atol (1e-10), max_step, initial_step, fixed_step (fixed-step mode),
        method ('dopri5', 'dop853', 'taylor' (a model with a Taylor jet: VanDerPol,
        CompassGait) or 'rk4'),
        event_tolerance, max_events, max_steps, sample_interval (samples by dense output;
        default: every accepted step).
    """
    if isinstance(model, (_gaitlab.DoubleIntegrator, _gaitlab.Pendulum, _gaitlab.CartPole,
                          _gaitlab.Hopper)):
        return _wrap(model._simulate(x0, t_final, t0, u, **options))
    if u is not None:
        raise ValueError("u: only controlled models take an input")
    if hasattr(model, "_simulate"):
        return _wrap(model._simulate(x0, t_final, t0, **options))
    return _wrap(_gaitlab.simulate_python_model(model, x0, t_final, t0, **options))
