// The chapter 2 plants: energy conservation of the unforced pendulum, the sign convention
// (θ = 0 upright and unstable), input limits, and the double integrator's exact motion.
#include "gaitlab/models/pendulum/pendulum.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gaitlab/control/controlled_model.h"
#include "gaitlab/control/lqr.h"
#include "gaitlab/models/double_integrator/double_integrator.h"

namespace gaitlab::models {
namespace {

struct Zero {
  Pendulum::Input operator()(double, const Pendulum::State&) const { return Pendulum::Input(0.0); }
};

TEST(Pendulum, UnforcedSwingConservesEnergy) {
  const Pendulum pendulum;
  const control::ClosedLoop loop{pendulum, Zero{}};
  sim::SimulationOptions opt;
  opt.t_final = 20;
  opt.integrator.rtol = opt.integrator.atol = 1e-12;
  opt.sampling = sim::Sampling::kInterval;
  opt.sample_interval = 0.1;
  const Pendulum::State x0(2.5, 1.0);
  const auto r = sim::simulate(loop, x0, 0.0, opt);
  ASSERT_EQ(r.status, sim::Status::kReachedFinalTime);
  const double e0 = pendulum.energy(x0);
  for (const auto& x : r.trajectory.x)
    EXPECT_NEAR(pendulum.energy(x), e0, 1e-7);  // dense-output samples: 4th order
}

TEST(Pendulum, UprightIsUnstableAndHangingIsStable) {
  const Pendulum pendulum;
  const Pendulum::Input u(0.0);
  // Tipped slightly from upright, it accelerates away; displaced from hanging, it is pushed back.
  EXPECT_GT(pendulum.derivative(0, Pendulum::State(0.01, 0.0), u)[1], 0);
  EXPECT_LT(pendulum.derivative(0, Pendulum::State(M_PI + 0.01, 0.0), u)[1], 0);
  EXPECT_NEAR(pendulum.derivative(0, Pendulum::State(M_PI / 2, 0.0), u)[1], 9.8, 1e-12);
}

TEST(Pendulum, DampingDissipatesEnergyAndTorqueIsSaturated) {
  const Pendulum pendulum({.damping = 0.3, .max_torque = 2.0});
  const control::ClosedLoop loop{pendulum, Zero{}};
  sim::SimulationOptions opt;
  opt.t_final = 5;
  const Pendulum::State x0(2.0, 0.0);
  const auto r = sim::simulate(loop, x0, 0.0, opt);
  EXPECT_LT(pendulum.energy(r.x), pendulum.energy(x0) - 0.1);
  EXPECT_DOUBLE_EQ(control::saturate(pendulum, Pendulum::Input(5.0))[0], 2.0);
  EXPECT_DOUBLE_EQ(control::saturate(pendulum, Pendulum::Input(-5.0))[0], -2.0);
  EXPECT_THROW(Pendulum({.mass = -1}), std::invalid_argument);
  EXPECT_THROW(Pendulum({.max_torque = 0}), std::invalid_argument);
}

TEST(DoubleIntegrator, SampledConstantForceIsExactParabola) {
  const DoubleIntegrator di;
  auto push = [](double, const DoubleIntegrator::State&) { return DoubleIntegrator::Input(2.0); };
  const auto run =
      control::simulate_sampled(di, push, DoubleIntegrator::State(1.0, -1.0), 0.0, 0.1, 30);
  ASSERT_EQ(run.x.size(), 31u);
  const double t = 3.0;
  EXPECT_NEAR(run.x.back().position(), 1.0 - t + t * t, 1e-9);
  EXPECT_NEAR(run.x.back().velocity(), -1.0 + 2 * t, 1e-9);
  // rk4_transition is exact for this polynomial motion.
  const auto x1 = control::rk4_transition(di, 0, DoubleIntegrator::State(1.0, -1.0),
                                          DoubleIntegrator::Input(2.0), 0.5);
  EXPECT_NEAR(x1.position(), 1.0 - 0.5 + 0.25, 1e-15);
  EXPECT_NEAR(x1.velocity(), 0.0, 1e-15);
}

}  // namespace
}  // namespace gaitlab::models

namespace gaitlab::control {
namespace {

/// u = −K (x − x*) about the upright equilibrium, for the closed-loop test below.
struct UprightLqr {
  Eigen::RowVector2d K;
  models::Pendulum::Input operator()(double, const models::Pendulum::State& x) const {
    return models::Pendulum::Input(-K.dot(x));
  }
};

static_assert(sim::ContinuousModel<ClosedLoop<models::Pendulum, UprightLqr>>,
              "a closed loop runs through the simulator and every analysis");

TEST(ClosedLoop, LqrOnTheLinearisedPendulumBalancesItUpright) {
  const models::Pendulum pendulum;
  const auto lin =
      linearize(pendulum, models::Pendulum::State(0.0, 0.0), models::Pendulum::Input(0.0));
  const auto sol =
      lqr(lin.A, lin.B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1));
  const ClosedLoop loop{pendulum, UprightLqr{sol.K}};
  sim::SimulationOptions opt;
  opt.t_final = 10;
  const auto r = sim::simulate(loop, models::Pendulum::State(0.3, -0.5), 0.0, opt);
  ASSERT_EQ(r.status, sim::Status::kReachedFinalTime);
  EXPECT_LT(r.x.norm(), 1e-6);
  // Without feedback the same start falls over.
  const ClosedLoop open{pendulum, UprightLqr{Eigen::RowVector2d::Zero()}};
  opt.t_final = 2;
  EXPECT_GT(std::abs(sim::simulate(open, models::Pendulum::State(0.3, -0.5), 0.0, opt).x[0]), 1);
}

}  // namespace
}  // namespace gaitlab::control
