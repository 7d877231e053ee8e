// Tests of the hybrid simulator against closed forms: event times of a ballistic particle,
// the order of convergence of each integrator, and the failures it must report.
#include "gaitlab/sim/simulate.h"

#include <array>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace gaitlab::sim {
namespace {

constexpr double kG = 9.81;  // [m/s²]

/// A particle falling onto the ground z = 0 and bouncing with restitution e:
/// guard z (falling), reset ż ← −e ż.
struct BouncingBall {
  using State = Eigen::Vector2d;  // (z [m], ż [m/s])
  static constexpr std::array<Crossing, 1> kGuardDirections{Crossing::kFalling};
  double restitution = 1.0;
  bool terminate_on_impact = false;

  State derivative(double, const State& x) const { return {x[1], -kG}; }
  std::array<double, 1> guards(double, const State& x) const { return {x[0]}; }
  Reset<State> reset(int, double, const State& x) const {
    return {State(0.0, -restitution * x[1]),
            terminate_on_impact ? ResetAction::kTerminate : ResetAction::kContinue};
  }
};

/// Harmonic oscillator x'' = −x: x = cos t crosses zero at t = π/2 + kπ.
struct Oscillator {
  using State = Eigen::Vector2d;
  static constexpr std::array<Crossing, 1> kGuardDirections{Crossing::kEither};
  State derivative(double, const State& x) const { return {x[1], -x[0]}; }
  std::array<double, 1> guards(double, const State& x) const { return {x[0]}; }
  Reset<State> reset(int, double, const State& x) const { return {x}; }
};

TEST(Simulate, BallisticImpactTimesMatchClosedForm) {
  BouncingBall ball{0.8};
  SimulationOptions opt;
  opt.t_final = 5;
  const double z0 = 2.0;
  const auto r = simulate(ball, BouncingBall::State(z0, 0.0), 0.0, opt);
  ASSERT_EQ(r.status, Status::kReachedFinalTime);
  ASSERT_GE(r.events.size(), 4u);
  // The first impact at sqrt(2 z0 / g); each later one a flight time 2 v / g after the
  // previous, v the simulated rebound speed: every event is located to the 1e-10 tolerance.
  const double v1 = std::sqrt(2 * kG * z0);
  EXPECT_NEAR(r.events[0].t, v1 / kG, 1e-10);
  EXPECT_NEAR(r.events[0].before[1], -v1, 1e-9);
  for (std::size_t k = 0; k + 1 < 4; ++k) {
    const double rebound = r.events[k].after[1];
    EXPECT_NEAR(rebound, -0.8 * r.events[k].before[1], 1e-12) << "impact " << k;
    EXPECT_NEAR(r.events[k + 1].t - r.events[k].t, 2 * rebound / kG, 1e-10) << "flight " << k;
  }
  // And against the closed form over all four impacts, where the errors add up.
  double expected = v1 / kG, v = v1;
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(r.events[k].t, expected, 1e-9) << "impact " << k;
    v *= 0.8;
    expected += 2 * v / kG;
  }
}

TEST(Simulate, EventOnTranscendentalTrajectoryLocatedToTolerance) {
  // cos t has zeros at π/2, 3π/2, 5π/2: the dense output is not exact here, so this checks
  // the root finder together with the interpolant.
  Oscillator osc;
  SimulationOptions opt;
  opt.t_final = 8;
  opt.integrator.rtol = opt.integrator.atol = 1e-12;
  const auto r = simulate(osc, Oscillator::State(1.0, 0.0), 0.0, opt);
  ASSERT_EQ(r.events.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(r.events[k].t, std::numbers::pi * (0.5 + k), 1e-10);
  }
  EXPECT_NEAR(r.x[0], std::cos(8.0), 1e-10);
}

TEST(Simulate, SurfaceStopEndsOnTheSurfaceAtTheRequestedCrossing) {
  Oscillator osc;
  SimulationOptions opt;
  opt.t_final = 100;
  auto velocity_zero = [](double, const Oscillator::State& x) { return x[1]; };
  // ẋ = −sin t rises through zero at t = π, 3π, ...; the second rising crossing is 3π.
  const auto r = simulate(osc, Oscillator::State(1.0, 0.0), 0.0, opt,
                          SurfaceStop{velocity_zero, Crossing::kRising, 2});
  ASSERT_EQ(r.status, Status::kStopConditionMet);
  EXPECT_NEAR(r.t, 3 * std::numbers::pi, 1e-10);
  EXPECT_NEAR(r.x[0], -1.0, 1e-9);
}

TEST(Simulate, GuardStopEndsAfterTheReset) {
  BouncingBall ball{0.5};
  SimulationOptions opt;
  const auto r = simulate(ball, BouncingBall::State(1.0, 0.0), 0.0, opt, GuardStop{0, 2});
  ASSERT_EQ(r.status, Status::kStopConditionMet);
  const double v1 = std::sqrt(2 * kG);
  EXPECT_NEAR(r.t, v1 / kG + 2 * 0.5 * v1 / kG, 1e-10);
  EXPECT_NEAR(r.x[1], 0.25 * v1, 1e-8);  // after the second reset
}

