"""gaitlab.analysis: return maps, fixed points against closed forms, basins, thread
independence, and the least-squares return-map fit."""
import math

import numpy as np
import pytest

from gaitlab import analysis, models
from conftest import interrupt_after_start


def test_rimless_wheel_fixed_point_matches_its_closed_form():
    w = models.RimlessWheel()
    p = w.params
    a, g = p["half_angle"], p["slope"]
    expected = math.cos(2 * a) / math.sin(2 * a) * math.sqrt(
        4 * p["gravity"] / p["leg_length"] * math.sin(a) * math.sin(g))
    fp = analysis.find_fixed_point(analysis.return_map(w), [1.0])
    assert fp.converged and fp.stable
    assert fp.x[0] == pytest.approx(expected, abs=1e-8)
    assert abs(fp.eigenvalues[0]) == pytest.approx(math.cos(2 * a) ** 2, abs=1e-5)
    analytic = analysis.return_map(w, section="analytic")
    assert analytic.rolling_fixed_point == pytest.approx(expected, rel=1e-12)


def test_compass_gait_fixed_point_is_goswamis():
    fp = analysis.find_fixed_point(models.CompassGait().step_map(), [-0.22, 1.09, 0.38])
    assert fp.converged and fp.stable
    np.testing.assert_allclose(fp.x, [-0.2187, 1.0918, 0.3772], atol=1e-3)
    assert fp.period == pytest.approx(0.7343, abs=1e-3)


def test_van_der_pol_return_map_on_a_hyperplane():
    v = models.VanDerPol(mu=0.2)
    r = analysis.return_map(v, section="hyperplane", axis=0, direction="rising")
    fp = analysis.find_fixed_point(r, [2.0])
    assert fp.converged
    assert fp.period == pytest.approx(models.VanDerPol.period_series(0.2), rel=1e-4)


def test_batches_are_bit_identical_at_one_and_two_threads():
    m = models.CompassGait().step_map()
    rng = np.random.default_rng(0)
    X = np.array([-0.2187, 1.0918, 0.3772]) + rng.uniform(-0.01, 0.01, size=(64, 3))
    one, two = m.batch(X, threads=1), m.batch(X, threads=2)
    assert np.array_equal(one["next"], two["next"]) and np.array_equal(one["period"], two["period"])
    assert one["next"].shape == (64, 3) and one["returned"].all()
    single = m(X[5])
    assert np.array_equal(single["next"], one["next"][5])
    with pytest.raises(ValueError, match="^x: "):
        m.batch(np.zeros((4, 2)))


def test_basin_sweep_is_shaped_like_the_grid_and_thread_independent():
    w = models.CompassGait()
    m = w.step_map(t_max=3.0)
    fp = analysis.find_fixed_point(m, [-0.22, 1.09, 0.38])
    axes = [(fp.x[0], fp.x[0], 1), (0.6, 1.6, 6), (-0.2, 1.0, 5)]
    a = analysis.basin_sweep(m, axes, [fp.x], max_iterations=40, tolerance=1e-4, threads=1)
    b = analysis.basin_sweep(m, axes, [fp.x], max_iterations=40, tolerance=1e-4, threads=2)
    assert a.shape == (1, 6, 5) and a.dtype == np.int32
    assert np.array_equal(a, b)
    assert (a == 0).any() and (a == analysis.DID_NOT_RETURN).any()


def test_fit_recovers_a_known_linear_map_with_bootstrap_intervals():
    A = np.array([[0.6, 0.2], [-0.1, 0.3]])
    rng = np.random.default_rng(1)
    trials = []
    for j in range(30):
        x = rng.normal(size=2)
        star = rng.normal(size=2) * 0.1
        rows = []
        for i in range(12):
            rows.append(star + x)
            x = A @ x + rng.normal(scale=0.01, size=2)
        trials.append(np.array(rows))
    fit = analysis.fit_linear_return_map(trials)
    np.testing.assert_allclose(fit["a"], A, atol=0.03)
    b = analysis.fit_linear_return_map(trials, bootstrap=200, seed=3, threads=2)
    lo, hi = b["modulus_interval"][0]
    assert lo <= abs(np.linalg.eigvals(A)).max() <= hi
    b1 = analysis.fit_linear_return_map(trials, bootstrap=200, seed=3, threads=1)
    assert np.array_equal(b1["modulus_interval"], b["modulus_interval"])


def test_batches_release_the_gil():
    import threading
    import time
    m = models.CompassGait().step_map()
    X = np.tile([-0.2187, 1.0918, 0.3772], (3000, 1))
    ticks = []
    running = threading.Event()

    def count():
        running.set()
        while running.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    running.wait()
    t0 = time.perf_counter()
    m.batch(X)
    t1 = time.perf_counter()
    running.clear()
    t.join()
    inside = [s for s in ticks if t0 < s < t1]
    assert t1 - t0 > 0.02 and len(inside) >= 5  # the other thread ran during the C++ call


def test_ctrl_c_interrupts_a_long_sweep():
    code = ("import gaitlab, numpy as np\n"
            "m = gaitlab.models.CompassGait().step_map()\n"
            "print('start', flush=True)\n"
            "try:\n"
            "    m.batch(np.tile([-0.2187, 1.0918, 0.3772], (2000000, 1)))\n"
            "except KeyboardInterrupt:\n"
            "    print('interrupted', flush=True)\n")
    out, took = interrupt_after_start(code, 0.5)
    assert "interrupted" in out and took < 5  # stopped between indices
