// Value iteration: interpolation exactness on linear functions, the discounted LQR solution of
// the double integrator reproduced in the grid's interior, a closed-form chain, periodic axes,
// and the same result at any thread count.
#include "gaitlab/control/value_iteration.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gaitlab/control/lqr.h"
#include "gaitlab/models/double_integrator/double_integrator.h"
#include "gaitlab/models/pendulum/pendulum.h"

namespace gaitlab::control {
namespace {

using models::DoubleIntegrator;

TEST(StateGrid, BothInterpolationsAreExactOnAffineFunctions) {
  const StateGrid<3> grid({GridAxis{-1, 2, 5}, GridAxis{0, 1, 4}, GridAxis{-3, 3, 7}});
  std::vector<double> J(grid.size());
  auto f = [](const Eigen::Vector3d& x) { return 1.5 - 2 * x[0] + 0.5 * x[1] + 3 * x[2]; };
  for (std::int32_t i = 0; i < grid.size(); ++i) J[i] = f(grid.node<Eigen::Vector3d>(i));
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.1, 0.7, -2.2), Eigen::Vector3d(1.9, 0.01, 2.9),
                                   Eigen::Vector3d(-0.4, 0.5, 0.0)}) {
    EXPECT_NEAR(grid.interpolate(J, x, Interpolation::kMultilinear), f(x), 1e-12);
    EXPECT_NEAR(grid.interpolate(J, x, Interpolation::kBarycentric), f(x), 1e-12);
  }
  // Outside the box a bounded axis clamps to its edge.
  EXPECT_NEAR(grid.interpolate(J, Eigen::Vector3d(5, 0.5, 0), Interpolation::kMultilinear),
              f(Eigen::Vector3d(2, 0.5, 0)), 1e-12);
}

TEST(StateGrid, PeriodicAxisWraps) {
  const StateGrid<1> grid({GridAxis{-M_PI, M_PI, 8, true}});
  std::vector<double> J(grid.size());
  for (std::int32_t i = 0; i < grid.size(); ++i) J[i] = i;
  // Between the last node (index 7) and the first (index 0, at −π ≡ π).
  const double last = grid.axis(0).node(7);
  const Eigen::Matrix<double, 1, 1> mid((last + M_PI) / 2);
  EXPECT_NEAR(grid.interpolate(J, mid, Interpolation::kMultilinear), 3.5, 1e-12);
  const Eigen::Matrix<double, 1, 1> wrapped(grid.axis(0).node(2) + 2 * M_PI);
  EXPECT_NEAR(grid.interpolate(J, wrapped, Interpolation::kMultilinear), 2.0, 1e-9);
}

/// A 1-D plant ẋ = u on [0, 1]: with g = 1 everywhere and one action u = 0, J = dt/(1 − γ).
struct Still {
  using State = sim::StateVector<1>;
  using Input = Eigen::Matrix<double, 1, 1>;
  State derivative(double, const State&, const Input& u) const { return State(u); }
};

TEST(ValueIteration, ConstantCostGivesTheGeometricSeries) {
  const StateGrid<1> grid({GridAxis{0, 1, 11}});
  ValueIterationOptions opt;
  opt.dt = 0.2;
  opt.tolerance = 1e-12;
  const ValueIteration vi(
      Still{}, grid, {Still::Input(0.0)},
      [](const Still::State&, const Still::Input&) { return 1.0; }, opt);
  const auto r = vi.solve();
  ASSERT_TRUE(r.converged);
  for (double j : r.J) EXPECT_NEAR(j, 0.2 / (1 - 0.9), 1e-10);
  EXPECT_LT(r.error_bound(0.9), 1e-10);
}

struct Fig21Setup {
  static constexpr double kDt = 0.1;
  ValueIteration<DoubleIntegrator> vi;
  static double cost(const DoubleIntegrator::State& x, const DoubleIntegrator::Input& u) {
    return 0.5 * x[0] * x[0] + 0.5 * x[1] * x[1] + u[0] * u[0] / 10;
  }
  explicit Fig21Setup(int threads, int points = 61)
      : vi(
            DoubleIntegrator{}, StateGrid<2>({GridAxis{-4, 4, points}, GridAxis{-4, 4, points}}),
            uniform_actions<DoubleIntegrator::Input>(-10, 10, 41),
            [](const DoubleIntegrator::State& x, const DoubleIntegrator::Input& u) {
              return cost(x, u);
            },
            ValueIterationOptions{
                .dt = kDt, .discount = 0.9, .tolerance = 1e-9, .threads = threads}) {}
};

TEST(ValueIteration, DoubleIntegratorMatchesDiscountedLqrInTheInterior) {
  const Fig21Setup setup(1);
  const auto r = setup.vi.solve();
  ASSERT_TRUE(r.converged);
  // The discrete problem the grid approximates: ZOH dynamics, cost g·dt, discount γ.
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const auto [Ad, Bd] = discretize(A, B, Fig21Setup::kDt);
  const auto lqr_sol = dlqr(Ad, Bd, 0.5 * Fig21Setup::kDt * Eigen::MatrixXd::Identity(2, 2),
                            Eigen::MatrixXd::Constant(1, 1, 0.1 * Fig21Setup::kDt), 0.9);
  double worst_value = 0, worst_policy = 0;
  for (double x = -1; x <= 1.0001; x += 0.25) {
    for (double v = -1; v <= 1.0001; v += 0.25) {
      const DoubleIntegrator::State s(x, v);
      const double j_lqr = s.dot(lqr_sol.S * s);
      worst_value = std::max(worst_value, std::abs(setup.vi.value(r.J, s) - j_lqr));
      const double u = setup.vi.actions()[setup.vi.greedy_action(r.J, s, Fig21Setup::cost)][0];
      worst_policy = std::max(worst_policy, std::abs(u + (lqr_sol.K * s)(0)));
    }
  }
  EXPECT_LT(worst_value, 0.05);  // J ~ 1 here; interpolation error ~ h²·J''
  EXPECT_LT(worst_policy, 0.6);  // action spacing 0.5 plus interpolation error
}