TEST(Simulate, TerminatingResetEndsTheRun) {
  BouncingBall ball{0.5, true};
  SimulationOptions opt;
  const auto r = simulate(ball, BouncingBall::State(1.0, 0.0), 0.0, opt);
  EXPECT_EQ(r.status, Status::kTerminatedByModel);
  EXPECT_NEAR(r.t, std::sqrt(2.0 / kG), 1e-10);
}

TEST(Simulate, ZenoChatterIsReportedNearTheAccumulationPoint) {
  // Bounces accumulate at T = t1 (1 + 2e/(1 − e)); the run must stop there, not hang.
  const double e = 0.5, z0 = 1.0;
  BouncingBall ball{e};
  SimulationOptions opt;
  opt.t_final = 10;
  const auto r = simulate(ball, BouncingBall::State(z0, 0.0), 0.0, opt);
  const double t1 = std::sqrt(2 * z0 / kG);
  const double accumulation = t1 * (1 + 2 * e / (1 - e));
  EXPECT_TRUE(r.status == Status::kZenoChatter || r.status == Status::kStepSizeUnderflow)
      << to_string(r.status);
  EXPECT_EQ(r.status, Status::kZenoChatter);
  EXPECT_LE(r.t, accumulation + 1e-9);
  EXPECT_NEAR(r.t, accumulation, 1e-5);
}

struct BlowUp {  // x' = x², x(0) = 1: x = 1/(1 − t) blows up at t = 1
  using State = Eigen::Matrix<double, 1, 1>;
  State derivative(double, const State& x) const { return State(x[0] * x[0]); }
};

TEST(Simulate, FiniteTimeBlowUpIsReportedNotHung) {
  SimulationOptions opt;
  opt.t_final = 2;
  const auto r = simulate(BlowUp{}, BlowUp::State(1.0), 0.0, opt);
  EXPECT_TRUE(r.status == Status::kStepSizeUnderflow || r.status == Status::kNonFiniteState)
      << to_string(r.status);
  EXPECT_LT(r.t, 1.0);
  EXPECT_GT(r.t, 0.999);
}

/// A particle falling onto a damped ground: below z = 0 the ground pushes with
/// max(0, −k z − b ż), so at contact the acceleration jumps by b·|ż| (the hopper's ground, with
/// a stiffer damper). Guard z (falling), identity reset: the guard only marks the kink.
struct DampedLanding {
  using State = Eigen::Vector2d;  // (z [m], ż [m/s])
  static constexpr std::array<Crossing, 1> kGuardDirections{Crossing::kFalling};
  double stiffness = 1e4, damping = 3e4;  // [N/m], [N s/m] per kg
  State derivative(double, const State& x) const {
    const double push = x[0] < 0 ? std::max(0.0, -stiffness * x[0] - damping * x[1]) : 0.0;
    return {x[1], -kG + push};
  }
  std::array<double, 1> guards(double, const State& x) const { return {x[0]}; }
  Reset<State> reset(int, double, const State& x) const { return {x}; }
};

TEST(Simulate, AJumpOfTheFieldAtAGuardIsCrossedAtTightTolerances) {
  // Every attempt straddling the contact fails its error test, so without the simulator's
  // step across the guard at the event tolerance the steps crept up to it and underflowed
  // (DOP853 from 1e-12, DP5 at 1e-13). Contact at sqrt(2 z0 / g), at speed sqrt(2 g z0).
  for (const Method method : {Method::kDormandPrince45, Method::kDormandPrince853}) {
    for (const double tol : {1e-10, 1e-12, 1e-13}) {
      SimulationOptions opt;
      opt.t_final = 0.8;
      opt.integrator.method = method;
      opt.integrator.rtol = opt.integrator.atol = tol;
      opt.events.time_tolerance = tol;
      const auto r = simulate(DampedLanding{}, DampedLanding::State(1.0, 0.0), 0.0, opt);
      ASSERT_EQ(r.status, Status::kReachedFinalTime) << to_string(r.status) << " at " << tol;
      ASSERT_EQ(r.events.size(), 1u);
      EXPECT_NEAR(r.events[0].t, std::sqrt(2 / kG), 10 * tol) << tol;
      // The state at the event overshoots the contact by at most the event tolerance (or, for
      // the step across the guard, a few min_step = 1e-14 s): its speed is off by at most the
      // jump b·|ż| times that.
      const double speed = std::sqrt(2 * kG);
      EXPECT_NEAR(r.events[0].before[1], -speed, 3e4 * speed * (tol + 3e-14)) << tol;
      EXPECT_LT(r.x[0], 0.0);  // in the ground, pressed in and still sinking
    }
  }
}

struct NanAfterOne {  // a derivative that turns NaN at t = 1
  using State = Eigen::Matrix<double, 1, 1>;
  State derivative(double t, const State&) const {
    return State(t < 1 ? 1.0 : std::numeric_limits<double>::quiet_NaN());
  }
};

