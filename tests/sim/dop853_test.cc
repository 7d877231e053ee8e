// Tests of the DOP853 stepper (sim/dop853.h) against closed forms: the order of its step and
// of its dense output, event times through simulate(), its cost against DP5 at equal accuracy,
// and the energy drift on a Kepler orbit.
#include "gaitlab/sim/dop853.h"

#include <array>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gaitlab/sim/dopri5.h"
#include "gaitlab/sim/simulate.h"
#include "test_problems.h"

namespace gaitlab::sim {
namespace {

using test_problems::Hopf;
using test_problems::ReflectedOscillator;

/// The Kepler problem q'' = −q/|q|³ (μ = 1), started at perihelion of an orbit with semi-major
/// axis 1 and eccentricity e: period 2π, so the state returns to its start every 2π.
struct Kepler {
  using State = Eigen::Vector4d;  // (q1, q2, p1, p2)
  State derivative(double, const State& x) const {
    const double r2 = x[0] * x[0] + x[1] * x[1];
    const double r3 = r2 * std::sqrt(r2);
    return {x[2], x[3], -x[0] / r3, -x[1] / r3};
  }
  static State start(double e) { return {1 - e, 0, 0, std::sqrt((1 + e) / (1 - e))}; }
  static double energy(const State& x) {
    return 0.5 * (x[2] * x[2] + x[3] * x[3]) - 1 / std::hypot(x[0], x[1]);
  }
};

/// Global error at t_end of n fixed steps of a stepper on the Hopf problem from (0.5, 0).
template <template <class> class Stepper>
double fixed_step_error(int n, double t_end) {
  const Hopf m;
  Stepper<Hopf> stepper;
  const double h = t_end / n;
  Hopf::State x(0.5, 0.0);
  Hopf::State f = m.derivative(0, x);
  for (int i = 0; i < n; ++i) {
    stepper.attempt(m, i * h, x, f, h, 1e-10, 1e-10);
    x = stepper.state();
    f = stepper.derivative();
  }
  return (x - Hopf::exact(0.5, t_end)).norm();
}

TEST(Dop853, StepConvergesAtEighthOrder) {
  // Halving h divides the global error by 2^8; the errors stay well above rounding (~1e-15).
  const double e1 = fixed_step_error<Dop853>(10, 4.0);
  const double e2 = fixed_step_error<Dop853>(20, 4.0);
  const double e3 = fixed_step_error<Dop853>(40, 4.0);
  ASSERT_GT(e3, 2e-14);  // 40 steps' rounding is ~1e-15
  EXPECT_GE(std::log2(e1 / e2), 7.5) << e1 << " " << e2;
  EXPECT_LE(std::log2(e1 / e2), 8.8) << e1 << " " << e2;
  EXPECT_GE(std::log2(e2 / e3), 7.5) << e2 << " " << e3;
  EXPECT_LE(std::log2(e2 / e3), 8.8) << e2 << " " << e3;
  // And on the same steps it is far more accurate than DP5.
  EXPECT_LT(e2, 1e-3 * fixed_step_error<Dopri5>(20, 4.0));
}

/// Error of the dense output at the middle of one step of size h from (0.5, 0) at t = 0.
double dense_mid_step_error(double h) {
  const Hopf m;
  Dop853<Hopf> stepper;
  const Hopf::State x(0.5, 0.0);
  stepper.attempt(m, 0, x, m.derivative(0, x), h, 1e-10, 1e-10);
  return (stepper.dense(h / 2) - Hopf::exact(0.5, h / 2)).norm();
}

TEST(Dop853, DenseOutputIsSeventhOrder) {
  // A 7th-order interpolant has a local error ~ h^8 inside the step (the step's own end
  // point is ~ h^9): halving h divides the mid-step error by ≈ 2^8.
  const double e1 = dense_mid_step_error(0.4);
  const double e2 = dense_mid_step_error(0.2);
  const double e3 = dense_mid_step_error(0.1);
  ASSERT_GT(e3, 1e-14);
  EXPECT_GE(std::log2(e1 / e2), 7.5) << e1 << " " << e2;
  EXPECT_LE(std::log2(e1 / e2), 8.8) << e1 << " " << e2;
  EXPECT_GE(std::log2(e2 / e3), 7.5) << e2 << " " << e3;
  EXPECT_LE(std::log2(e2 / e3), 8.8) << e2 << " " << e3;
}

TEST(Dop853, DenseOutputMatchesTheStepEndsAndCountsItsStages) {
  const Hopf m;
  Dop853<Hopf> stepper;
  const Hopf::State x(0.5, 0.0);
  stepper.attempt(m, 1.0, x, m.derivative(1.0, x), 0.3, 1e-10, 1e-10);
  EXPECT_EQ(stepper.dense_evaluations(), 0);  // lazily: nothing until asked
  EXPECT_LT((stepper.dense(1.0) - x).norm(), 1e-15);
  EXPECT_LT((stepper.dense(1.3) - stepper.state()).norm(), 1e-15);
  stepper.dense(1.1);
  EXPECT_EQ(stepper.dense_evaluations(), 3);  // 3 extra stages, once per step
  stepper.attempt(m, 1.3, stepper.state(), stepper.derivative(), 0.3, 1e-10, 1e-10);
  stepper.dense(1.4);
  EXPECT_EQ(stepper.dense_evaluations(), 6);
}

TEST(Dop853, ErrorNormScalesLikeHToTheEighth) {
  // Hairer's combined estimate err = h·E5²/sqrt(N(E5² + 0.01·E3²)) ~ h^8, which is what the
  // step control's exponent 1/kOrder = 1/8 assumes. attempt() returns err².
  const Hopf m;
  Dop853<Hopf> stepper;
  const Hopf::State x(0.5, 0.0);
  const Hopf::State f = m.derivative(0, x);
  const double e1 = std::sqrt(stepper.attempt(m, 0, x, f, 0.1, 1e-10, 1e-10));
  const double e2 = std::sqrt(stepper.attempt(m, 0, x, f, 0.05, 1e-10, 1e-10));
  EXPECT_NEAR(std::log2(e1 / e2), 8.0, 0.6) << e1 << " " << e2;
}

TEST(Dop853, EventTimesThroughSimulateMatchClosedForm) {
  // |cos t| hits zero at π/2 + kπ: the dense output is not exact here, so this checks the
  // 7th-order interpolant together with the root finder (the located times are off by
  // ~1e-12, the interpolant's error at these steps of ≈ 0.19; DP5's are off by ~1e-13).
  const ReflectedOscillator osc;
  SimulationOptions opt;
  opt.t_final = 20;
  opt.integrator.method = Method::kDormandPrince853;
  opt.integrator.rtol = opt.integrator.atol = 1e-12;
  opt.events.time_tolerance = 1e-12;
  const auto r = simulate(osc, ReflectedOscillator::State(1.0, 0.0), 0.0, opt);
  ASSERT_EQ(r.status, Status::kReachedFinalTime);
  ASSERT_EQ(r.events.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(r.events[k].t, std::numbers::pi * (0.5 + k), 1e-10) << "impact " << k;
    EXPECT_NEAR(r.events[k].before[1], -1.0, 1e-10) << "impact " << k;
    EXPECT_NEAR(r.events[k].after[1], 1.0, 1e-10) << "impact " << k;
  }
  EXPECT_NEAR(r.x[0], std::abs(std::cos(20.0)), 1e-10);
  // Fewer evaluations than DP5 for the same run (DP5 needs ~6× the steps at 1e-12).
  SimulationOptions dp5 = opt;
  dp5.integrator.method = Method::kDormandPrince45;
  const auto r5 = simulate(osc, ReflectedOscillator::State(1.0, 0.0), 0.0, dp5);
  ASSERT_EQ(r5.events.size(), 6u);
  EXPECT_LT(r.derivative_evaluations, r5.derivative_evaluations / 2);
}

TEST(Dop853, FixedStepModeThroughSimulate) {
  // Method::kDormandPrince853 with adaptive = false: the same 8th-order convergence.
  const Hopf m;
  auto error = [&](double h) {
    SimulationOptions opt;
    opt.t_final = 4;
    opt.integrator.method = Method::kDormandPrince853;
    opt.integrator.adaptive = false;
    opt.integrator.fixed_step = h;
    const auto r = simulate(m, Hopf::State(0.5, 0.0), 0.0, opt);
    EXPECT_EQ(r.steps, std::lround(4 / h));
    EXPECT_EQ(r.derivative_evaluations, 1 + 12 * r.steps);
    return (r.x - Hopf::exact(0.5, 4.0)).norm();
  };
  const double order = std::log2(error(0.2) / error(0.1));
  EXPECT_GE(order, 7.5);
  EXPECT_LE(order, 8.8);
}

/// An adaptive run of three Kepler orbits (e = 0.6) at rtol = atol = tol: the error of the
/// final state against the start (the exact solution) and the derivative evaluations.
struct KeplerRun {
  double error;
  std::int64_t evaluations;
};
KeplerRun kepler_orbits(Method method, double tol, int orbits) {
  const Kepler m;
  SimulationOptions opt;
  opt.t_final = orbits * 2 * std::numbers::pi;
  opt.integrator.method = method;
  opt.integrator.rtol = opt.integrator.atol = tol;
  const auto r = simulate(m, Kepler::start(0.6), 0.0, opt);
  EXPECT_EQ(r.status, Status::kReachedFinalTime);
  return {(r.x - Kepler::start(0.6)).norm(), r.derivative_evaluations};
}

TEST(Dop853, AdaptiveRunBeatsDp5AtEqualAccuracy) {
  // Three orbits at rtol = atol = 1e-10 both reach an error below 1e-7, DOP853 with under 60%
  // of DP5's derivative evaluations (measured: 7.3e-8 with 2018 against 9.8e-8 with 3800;
  // scipy's DOP853 takes 2006 and its RK45 3344 on the same problem). At 1e-12 the gap is 3×
  // and DOP853 is 50× more accurate. A wrong coefficient or a wrong step-size exponent costs
  // either the accuracy or the evaluations.
  const KeplerRun dp5 = kepler_orbits(Method::kDormandPrince45, 1e-10, 3);
  const KeplerRun dop853 = kepler_orbits(Method::kDormandPrince853, 1e-10, 3);
  EXPECT_LT(dp5.error, 1e-7);
  EXPECT_LT(dop853.error, 1e-7);
  EXPECT_LT(dop853.error, dp5.error);
  EXPECT_LT(dop853.evaluations, 0.6 * dp5.evaluations)
      << dop853.evaluations << " " << dp5.evaluations;
  const KeplerRun dp5_tight = kepler_orbits(Method::kDormandPrince45, 1e-12, 3);
  const KeplerRun dop853_tight = kepler_orbits(Method::kDormandPrince853, 1e-12, 3);
  EXPECT_LT(dop853_tight.error, 0.1 * dp5_tight.error);
  EXPECT_LT(dop853_tight.evaluations, 0.5 * dp5_tight.evaluations);
}

TEST(Dop853, KeplerEnergyDriftAtTightTolerance) {
  // 50 orbits of the e = 0.6 Kepler problem at rtol 1e-12: the energy (−1/2) drifts by less
  // than 1e-9 (measured 1.2e-10), and the drift shrinks with the tolerance (it is the
  // integration error, not rounding).
  const Kepler m;
  auto drift = [&](double tol) {
    SimulationOptions opt;
    opt.t_final = 50 * 2 * std::numbers::pi;
    opt.integrator.method = Method::kDormandPrince853;
    opt.integrator.rtol = opt.integrator.atol = tol;
    const auto r = simulate(m, Kepler::start(0.6), 0.0, opt);
    EXPECT_EQ(r.status, Status::kReachedFinalTime);
    return std::abs(Kepler::energy(r.x) - Kepler::energy(Kepler::start(0.6)));
  };
  EXPECT_NEAR(Kepler::energy(Kepler::start(0.6)), -0.5, 1e-15);
  const double tight = drift(1e-12);
  const double loose = drift(1e-9);
  EXPECT_LT(tight, 1e-9);
  EXPECT_LT(tight, 0.1 * loose) << loose;
}

}  // namespace
}  // namespace gaitlab::sim
