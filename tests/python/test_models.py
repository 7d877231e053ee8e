"""gaitlab.models: parameters, named state and the physics through the bindings."""
import math

import numpy as np
import pytest

import gaitlab
from gaitlab import models, sim


def test_defaults_come_from_the_cpp_params_structs():
    assert models.VanDerPol.defaults() == {"mu": 0.2}
    d = models.CompassGait.defaults()
    assert d["hip_mass"] == 10.0 and d["slope"] == pytest.approx(3 * math.pi / 180)
    assert models.RimlessWheel.defaults()["half_angle"] == pytest.approx(math.pi / 8)
    assert models.Hopper.defaults()["leg_stiffness"] == 1e3


def test_keyword_arguments_set_parameters_and_bad_ones_are_named():
    w = models.CompassGait(slope=0.05, hip_mass=12)
    assert w.params["slope"] == 0.05 and w.params["hip_mass"] == 12
    with pytest.raises(ValueError, match="slope"):
        models.CompassGait(slope=-1)
    with pytest.raises(TypeError, match="no_such"):
        models.VanDerPol(no_such=1)
    assert "mu=0.3" in repr(models.VanDerPol(mu=0.3))


def test_named_state_and_shape_errors_name_the_argument():
    assert models.CompassGait.state_names == ("stance", "swing", "stance_rate", "swing_rate",
                                              "foot")
    v = models.VanDerPol()
    with pytest.raises(ValueError, match="^x: expected shape"):
        v.derivative([1.0, 2.0, 3.0])
    # Any array-like, one point or a batch; float64 out.
    np.testing.assert_allclose(v.derivative((2, 0)), [0, -2])
    batch = v.derivative(np.array([[2, 0], [0, 1]], dtype=np.int32))
    assert batch.dtype == np.float64 and batch.shape == (2, 2) and batch.flags.c_contiguous


def test_van_der_pol_derivative_is_its_equation():
    mu = 0.7
    v = models.VanDerPol(mu=mu)
    x = np.array([0.3, -1.2])
    np.testing.assert_allclose(v.derivative(x), [x[1], -mu * (x[0] ** 2 - 1) * x[1] - x[0]])


def test_passive_compass_gait_conserves_energy_between_impacts():
    w = models.CompassGait()
    x0 = w.section_lift([-0.2187, 1.0918, 0.3772])
    r = sim.simulate(w, x0, 3.0, sample_interval=0.01)
    assert len(r.events) >= 3  # several heel strikes
    e = w.energy(r.x)
    strikes = r.events.t[r.events.guard == 0]
    for a, b in zip(strikes[:-1], strikes[1:]):
        inside = (r.t > a + 1e-9) & (r.t < b - 1e-9)
        assert np.ptp(e[inside]) < 1e-8
    # The impact loses energy; the slope gives it back over a step.
    before = w.energy(r.events.before[0])
    after = w.energy(r.events.after[0])
    assert after < before


def test_pendulum_energy_is_conserved_without_torque_and_grows_with_it():
    p = models.Pendulum()
    x0 = [math.pi - 0.5, 0.0]
    r = sim.simulate(p, x0, 5.0, sample_interval=0.05)
    assert np.ptp(p.energy(r.x)) < 1e-8
    pushed = sim.simulate(p, x0, 0.5, u=[0.5])
    assert p.energy(pushed.x_end) != pytest.approx(p.energy(x0))
    with pytest.raises(ValueError, match="^u: "):
        sim.simulate(p, x0, 1.0, u=[1.0, 2.0])


def test_hopper_with_the_ground_removed_falls_freely():
    h = models.Hopper(ground=False)
    x0 = np.zeros(11)
    x0[1] = 2.0
    x0[4] = 1.0
    r = sim.simulate(h, x0, 0.5, u=[0.0, 0.0, 0.0])
    # The COM falls as g t² / 2; every point of a rigid, non-rotating robot does too.
    assert r.x_end[1] == pytest.approx(2.0 - 0.5 * 9.8 * 0.25, abs=1e-8)


def test_frontal_plane_and_curved_foot_are_hybrid_models():
    f = models.FrontalPlane()
    assert len(f.guard_directions) == 3
    c = models.CurvedFoot()
    assert c.dim == 6 and len(c.guards(np.zeros(6))) == 2
    assert gaitlab.models.CurvedFoot.parameter_docs()["foot_radius"].startswith("Rs")
