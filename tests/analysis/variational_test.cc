// Variational Jacobians against closed forms: the matrix exponential of a linear flow, the
// bouncing ball's flow through an impact (at a fixed time, just after the impact, over a moving
// floor, and its apex map on a surface section), the Hopf normal form's return map and Van der
// Pol's multiplier (the divergence integral); from analytic and from central-difference
// partial derivatives.
#include "gaitlab/analysis/variational.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "../support/bouncing_ball.h"
#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/models/van_der_pol/van_der_pol.h"

namespace gaitlab::analysis {
namespace {

using testing_support::BouncingBall;

sim::SimulationOptions tight(double t_final) {
  sim::SimulationOptions o;
  o.t_final = t_final;
  o.integrator.method = sim::Method::kDormandPrince853;
  o.integrator.rtol = o.integrator.atol = 1e-13;
  o.events.time_tolerance = 1e-13;
  return o;
}

/// x' = A x, with ∂f/∂x = A given (kAnalytic) or differenced.
template <bool kAnalytic>
struct Linear {
  using State = Eigen::Vector3d;
  Eigen::Matrix3d a = (Eigen::Matrix3d() << 0, 1, 0, -2, -0.3, 0.5, 0.1, 0, -1).finished();
  State derivative(double /*t*/, const State& x) const { return a * x; }
  Eigen::Matrix3d jacobian(double /*t*/, const State& /*x*/) const requires kAnalytic { return a; }
};

TEST(Variational, LinearFlowJacobianIsTheMatrixExponential) {
  const Eigen::Vector3d x0(1.0, -0.5, 2.0);
  const double t = 2.5;
  const Linear<true> exact;
  const Eigen::Matrix3d expm = (exact.a * t).exp();
  const auto r = flow_jacobian(exact, x0, 0.0, tight(t));
  ASSERT_EQ(r.status, sim::Status::kReachedFinalTime);
  EXPECT_DOUBLE_EQ(r.t, t);
  EXPECT_LT((r.x - expm * x0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.jacobian - expm).cwiseAbs().maxCoeff(), 1e-12);  // measured 6e-14
  EXPECT_EQ(r.time_gradient, Eigen::RowVector3d::Zero());       // a fixed end time
  // Differenced partials of a linear f: only rounding, ε|f|/h (measured 1e-11).
  const auto d = flow_jacobian(Linear<false>{}, x0, 0.0, tight(t));
  EXPECT_LT((d.jacobian - expm).cwiseAbs().maxCoeff(), 1e-10);
}

/// The ball from (h0, v0) in closed form: impact speed w = sqrt(v0² + 2 g h0) at
/// t_e = (v0 + w)/g, then (h, v) = (e w τ − g τ²/2, e w − g τ) at τ = t − t_e.
struct BallFlow {
  double g, e, h0, v0;
  double w() const { return std::sqrt(v0 * v0 + 2 * g * h0); }
  double impact_time() const { return (v0 + w()) / g; }
  Eigen::RowVector2d dw() const { return {g / w(), v0 / w()}; }                 // ∂w/∂(h0, v0)
  Eigen::RowVector2d dimpact() const { return {1 / w(), (1 + v0 / w()) / g}; }  // ∂t_e/∂(h0, v0)
  /// ∂(h, v)(t)/∂(h0, v0) at a time t after the first impact and before the second.
  Eigen::Matrix2d jacobian(double t) const {
    const double tau = t - impact_time();
    Eigen::Matrix2d j;
    j.row(0) = e * tau * dw() - (e * w() - g * tau) * dimpact();
    j.row(1) = e * dw() + g * dimpact();
    return j;
  }
};

template <bool kAnalytic>
void expect_ball_flow_through_impact(double tolerance) {
  const BouncingBall<kAnalytic> ball;
  const BallFlow closed{ball.gravity, ball.restitution, 1.0, 0.5};
  const double t = closed.impact_time() + 0.3;  // the next impact is 0.73 s later
  const auto r = flow_jacobian(ball, Eigen::Vector2d(closed.h0, closed.v0), 0.0, tight(t));
  ASSERT_EQ(r.status, sim::Status::kReachedFinalTime);
  ASSERT_EQ(r.events, 1);
  const Eigen::Matrix2d expected = closed.jacobian(t);
  EXPECT_LT((r.jacobian - expected).cwiseAbs().maxCoeff(), tolerance)
      << r.jacobian << "\nexpected\n"
      << expected;
}

TEST(Variational, BouncingBallFlowThroughAnImpactMatchesClosedForm) {
  // Measured: 2e-13 with analytic partials, 7e-12 with differenced ones.
  expect_ball_flow_through_impact<true>(3e-12);
  expect_ball_flow_through_impact<false>(1e-10);
}

/// A ball over a floor at height p(t) = u t + a t²/2, which moves the guard (h − p(t)) and the
/// reset (v ← p' − e (v − p'), restitution relative to the floor) in time. In the floor's
/// frame it is the plain ball under gravity g + a, and the world state differs from the
/// floor-frame one by (p(t), p'(t)), which does not depend on x0: the two flows have the same
/// Jacobian. Partials differenced, so ∂g/∂t = −p' and ∂R/∂t = (0, (1 + e) a) are exercised.
struct MovingFloorBall {
  using State = Eigen::Vector2d;
  static constexpr std::array<sim::Crossing, 1> kGuardDirections{sim::Crossing::kFalling};
  double gravity = 9.81, restitution = 0.8;
  double speed = 0.4, acceleration = 1.5;  // u [m/s], a [m/s²]
  double floor_rate(double t) const { return speed + acceleration * t; }
  State derivative(double /*t*/, const State& x) const { return {x[1], -gravity}; }
  std::array<double, 1> guards(double t, const State& x) const {
    return {x[0] - (speed * t + 0.5 * acceleration * t * t)};
  }
  sim::Reset<State> reset(int /*guard*/, double t, const State& x) const {
    return {State(x[0], floor_rate(t) - restitution * (x[1] - floor_rate(t)))};
  }
};

TEST(Variational, TimeDependentGuardAndResetMatchTheFloorFrame) {
  const MovingFloorBall ball;
  const Eigen::Vector2d x0(1.0, 0.5);
  const BallFlow floor_frame{ball.gravity + ball.acceleration, ball.restitution, x0[0],
                             x0[1] - ball.speed};
  const double t = floor_frame.impact_time() + 0.3;
  const auto r = flow_jacobian(ball, x0, 0.0, tight(t));
  ASSERT_EQ(r.status, sim::Status::kReachedFinalTime);
  ASSERT_EQ(r.events, 1);
  EXPECT_LT((r.jacobian - floor_frame.jacobian(t)).cwiseAbs().maxCoeff(), 1e-10) << r.jacobian;
}

TEST(Variational, BouncingBallJustAfterTheImpact) {
  // Stopped right after the reset, at the moving impact time: (h, v) = (0, e w), so
  // ∂/∂(h0, v0) = [0, 0; e ∂w], and ∂t_end/∂(h0, v0) = ∂t_e.
  const BouncingBall<true> ball;
  const BallFlow closed{ball.gravity, ball.restitution, 1.0, 0.5};
  const auto r = flow_jacobian(ball, Eigen::Vector2d(closed.h0, closed.v0), 0.0, tight(5),
                               sim::GuardStop{0, 1});
  ASSERT_EQ(r.status, sim::Status::kStopConditionMet);
  Eigen::Matrix2d expected = Eigen::Matrix2d::Zero();
  expected.row(1) = closed.e * closed.dw();
  EXPECT_LT((r.jacobian - expected).cwiseAbs().maxCoeff(), 1e-11) << r.jacobian;
  EXPECT_LT((r.time_gradient - closed.dimpact()).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(Variational, BouncingBallStoppedOnASurface) {
  // Stopped at h = 1/2 on the way down (a SurfaceStop on a plain callable, its gradient
  // differenced): h = 1/2 whatever x0, v = −w with w the closed form's from height h0 − 1/2,
  // reached at its t_e.
  const BouncingBall<true> ball;
  const BallFlow closed{ball.gravity, ball.restitution, 1.5 - 0.5, 0.5};
  const auto surface = [](double /*t*/, const Eigen::Vector2d& x) { return x[0] - 0.5; };
  const auto r = flow_jacobian(ball, Eigen::Vector2d(1.5, closed.v0), 0.0, tight(5),
                               sim::SurfaceStop{surface, sim::Crossing::kFalling, 1});
  ASSERT_EQ(r.status, sim::Status::kStopConditionMet);
  Eigen::Matrix2d expected = Eigen::Matrix2d::Zero();
  expected.row(1) = -closed.dw();
  EXPECT_LT((r.jacobian - expected).cwiseAbs().maxCoeff(), 1e-10) << r.jacobian;
  EXPECT_LT((r.time_gradient - closed.dimpact()).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Variational, BouncingBallApexMapOnASurfaceSection) {
  // Apex to apex (the section v = 0, falling): h ↦ e² h, in time (1 + e) sqrt(2h/g).
  using Ball = BouncingBall<true>;
  const Ball ball;
  const ReturnMap map(ball, HyperplaneSection<Ball::State>{1, 0.0, sim::Crossing::kFalling},
                      tight(10));
  const double h = 1.7, e = ball.restitution, g = ball.gravity;
  const auto r = step_map_jacobian(map, Eigen::Matrix<double, 1, 1>(h));
  ASSERT_TRUE(r.returned);
  EXPECT_NEAR(r.next[0], e * e * h, 1e-12);
  EXPECT_NEAR(r.period, (1 + e) * std::sqrt(2 * h / g), 1e-12);
  EXPECT_NEAR(r.jacobian(0, 0), e * e, 1e-12);
  EXPECT_NEAR(r.period_gradient[0], (1 + e) / std::sqrt(2 * g * h), 1e-12);
}

/// Hopf normal form ṙ = r(1 − r²), θ̇ = 1: on y = 0, x > 0 the return map is
/// r' = (1 + (1/r² − 1) E)^(−1/2) with E = e^(−4π), so dr'/dr = E r⁻³ (1 + (1/r² − 1) E)^(−3/2).
/// No analytic partials: the flow's Jacobian is differenced.
struct Hopf {
  using State = Eigen::Vector2d;
  State derivative(double /*t*/, const State& s) const {
    const double r2 = s.squaredNorm();
    return {s[0] * (1 - r2) - s[1], s[1] * (1 - r2) + s[0]};
  }
};

// Measured: 3e-10 relative (the flow's partials are differenced, and dr'/dr ~ 1e-5 is what is
// left of Φ's O(1) entries after the projection).
TEST(Variational, HopfReturnMapDerivativeMatchesClosedForm) {
  const ReturnMap map(Hopf{}, HyperplaneSection<Hopf::State>{1, 0.0, sim::Crossing::kRising},
                      tight(100));
  const double big_e = std::exp(-4 * std::numbers::pi);
  for (double r0 : {0.3, 1.0, 2.0}) {
    const double q = 1 + (1 / (r0 * r0) - 1) * big_e;
    const double expected = big_e / (r0 * r0 * r0) * std::pow(q, -1.5);
    const auto r = step_map_jacobian(map, Eigen::Matrix<double, 1, 1>(r0));
    ASSERT_TRUE(r.returned);
    EXPECT_NEAR(r.jacobian(0, 0), expected, 1e-9 * expected) << r0;  // measured 3e-10
    EXPECT_NEAR(r.period, 2 * std::numbers::pi, 1e-10);
  }
}

TEST(Variational, FixedPointNewtonUsesTheVariationalJacobian) {
  const VariationalReturnMap map(ReturnMap(
      Hopf{}, HyperplaneSection<Hopf::State>{1, 0.0, sim::Crossing::kRising}, tight(100)));
  static_assert(HasExactJacobian<decltype(map)>);
  const auto fp = find_fixed_point(map, Eigen::Matrix<double, 1, 1>(0.7));
  ASSERT_TRUE(fp.converged) << fp.message;
  EXPECT_NEAR(fp.x[0], 1.0, 1e-10);
  const double multiplier = std::exp(-4 * std::numbers::pi);
  EXPECT_NEAR(fp.eigenvalues[0].real(), multiplier, 1e-9 * multiplier);
}

/// Van der Pol (models/van_der_pol, no analytic partials: used unchanged) with the running
/// integral of the divergence, whose value after one period on the limit cycle is the log of
/// the return map's slope (Liouville).
struct VanDerPolWithDivergence {
  using State = Eigen::Vector3d;
  models::VanDerPol vdp;
  State derivative(double t, const State& s) const {
    const models::VanDerPol::State xy(s[0], s[1]);
    const auto d = vdp.derivative(t, xy);
    return {d[0], d[1], vdp.divergence(xy)};
  }
};

TEST(Variational, VanDerPolMultiplierIsTheDivergenceIntegral) {
  const models::VanDerPol vdp({0.2});
  const VariationalReturnMap map(ReturnMap(
      vdp, HyperplaneSection<models::VanDerPol::State>{0, 0.0, sim::Crossing::kRising}, tight(50)));
  const auto fp = find_fixed_point(map, Eigen::Matrix<double, 1, 1>(1.0), {.tolerance = 1e-12});
  ASSERT_TRUE(fp.converged) << fp.message;
  const auto run = sim::simulate(
      VanDerPolWithDivergence{vdp}, Eigen::Vector3d(0.0, fp.x[0], 0.0), 0.0, tight(50),
      sim::SurfaceStop{[](double, const Eigen::Vector3d& s) { return s[0]; },
                       sim::Crossing::kRising, 1});
  ASSERT_EQ(run.status, sim::Status::kStopConditionMet);
  const double multiplier = std::exp(run.x[2]);
  EXPECT_NEAR(fp.jacobian(0, 0), multiplier, 1e-9 * multiplier);  // measured 3e-11
}

TEST(Variational, NoReturnGivesNoJacobian) {
  // The Hopf flow from r = 0.5 takes 2π to return: 1 s is not enough.
  const ReturnMap map(Hopf{}, HyperplaneSection<Hopf::State>{1, 0.0, sim::Crossing::kRising},
                      tight(1));
  const auto r = step_map_jacobian(map, Eigen::Matrix<double, 1, 1>(0.5));
  EXPECT_FALSE(r.returned);
  EXPECT_EQ(r.status, sim::Status::kReachedFinalTime);
  EXPECT_TRUE(
      std::isnan(VariationalReturnMap(map).jacobian(Eigen::Matrix<double, 1, 1>(0.5))(0, 0)));
}

}  // namespace
}  // namespace gaitlab::analysis
