// Tests of the Taylor-series stepper (sim/taylor.h) and the Van der Pol jet: the jet against
// closed forms, the order of the method, the step rule, the dense output, event times and the
// simulator's status machinery with Method::kTaylor, and agreement with DOP853 on the Van der
// Pol return map.
#include "gaitlab/sim/taylor.h"

#include <array>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "gaitlab/models/van_der_pol/van_der_pol.h"
#include "gaitlab/sim/simulate.h"
#include "test_problems.h"
#include "vdp_setup.h"

namespace gaitlab::sim {
namespace {

using models::VanDerPol;

/// x' = λx: c_k = x0·λ^k/k!.
struct Exponential {
  using State = Eigen::Matrix<double, 1, 1>;
  double lambda = -0.7;
  State derivative(double, const State& x) const { return State(lambda * x[0]); }
  template <int P>
  void taylor_jet(double, const State& x, std::span<State, P + 1> c) const {
    c[0] = x;
    for (int k = 0; k < P; ++k) c[k + 1] = State(lambda * c[k][0] / (k + 1));
  }
};

/// x' = x², the Riccati equation with a pole: from x0 at t = 0, x = x0/(1 − x0·t), so
/// c_k = x0^(k+1) exactly; the jet is the Cauchy product (x²)_k/(k + 1).
struct Riccati {
  using State = Eigen::Matrix<double, 1, 1>;
  State derivative(double, const State& x) const { return State(x[0] * x[0]); }
  template <int P>
  void taylor_jet(double, const State& x, std::span<State, P + 1> c) const {
    c[0] = x;
    for (int k = 0; k < P; ++k) {
      double square = 0;
      for (int j = 0; j <= k; ++j) square += c[j][0] * c[k - j][0];
      c[k + 1] = State(square / (k + 1));
    }
  }
};

/// The Hopf normal form (test_problems.h) with its jet.
struct Hopf : test_problems::Hopf {
  /// g = 1 − x² − y², then x·g and y·g, by Cauchy products.
  template <int P>
  void taylor_jet(double, const State& x, std::span<State, P + 1> c) const {
    std::array<double, P + 1> g{};
    c[0] = x;
    for (int k = 0; k < P; ++k) {
      double r2 = 0;
      for (int j = 0; j <= k; ++j) r2 += c[j][0] * c[k - j][0] + c[j][1] * c[k - j][1];
      g[k] = (k == 0 ? 1.0 : 0.0) - r2;
      double xg = 0, yg = 0;
      for (int j = 0; j <= k; ++j) {
        xg += c[j][0] * g[k - j];
        yg += c[j][1] * g[k - j];
      }
      c[k + 1] = State(-c[k][1] + xg, c[k][0] + yg) / double(k + 1);
    }
  }
};

/// The reflected oscillator (test_problems.h) with its jet.
struct ReflectedOscillator : test_problems::ReflectedOscillator {
  template <int P>
  void taylor_jet(double, const State& x, std::span<State, P + 1> c) const {
    c[0] = x;
    for (int k = 0; k < P; ++k) c[k + 1] = State(c[k][1], -c[k][0]) / double(k + 1);
  }
};

/// A ball bouncing with restitution e: the solution is a parabola, which the jet represents
/// exactly (c_k = 0 for k > 2), so every impact time is exact up to the root finder.
struct BouncingBall {
  static constexpr double kG = 9.81;  // [m/s²]
  using State = Eigen::Vector2d;      // (height [m], velocity [m/s])
  static constexpr std::array<Crossing, 1> kGuardDirections{Crossing::kFalling};
  double restitution = 0.5;
  State derivative(double, const State& x) const { return {x[1], -kG}; }
  template <int P>
  void taylor_jet(double, const State& x, std::span<State, P + 1> c) const {
    c[0] = x;
    c[1] = State(x[1], -kG);
    c[2] = State(-kG / 2, 0.0);
    for (int k = 3; k <= P; ++k) c[k] = State::Zero();
  }
  std::array<double, 1> guards(double, const State& x) const { return {x[0]}; }
  Reset<State> reset(int, double, const State& x) const {
    return {State(0.0, -restitution * x[1])};
  }
};

/// A model without a jet.
struct NoJet {
  using State = Eigen::Vector2d;
  State derivative(double, const State& x) const { return {x[1], -x[0]}; }
};

static_assert(TaylorModel<VanDerPol>);
static_assert(TaylorModel<Hopf>);
static_assert(!TaylorModel<NoJet>);

/// The jet of order P at (t, x), as an array.
template <int P, class M>
std::array<typename M::State, P + 1> jet(const M& m, double t, const typename M::State& x) {
  std::array<typename M::State, P + 1> c;
  m.template taylor_jet<P>(t, x, std::span<typename M::State, P + 1>(c));
  return c;
}

SimulationOptions taylor_options(double tol, double t_final) {
  SimulationOptions o;
  o.t_final = t_final;
  o.integrator.method = Method::kTaylor;
  o.integrator.rtol = o.integrator.atol = tol;
  o.events.time_tolerance = tol;
  return o;
}

TEST(TaylorJet, HarmonicOscillatorCoefficientsAreCosineAndSine) {
  // μ = 0: x(t0 + τ) = x0 cos τ + v0 sin τ, so c_k = (x0 cos(kπ/2) + v0 sin(kπ/2))/k! for x
  // and (k + 1)·c_{k+1} for v, to rounding (the recurrence multiplies by rounded 1/(k + 1)).
  const VanDerPol m{{0.0}};
  const double x0 = 0.7, v0 = -1.3;
  const auto c = jet<24>(m, 2.0, VanDerPol::State(x0, v0));
  double factorial = 1;
  for (int k = 0; k <= 24; ++k) {
    if (k > 0) factorial *= k;
    const int q = k % 4;  // cos(kπ/2), sin(kπ/2) exactly
    const double cos_k = q == 0 ? 1 : (q == 2 ? -1 : 0), sin_k = q == 1 ? 1 : (q == 3 ? -1 : 0);
    const double x_k = (x0 * cos_k + v0 * sin_k) / factorial;
    EXPECT_NEAR(c[k][0], x_k, 1e-14 * std::abs(x_k)) << "order " << k;
    if (k < 24) {
      const double v_k = (k + 1) * (x0 * -sin_k + v0 * cos_k) / (factorial * (k + 1));
      EXPECT_NEAR(c[k][1], v_k, 1e-14 * std::abs(v_k)) << "order " << k;
    }
  }
}

TEST(TaylorJet, ExponentialAndRiccatiCoefficientsMatchClosedForms) {
  const Exponential e;
  const auto ce = jet<20>(e, 0.0, Exponential::State(1.5));
  double term = 1.5;
  for (int k = 0; k <= 20; ++k) {
    EXPECT_NEAR(ce[k][0], term, 1e-15 * std::abs(term)) << "order " << k;
    term *= e.lambda / (k + 1);
  }
  const auto cr = jet<20>(Riccati{}, 0.0, Riccati::State(0.8));
  for (int k = 0; k <= 20; ++k) {
    EXPECT_NEAR(cr[k][0], std::pow(0.8, k + 1), 1e-14 * std::pow(0.8, k + 1)) << "order " << k;
  }
}

TEST(TaylorJet, VanDerPolPolynomialMatchesTheSolution) {
  // The first coefficients by hand (c_1 = f, 2·c_2 = f'·f), and the polynomial of order 24 at
  // τ = 0.3 against DOP853 at 1e-13: it is the solution, not only its first terms.
  const VanDerPol m{{0.2}};
  const VanDerPol::State x(0.4, 1.9);
  const auto c = jet<24>(m, 0.0, x);
  const VanDerPol::State f = m.derivative(0, x);
  EXPECT_NEAR(c[1][0], f[0], 1e-15);
  EXPECT_NEAR(c[1][1], f[1], 1e-15);
  const double a = f[1];  // ẍ
  const double jerk = -m.p.mu * (2 * x[0] * x[1] * x[1] + (x[0] * x[0] - 1) * a) - x[1];
  EXPECT_NEAR(2 * c[2][0], a, 1e-15);
  EXPECT_NEAR(2 * c[2][1], jerk, 1e-14);

  const double tau = 0.3;
  VanDerPol::State poly = VanDerPol::State::Zero();
  for (int k = 24; k >= 0; --k) poly = VanDerPol::State(poly * tau + c[k]);
  SimulationOptions o;
  o.t_final = tau;
  o.integrator.method = Method::kDormandPrince853;
  o.integrator.rtol = o.integrator.atol = 1e-13;
  const auto r = simulate(m, x, 0.0, o);
  ASSERT_EQ(r.status, Status::kReachedFinalTime);
  EXPECT_NEAR(poly[0], r.x[0], 1e-12);
  EXPECT_NEAR(poly[1], r.x[1], 1e-12);
}

/// Global error at t = 4 of fixed steps h of order p on the Hopf problem from (0.5, 0).
double fixed_step_error(int p, double h) {
  SimulationOptions o = taylor_options(1e-10, 4.0);
  o.integrator.adaptive = false;
  o.integrator.fixed_step = h;
  o.integrator.taylor_order = p;
  const auto r = simulate(Hopf{}, Hopf::State(0.5, 0.0), 0.0, o);
  EXPECT_EQ(r.status, Status::kReachedFinalTime);
  EXPECT_EQ(r.steps, std::lround(4 / h));
  return (r.x - Hopf::exact(0.5, 4.0)).norm();
}

TEST(Taylor, FixedStepConvergesAtItsOrder) {
  // Halving h divides the global error by 2^p; the errors stay far above rounding.
  for (int p : {3, 5, 8}) {
    const double e1 = fixed_step_error(p, 0.4);
    const double e2 = fixed_step_error(p, 0.2);
    const double e3 = fixed_step_error(p, 0.1);
    ASSERT_GT(e3, 1e-13) << "order " << p;
    EXPECT_NEAR(std::log2(e1 / e2), p, 0.6) << "order " << p << ": " << e1 << " " << e2;
    EXPECT_NEAR(std::log2(e2 / e3), p, 0.6) << "order " << p << ": " << e2 << " " << e3;
  }
}

TEST(Taylor, StepRuleKeepsTheLocalErrorWithinTheTolerance) {
  // Jorba–Zou's step from the last two coefficients: its error estimate is <= 1 there by
  // construction, and the step's actual error (against the closed form) is within the scaled
  // tolerance too, at every order. A step twice as long exceeds the estimate's bound.
  const Hopf m;
  const Hopf::State x(0.5, 0.0);
  for (int p : {4, 8, 12, 16, 20}) {
    for (double tol : {1e-4, 1e-8, 1e-12}) {
      Taylor<Hopf> stepper;
      stepper.set_order(p);
      const double h = stepper.next_step(m, 0.0, x, tol, tol);
      ASSERT_GT(h, 0) << p << " " << tol;
      EXPECT_EQ(stepper.order(), p);
      EXPECT_LE(stepper.attempt(m, 0.0, x, m.derivative(0, x), h, tol, tol), 1.0);
      const Hopf::State error = stepper.state() - Hopf::exact(0.5, h);
      const double scaled =
          std::sqrt((error.array() / (tol + tol * x.cwiseAbs().array())).square().mean());
      EXPECT_LE(scaled, 1.0) << "order " << p << ", tolerance " << tol << ", h = " << h;
      EXPECT_GT(stepper.attempt(m, 0.0, x, m.derivative(0, x), 2 * h, tol, tol), 1.0);
    }
  }
}

TEST(Taylor, OrderRuleFollowsTheTolerance) {
  int previous = kMinTaylorOrder;
  for (int k = 2; k <= 16; ++k) {
    const int p = taylor_order_for(std::pow(10.0, -k));
    EXPECT_GE(p, previous) << "tolerance 1e-" << k;
    EXPECT_GE(p, kMinTaylorOrder);
    EXPECT_LE(p, kMaxTaylorOrder);
    previous = p;
  }
  EXPECT_LT(taylor_order_for(1e-3), taylor_order_for(1e-12));
  EXPECT_EQ(taylor_order_for(std::nan("")), kMinTaylorOrder);
  // Without a fixed order the stepper uses the rule's, from the smaller tolerance.
  const Hopf m;
  Taylor<Hopf> stepper;
  stepper.next_step(m, 0.0, Hopf::State(0.5, 0.0), 1e-6, 1e-10);
  EXPECT_EQ(stepper.order(), taylor_order_for(1e-10));
}

TEST(Taylor, DenseOutputIsTheStepPolynomial) {
  // At the step's ends it is the start and the new state; inside, bit for bit what a step to
  // that time computes, which is why the simulator need not re-step to an event.
  const VanDerPol m{{0.2}};
  const VanDerPol::State x(0.4, 1.9);
  Taylor<VanDerPol> stepper;
  const double h = stepper.next_step(m, 1.0, x, 1e-10, 1e-10);
  stepper.attempt(m, 1.0, x, m.derivative(1.0, x), h, 1e-10, 1e-10);
  EXPECT_EQ(stepper.dense(1.0), x);
  EXPECT_EQ(stepper.dense(1.0 + h), stepper.state());
  const VanDerPol::State mid = stepper.dense(1.0 + 0.4 * h);
  Taylor<VanDerPol> restep;
  restep.attempt(m, 1.0, x, m.derivative(1.0, x), (1.0 + 0.4 * h) - 1.0, 1e-10, 1e-10);
  EXPECT_EQ(mid, restep.state());
}

TEST(Taylor, EventTimesThroughSimulateMatchClosedForm) {
  // |cos t| hits zero at π/2 + kπ; the located times use the dense output, of full order.
  // No re-step at events: 1 derivative at the start, 2 per step (the jet and the end point's
  // derivative) and 1 after each reset.
  SimulationOptions opt = taylor_options(1e-12, 20);
  const auto r = simulate(ReflectedOscillator{}, ReflectedOscillator::State(1.0, 0.0), 0.0, opt);
  ASSERT_EQ(r.status, Status::kReachedFinalTime);
  ASSERT_EQ(r.events.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(r.events[k].t, std::numbers::pi * (0.5 + k), 1e-11) << "impact " << k;
    EXPECT_NEAR(r.events[k].before[1], -1.0, 1e-11) << "impact " << k;
    EXPECT_NEAR(r.events[k].after[1], 1.0, 1e-11) << "impact " << k;
  }
  EXPECT_NEAR(r.x[0], std::abs(std::cos(20.0)), 1e-11);
  EXPECT_EQ(r.rejected_steps, 0);
  EXPECT_EQ(r.derivative_evaluations, 1 + 2 * r.steps + r.event_count);
  // Fewer steps than DOP853 at the same tolerance.
  opt.integrator.method = Method::kDormandPrince853;
  const auto r8 = simulate(ReflectedOscillator{}, ReflectedOscillator::State(1.0, 0.0), 0.0, opt);
  EXPECT_LT(r.steps, r8.steps);
}

TEST(Taylor, BouncingBallImpactsAreExactAndZenoIsReported) {
  // The first impact at t1 = sqrt(2 z0/g), each flight 2·e^k·v1/g after it: the bounces
  // accumulate at t1·(1 + 2e/(1 − e)), where the run must end as Zeno chatter.
  const BouncingBall ball{0.5};
  const double z0 = 1.0, g = BouncingBall::kG;
  const auto r = simulate(ball, BouncingBall::State(z0, 0.0), 0.0, taylor_options(1e-12, 10));
  EXPECT_EQ(r.status, Status::kZenoChatter) << to_string(r.status);
  const double t1 = std::sqrt(2 * z0 / g), v1 = g * t1;
  ASSERT_GE(r.events.size(), 5u);
  double expected = t1, rebound = 0.5 * v1;
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(r.events[k].t, expected, 1e-11) << "impact " << k;
    expected += 2 * rebound / g;
    rebound *= 0.5;
  }
  const double accumulation = t1 * (1 + 2 * 0.5 / (1 - 0.5));
  EXPECT_LE(r.t, accumulation + 1e-9);
  EXPECT_NEAR(r.t, accumulation, 1e-5);
}

TEST(Taylor, VanDerPolReturnMapAgreesWithDop853) {
  // The return map through x = 0 rising, from the benchmark's starts, at 1e-12.
  const VanDerPol m{{bench::kMu}};
  const auto stop =
      SurfaceStop{[](double, const VanDerPol::State& x) { return x[0]; }, Crossing::kRising, 1};
  for (double v0 : bench::kStarts) {
    SimulationOptions o = taylor_options(1e-12, bench::kMaxReturnTime);
    const auto taylor = simulate(m, VanDerPol::State(0.0, v0), 0.0, o, stop);
    o.integrator.method = Method::kDormandPrince853;
    const auto dop853 = simulate(m, VanDerPol::State(0.0, v0), 0.0, o, stop);
    ASSERT_EQ(taylor.status, Status::kStopConditionMet) << v0;
    ASSERT_EQ(dop853.status, Status::kStopConditionMet) << v0;
    EXPECT_NEAR(taylor.x[1], dop853.x[1], 1e-10) << "start " << v0;
    EXPECT_NEAR(taylor.t, dop853.t, 1e-10) << "start " << v0;
    EXPECT_LT(std::abs(taylor.x[0]), 1e-11) << "start " << v0;  // on the section
  }
  // The fixed point of vdp_setup.h maps to itself.
  const auto r = simulate(m, VanDerPol::State(0.0, bench::kFixedPointVelocity), 0.0,
                          taylor_options(1e-12, bench::kMaxReturnTime), stop);
  EXPECT_NEAR(r.x[1], bench::kFixedPointVelocity, 1e-10);
}

TEST(Taylor, ReturnMapErrorFollowsTheTolerance) {
  const VanDerPol m{{bench::kMu}};
  const auto stop =
      SurfaceStop{[](double, const VanDerPol::State& x) { return x[0]; }, Crossing::kRising, 1};
  SimulationOptions ref = taylor_options(1e-14, bench::kMaxReturnTime);
  ref.integrator.method = Method::kDormandPrince853;
  const double exact = simulate(m, VanDerPol::State(0.0, 2.5), 0.0, ref, stop).x[1];
  double previous = 1;
  for (double tol : {1e-4, 1e-7, 1e-10}) {
    const auto r = simulate(m, VanDerPol::State(0.0, 2.5), 0.0,
                            taylor_options(tol, bench::kMaxReturnTime), stop);
    ASSERT_EQ(r.status, Status::kStopConditionMet);
    const double error = std::abs(r.x[1] - exact);
    EXPECT_LT(error, 10 * tol) << tol;
    EXPECT_LT(error, previous) << tol;
    previous = error;
  }
}

TEST(Taylor, FinalTimeAndBudgetsThroughSimulate) {
  const Hopf m;
  // The final time exactly, with the last step clipped to it.
  auto r = simulate(m, Hopf::State(0.5, 0.0), 0.0, taylor_options(1e-10, 3.0));
  EXPECT_EQ(r.status, Status::kReachedFinalTime);
  EXPECT_EQ(r.t, 3.0);
  EXPECT_LT((r.x - Hopf::exact(0.5, 3.0)).norm(), 1e-9);
  // max_step caps the rule's steps.
  SimulationOptions capped = taylor_options(1e-10, 3.0);
  capped.integrator.max_step = 0.05;
  EXPECT_GE(simulate(m, Hopf::State(0.5, 0.0), 0.0, capped).steps, 60);
  // The step budget.
  SimulationOptions steps = taylor_options(1e-10, 100.0);
  steps.max_steps = 7;
  r = simulate(m, Hopf::State(0.5, 0.0), 0.0, steps);
  EXPECT_EQ(r.status, Status::kStepBudgetExhausted);
  EXPECT_EQ(r.steps, 7);
  // The event budget.
  SimulationOptions events = taylor_options(1e-10, 100.0);
  events.events.max_events = 3;
  const auto b = simulate(ReflectedOscillator{}, ReflectedOscillator::State(1.0, 0.0), 0.0, events);
  EXPECT_EQ(b.status, Status::kEventBudgetExhausted);
  EXPECT_EQ(b.event_count, 3);
}

TEST(Taylor, PoleIsReportedNotCrossed) {
  // x' = x² from 1 blows up at t = 1: the steps shrink with the radius of convergence,
  // 1 − t, until they underflow (or the state overflows); the run never passes the pole.
  const auto r = simulate(Riccati{}, Riccati::State(1.0), 0.0, taylor_options(1e-10, 2.0));
  EXPECT_TRUE(r.status == Status::kStepSizeUnderflow || r.status == Status::kNonFiniteState)
      << to_string(r.status);
  EXPECT_LT(r.t, 1.0);
  EXPECT_GT(r.t, 0.999);
}

TEST(Taylor, RejectsModelsWithoutAJetAndOrdersOutOfRange) {
  auto message = [](auto&& run) {
    try {
      run();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const SimulationOptions o = taylor_options(1e-8, 1.0);
  EXPECT_NE(
      message([&] { simulate(NoJet{}, NoJet::State(1.0, 0.0), 0.0, o); }).find("integrator.method"),
      std::string::npos);
  for (int p : {1, -1, kMaxTaylorOrder + 1}) {
    SimulationOptions bad = o;
    bad.integrator.taylor_order = p;
    EXPECT_NE(message([&] {
                simulate(Hopf{}, Hopf::State(0.5, 0.0), 0.0, bad);
              }).find("integrator.taylor_order"),
              std::string::npos)
        << p;
  }
  // The RK methods still run the model without a jet.
  SimulationOptions rk = o;
  rk.integrator.method = Method::kDormandPrince853;
  EXPECT_EQ(simulate(NoJet{}, NoJet::State(1.0, 0.0), 0.0, rk).status, Status::kReachedFinalTime);
}

}  // namespace
}  // namespace gaitlab::sim