TEST(Simulate, NonFiniteStateIsReported) {
  SimulationOptions opt;
  opt.t_final = 3;
  opt.integrator.method = Method::kRungeKutta4;
  opt.integrator.fixed_step = 0.1;
  const auto r = simulate(NanAfterOne{}, NanAfterOne::State(0.0), 0.0, opt);
  EXPECT_EQ(r.status, Status::kNonFiniteState);
  EXPECT_LE(r.t, 1.0 + 1e-12);
}

TEST(Simulate, EventBudgetIsReported) {
  BouncingBall ball{1.0};
  SimulationOptions opt;
  opt.t_final = 100;
  opt.events.max_events = 3;
  const auto r = simulate(ball, BouncingBall::State(1.0, 0.0), 0.0, opt);
  EXPECT_EQ(r.status, Status::kEventBudgetExhausted);
  EXPECT_EQ(r.event_count, 3);
}

TEST(Simulate, StepBudgetIsReported) {
  SimulationOptions opt;
  opt.t_final = 100;
  opt.max_steps = 10;
  const auto r = simulate(Oscillator{}, Oscillator::State(1.0, 0.0), 0.0, opt);
  EXPECT_EQ(r.status, Status::kStepBudgetExhausted);
  EXPECT_EQ(r.steps, 10);
}

// Global error at t = 5 of the oscillator with a fixed step h.
double fixed_step_error(Method method, double h) {
  SimulationOptions opt;
  opt.t_final = 5;
  opt.integrator.method = method;
  opt.integrator.adaptive = false;
  opt.integrator.fixed_step = h;
  struct Smooth {
    using State = Eigen::Vector2d;
    State derivative(double, const State& x) const { return {x[1], -x[0]}; }
  };
  const auto r = simulate(Smooth{}, Smooth::State(1.0, 0.0), 0.0, opt);
  return std::hypot(r.x[0] - std::cos(5.0), r.x[1] + std::sin(5.0));
}

TEST(Simulate, FixedStepConvergenceOrders) {
  // Halving h divides the global error by 2^p: p = 4 for RK4, 5 for Dormand–Prince.
  const double rk4 = std::log2(fixed_step_error(Method::kRungeKutta4, 0.1) /
                               fixed_step_error(Method::kRungeKutta4, 0.05));
  const double dp5 = std::log2(fixed_step_error(Method::kDormandPrince45, 0.1) /
                               fixed_step_error(Method::kDormandPrince45, 0.05));
  EXPECT_NEAR(rk4, 4.0, 0.15);
  EXPECT_NEAR(dp5, 5.0, 0.25);
}

TEST(Simulate, AdaptiveErrorFollowsTolerance) {
  struct Smooth {
    using State = Eigen::Vector2d;
    State derivative(double, const State& x) const { return {x[1], -x[0]}; }
  };
  double previous = 1;
  for (double tol : {1e-6, 1e-8, 1e-10, 1e-12}) {
    SimulationOptions opt;
    opt.t_final = 20;
    opt.integrator.rtol = opt.integrator.atol = tol;
    const auto r = simulate(Smooth{}, Smooth::State(1.0, 0.0), 0.0, opt);
    const double err = std::hypot(r.x[0] - std::cos(20.0), r.x[1] + std::sin(20.0));
    EXPECT_LT(err, 200 * tol) << "tol " << tol;
    EXPECT_LT(err, previous) << "tol " << tol;
    previous = err;
  }
}

TEST(Simulate, IntervalSamplingIsUniformAndOnTheSolution) {
  SimulationOptions opt;
  opt.t_final = 3;
  opt.sampling = Sampling::kInterval;
  opt.sample_interval = 0.25;
  struct Smooth {
    using State = Eigen::Vector2d;
    State derivative(double, const State& x) const { return {x[1], -x[0]}; }
  };
  const auto r = simulate(Smooth{}, Smooth::State(1.0, 0.0), 0.0, opt);
  ASSERT_EQ(r.trajectory.t.size(), 13u);  // 0, 0.25, ..., 3.0
  for (std::size_t i = 0; i < r.trajectory.t.size(); ++i) {
    EXPECT_NEAR(r.trajectory.t[i], 0.25 * i, 1e-12);
    EXPECT_NEAR(r.trajectory.x[i][0], std::cos(r.trajectory.t[i]), 1e-9);
  }
}

TEST(Simulate, FixedStepModeLocatesEventsToo) {
  BouncingBall ball{0.8};
  SimulationOptions opt;
  opt.t_final = 1;
  opt.integrator.method = Method::kRungeKutta4;
  opt.integrator.fixed_step = 1e-2;
  const auto r = simulate(ball, BouncingBall::State(2.0, 0.0), 0.0, opt);
  ASSERT_GE(r.events.size(), 1u);
  // RK4 and its Hermite interpolant are exact on this quadratic trajectory.
  EXPECT_NEAR(r.events[0].t, std::sqrt(4.0 / kG), 1e-10);
}

}  // namespace
}  // namespace gaitlab::sim