TEST(ValueIteration, ResultIsIndependentOfThreadCount) {
  const auto one = Fig21Setup(1, 31).vi.solve();
  const auto two = Fig21Setup(2, 31).vi.solve();
  ASSERT_EQ(one.sweeps, two.sweeps);
  EXPECT_EQ(one.J, two.J);
  EXPECT_EQ(one.policy, two.policy);
}

TEST(ValueIteration, AnInterruptStopsAfterTheSweepAtAnyThreadCount) {
  for (int threads : {1, 2}) {
    const Fig21Setup setup(threads, 31);
    util::request_interrupt();
    try {
      setup.vi.solve();
      ADD_FAILURE() << "expected util::Interrupted at " << threads << " threads";
    } catch (const util::Interrupted& e) {
      EXPECT_STREQ(e.what(), "value iteration interrupted after 1 sweeps");
    }
    util::clear_interrupt();
    EXPECT_TRUE(setup.vi.solve().converged);  // the request, withdrawn, stops nothing
  }
}

TEST(ValueIteration, BarycentricAgreesWithMultilinear) {
  const StateGrid<2> grid({GridAxis{-4, 4, 61}, GridAxis{-4, 4, 61}});
  auto make = [&](Interpolation how) {
    return ValueIteration(
        DoubleIntegrator{}, grid, uniform_actions<DoubleIntegrator::Input>(-10, 10, 21),
        Fig21Setup::cost,
        ValueIterationOptions{.dt = 0.1, .interpolation = how, .tolerance = 1e-8});
  };
  const auto vi_m = make(Interpolation::kMultilinear);
  const auto vi_b = make(Interpolation::kBarycentric);
  const auto m = vi_m.solve(), b = vi_b.solve();
  const DoubleIntegrator::State s(0.5, -0.5);
  EXPECT_NEAR(vi_m.value(m.J, s), vi_b.value(b.J, s), 0.05);
}

/// Three states: a double integrator (x, v) beside a decaying mode z' = −z. The cost
/// x² + v² + z² + u² separates, so J(x, v, z) = J_DI(x, v) + J_z(z), with the exactly
/// discretised J_z(z) = z² dt / (1 − γ e^{−2 dt}) (z decays to e^{−dt} z each step).
struct DoubleIntegratorAndDecay {
  struct State : sim::StateVector<3> {
    using StateVector::StateVector;
  };
  using Input = Eigen::Matrix<double, 1, 1>;
  State derivative(double, const State& s, const Input& u) const {
    return State(s[1], u[0], -s[2]);
  }
};

TEST(ValueIteration, ThreeDimensionalSeparableProblem) {
  const double dt = 0.1, gamma = 0.9;
  auto cost3 = [](const DoubleIntegratorAndDecay::State& s,
                  const DoubleIntegratorAndDecay::Input& u) {
    return s.squaredNorm() + u[0] * u[0];
  };
  auto cost2 = [](const DoubleIntegrator::State& s, const DoubleIntegrator::Input& u) {
    return s.squaredNorm() + u[0] * u[0];
  };
  const ValueIterationOptions opt{.dt = dt, .discount = gamma, .tolerance = 1e-9};
  const auto actions = uniform_actions<Eigen::Matrix<double, 1, 1>>(-4, 4, 17);
  const ValueIteration vi3(
      DoubleIntegratorAndDecay{},
      StateGrid<3>({GridAxis{-2, 2, 21}, GridAxis{-2, 2, 21}, GridAxis{-1, 1, 11}}), actions, cost3,
      opt);
  const ValueIteration vi2(DoubleIntegrator{},
                           StateGrid<2>({GridAxis{-2, 2, 21}, GridAxis{-2, 2, 21}}), actions, cost2,
                           opt);
  const auto r3 = vi3.solve(), r2 = vi2.solve();
  ASSERT_TRUE(r3.converged);
  ASSERT_TRUE(r2.converged);
  double worst = 0;
  for (double x = -1; x <= 1.001; x += 0.5) {
    for (double v = -1; v <= 1.001; v += 0.5) {
      for (double z = -0.6; z <= 0.601; z += 0.2) {
        const double jz = z * z * dt / (1 - gamma * std::exp(-2 * dt));
        const double expected = vi2.value(r2.J, DoubleIntegrator::State(x, v)) + jz;
        worst = std::max(
            worst, std::abs(vi3.value(r3.J, DoubleIntegratorAndDecay::State(x, v, z)) - expected));
      }
    }
  }
  EXPECT_LT(worst, 0.02);  // interpolation error in z (spacing 0.2) on a J of order 1
}

TEST(ValueIteration, RejectsInvalidOptions) {
  const StateGrid<1> grid({GridAxis{0, 1, 3}});
  auto cost = [](const Still::State&, const Still::Input&) { return 0.0; };
  EXPECT_THROW(ValueIteration(Still{}, grid, {Still::Input(0.0)}, cost, {.discount = 1.0}),
               std::invalid_argument);
  EXPECT_THROW(ValueIteration(Still{}, grid, {}, cost, {}), std::invalid_argument);
  EXPECT_THROW(StateGrid<1>({GridAxis{0, 1, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::control
