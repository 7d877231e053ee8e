// The compass gait's Taylor jet (CompassGait::taylor_jet, for sim::Method::kTaylor): its first
// coefficients against the vector field and its exact Jacobian, its polynomial against the
// solution and converging with the order, energy conserved through a swing, and the step map
// and fixed point through the Taylor method against DOP853's.
#include <array>
#include <cmath>
#include <span>

#include <gtest/gtest.h>

#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/models/compass_gait/compass_gait.h"
#include "gaitlab/models/compass_gait/step_map.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::models {
namespace {

using State = CompassGait::State;

static_assert(sim::TaylorModel<CompassGait>);

template <int P>
std::array<State, P + 1> jet(const CompassGait& m, const State& x) {
  std::array<State, P + 1> c;
  m.taylor_jet<P>(0.0, x, std::span<State, P + 1>(c));
  return c;
}

/// Σ c_k·τ^k.
template <std::size_t N>
State polynomial(const std::array<State, N>& c, double tau) {
  State s = State::Zero();
  for (int k = static_cast<int>(N) - 1; k >= 0; --k) s = State(s * tau + c[k]);
  return s;
}

sim::SimulationOptions options(sim::Method method, double tol, double t_final) {
  sim::SimulationOptions o;
  o.t_final = t_final;
  o.integrator.method = method;
  o.integrator.rtol = o.integrator.atol = tol;
  o.events.time_tolerance = tol;
  return o;
}

// Mid-swing on the 3° gait (bench/compass_gait_bench.cc's fixed point, lifted), the legs apart
// and both moving: every term of the swing dynamics is non-zero.
State mid_swing() {
  const CompassGait m;
  const analysis::CompassGaitSection section{m};
  return section.lift(Eigen::Vector3d(-0.218669, 1.092384, 0.377374));
}

TEST(CompassGaitTaylorJet, FirstCoefficientsAreTheFieldAndItsDerivativeAlongIt) {
  // c_1 = f(x), and 2·c_2 = ẍ = (∂f/∂x)·f with the model's exact Jacobian.
  const CompassGait m;
  const State x = mid_swing();
  const auto c = jet<8>(m, x);
  const State f = m.derivative(0, x);
  EXPECT_EQ(c[0], x);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(c[1][i], f[i], 1e-15 * (1 + std::abs(f[i]))) << i;
  const State second = m.jacobian(0, x) * f;
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(2 * c[2][i], second[i], 1e-13 * (1 + std::abs(second[i]))) << i;
  }
  // The foot's position along the slope does not move in swing.
  for (int k = 1; k <= 8; ++k) EXPECT_EQ(c[k][4], 0.0) << k;
}

TEST(CompassGaitTaylorJet, PolynomialIsTheSolutionAndConvergesWithTheOrder) {
  // The jet's polynomial at τ = 0.15 s (a fifth of the step) against DOP853 at 1e-13: its
  // error falls by orders of magnitude from order 8 to 16 to 24, to the reference's own.
  const CompassGait m;
  const State x = mid_swing();
  const double tau = 0.15;
  const auto r = sim::simulate(m, x, 0.0, options(sim::Method::kDormandPrince853, 1e-13, tau));
  ASSERT_EQ(r.status, sim::Status::kReachedFinalTime);
  const double e8 = (polynomial(jet<8>(m, x), tau) - r.x).cwiseAbs().maxCoeff();
  const double e16 = (polynomial(jet<16>(m, x), tau) - r.x).cwiseAbs().maxCoeff();
  const double e24 = (polynomial(jet<24>(m, x), tau) - r.x).cwiseAbs().maxCoeff();
  EXPECT_LT(e16, 1e-3 * e8) << e8 << " " << e16;
  EXPECT_LT(e24, 1e-11);
  EXPECT_LE(e24, e16);
}

TEST(CompassGaitTaylorJet, SwingConservesEnergyThroughTheTaylorMethod) {
  // From the section to the heel strike, the state just before impact has the start's energy
  // (swing is conservative), to the tolerance of the run.
  const CompassGait m;
  const State x = mid_swing();
  sim::SimulationOptions o = options(sim::Method::kTaylor, 1e-12, 5.0);
  o.record_events = true;
  const auto r = sim::simulate(m, x, 0.0, o, sim::GuardStop{CompassGait::kHeelStrike, 1});
  ASSERT_EQ(r.status, sim::Status::kStopConditionMet);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(m.energy(r.events[0].before), m.energy(x), 1e-11 * std::abs(m.energy(x)));
  EXPECT_EQ(r.rejected_steps, 0);
}

TEST(CompassGaitTaylorJet, StepMapAndFixedPointAgreeWithDop853) {
  // One step from the section, and the period-one gait's fixed point, through the Taylor method
  // and through DOP853, both at 1e-12.
  const CompassGait m;
  const analysis::CompassGaitSection section{m};
  const Eigen::Vector3d start(-0.20, 1.05, 0.30);
  auto step = [&](sim::Method method) {
    const auto r = sim::simulate(m, section.lift(start), 0.0, options(method, 1e-12, 5.0),
                                 sim::GuardStop{CompassGait::kHeelStrike, 1});
    EXPECT_EQ(r.status, sim::Status::kStopConditionMet);
    return std::pair(r.t, Eigen::Vector3d(section.project(r.x)));
  };
  const auto [t_taylor, next_taylor] = step(sim::Method::kTaylor);
  const auto [t_dop853, next_dop853] = step(sim::Method::kDormandPrince853);
  EXPECT_NEAR(t_taylor, t_dop853, 1e-11);
  EXPECT_LT((next_taylor - next_dop853).cwiseAbs().maxCoeff(), 1e-10);

  auto fixed_point = [&](sim::Method method) {
    const analysis::CompassGaitMap map(m, section, options(method, 1e-12, 5.0));
    return analysis::find_fixed_point(map, Eigen::Vector3d(-0.2, 1.1, 0.4), {.tolerance = 1e-11});
  };
  const auto fp_taylor = fixed_point(sim::Method::kTaylor);
  const auto fp_dop853 = fixed_point(sim::Method::kDormandPrince853);
  ASSERT_TRUE(fp_taylor.converged);
  ASSERT_TRUE(fp_dop853.converged);
  EXPECT_LT((fp_taylor.x - fp_dop853.x).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace gaitlab::models
