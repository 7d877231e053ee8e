"""A user's own C++ model bound with include/gaitlab/python/bind.h in one statement
(examples/python/user_model/damped_oscillator.cc, the target gaitlab_example_user_model):
it gets everything a built-in model has."""
import math

import numpy as np
import pytest

from gaitlab import analysis, sim

damped_oscillator = pytest.importorskip(
    "damped_oscillator", reason="build the target gaitlab_example_user_model (part of `all`)")


def test_the_bound_model_has_the_params_and_dynamics_of_the_struct():
    m = damped_oscillator.DampedOscillator(omega=2.0)
    assert m.params == {"omega": 2.0, "damping": 0.1}
    assert damped_oscillator.DampedOscillator.defaults() == {"omega": 1.0, "damping": 0.1}
    with pytest.raises(ValueError, match="omega"):
        damped_oscillator.DampedOscillator(omega=-1)
    np.testing.assert_allclose(m.derivative([1.0, 0.0]), [0.0, -4.0])


def test_simulation_and_return_map_of_the_bound_model_match_the_closed_form():
    zeta, omega = 0.1, 1.0
    m = damped_oscillator.DampedOscillator(omega=omega, damping=zeta)
    r = sim.simulate(m, [1.0, 0.0], 10.0)
    wd = omega * math.sqrt(1 - zeta ** 2)
    t = r.t_end
    exact = math.exp(-zeta * omega * t) * (math.cos(wd * t) + zeta * omega / wd * math.sin(wd * t))
    assert r.x_end[0] == pytest.approx(exact, abs=1e-8)
    # Section x = 0, ẋ > 0: the rate shrinks by exp(−2πζω/ω_d) per return, the period is 2π/ω_d.
    rmap = analysis.return_map(m, section="hyperplane", axis=0, direction="rising")
    out = rmap([1.0])
    assert out["next"][0] == pytest.approx(math.exp(-2 * math.pi * zeta * omega / wd), rel=1e-8)
    assert out["period"] == pytest.approx(2 * math.pi / wd, rel=1e-8)
    assert m.energy(r.x).shape == (len(r.t),)
