"""gaitlab.sim.simulate: the result's arrays, events, statuses, and the slow path of a model
written in Python."""
import math

import numpy as np
import pytest

from gaitlab import models, sim


def test_result_arrays_are_time_first_float64_and_fresh():
    r = sim.simulate(models.VanDerPol(), [2.0, 0.0], 10.0, sample_interval=0.1)
    assert r.status == "reached-final-time" and r.ok
    assert r.t.shape == (101,) and r.x.shape == (101, 2)
    assert r.x.dtype == np.float64 and r.x.flags.c_contiguous and r.x.flags.owndata
    assert r.t[-1] == pytest.approx(10.0)


def test_a_fall_is_reported_and_the_events_are_logged():
    w = models.CompassGait()
    r = sim.simulate(w, w.section_lift([-0.3, 0.5, 0.5]), 10.0)
    assert r.status == "terminated-by-model"
    assert r.events.before.shape == (len(r.events), 5)


class Ball:
    """A ball bouncing on the floor, written in Python: x = (height, velocity)."""
    guard_directions = ("falling",)

    def __init__(self, restitution):
        self.e = restitution

    def derivative(self, t, x):
        return np.array([x[1], -9.81])

    def guards(self, t, x):
        return np.array([x[0]])

    def reset(self, i, t, x):
        return np.array([0.0, -self.e * x[1]]), False


def test_a_python_model_runs_through_the_same_event_location():
    r = sim.simulate(Ball(0.5), [1.0, 0.0], 1.0)
    first = math.sqrt(2 / 9.81)
    assert r.events.t[0] == pytest.approx(first, abs=1e-9)
    # After the first bounce the ball leaves at half its impact speed.
    assert r.events.after[0][1] == pytest.approx(0.5 * 9.81 * first, rel=1e-9)


class PythonPendulum:
    def derivative(self, t, x):
        return np.array([x[1], 9.8 * math.sin(x[0])])


def test_the_python_slow_path_matches_the_compiled_model():
    x0 = [math.pi - 0.3, 0.0]
    fast = sim.simulate(models.Pendulum(), x0, 2.0, u=[0.0])
    slow = sim.simulate(PythonPendulum(), x0, 2.0)
    np.testing.assert_allclose(slow.x_end, fast.x_end, atol=1e-9)


def test_taylor_matches_dopri5_at_tight_tolerance_and_needs_a_jet():
    dp5 = sim.simulate(models.VanDerPol(), [2.0, 0.0], 10.0, rtol=1e-12, atol=1e-12)
    taylor = sim.simulate(models.VanDerPol(), [2.0, 0.0], 10.0, rtol=1e-12, atol=1e-12,
                          method="taylor")
    np.testing.assert_allclose(taylor.x_end, dp5.x_end, atol=1e-9)
    # The compass gait has a jet too: its swing and heel strike agree with DOP853's.
    w = models.CompassGait()
    x0 = w.section_lift([-0.2, 1.05, 0.3])
    tight = dict(rtol=1e-12, atol=1e-12, event_tolerance=1e-12)
    walker_taylor = sim.simulate(w, x0, 1.0, method="taylor", **tight)
    walker_dop853 = sim.simulate(w, x0, 1.0, method="dop853", **tight)
    assert len(walker_taylor.events.t) == len(walker_dop853.events.t) >= 1
    np.testing.assert_allclose(walker_taylor.events.t, walker_dop853.events.t, atol=1e-10)
    np.testing.assert_allclose(walker_taylor.x_end, walker_dop853.x_end, atol=1e-9)
    with pytest.raises(ValueError, match="integrator.method"):
        sim.simulate(models.Pendulum(), [0.3, 0.0], 1.0, method="taylor")


def test_dop853_matches_dopri5_at_tight_tolerance():
    dp5 = sim.simulate(models.VanDerPol(), [2.0, 0.0], 10.0, rtol=1e-12, atol=1e-12)
    dop853 = sim.simulate(models.VanDerPol(), [2.0, 0.0], 10.0, rtol=1e-12, atol=1e-12,
                          method="dop853")
    np.testing.assert_allclose(dop853.x_end, dp5.x_end, atol=1e-9)


def test_bad_options_are_named():
    with pytest.raises(ValueError, match="expected one of 'dopri5', 'dop853', 'taylor', 'rk4', got 'euler'"):
        sim.simulate(models.VanDerPol(), [1, 0], 1.0, method="euler")
    with pytest.raises(TypeError, match="bogus"):
        sim.simulate(models.VanDerPol(), [1, 0], 1.0, bogus=1)
