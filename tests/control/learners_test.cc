// The learners on problems with known answers: weight perturbation, REINFORCE and actor–critic
// learn the discounted LQR gain of a linear system with quadratic cost; TD(λ) learns the values
// of the random-walk chain; Q-learning learns Q* of a deterministic chain.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "gaitlab/control/actor_critic.h"
#include "gaitlab/control/lqr.h"
#include "gaitlab/control/q_learning.h"
#include "gaitlab/control/reinforce.h"
#include "gaitlab/control/td_lambda.h"
#include "gaitlab/control/weight_perturbation.h"

namespace gaitlab::control {
namespace {

/// The discrete double integrator (dt = 0.1) with Q = I dt, R = 0.1 dt and γ = 0.95.
struct DiscreteDoubleIntegrator {
  static constexpr double kDt = 0.1, kGamma = 0.95;
  Eigen::Matrix2d A;
  Eigen::Vector2d B;
  DiscreteDoubleIntegrator() {
    A << 1, kDt, 0, 1;
    B << 0.5 * kDt * kDt, kDt;
  }
  Eigen::RowVector2d lqr_gain() const {
    return dlqr(A, B, kDt * Eigen::MatrixXd::Identity(2, 2),
                Eigen::MatrixXd::Constant(1, 1, 0.1 * kDt), kGamma)
        .K;
  }
  /// Discounted cost of u = −Kx from a fixed set of starts over 400 steps (γ^400 ≈ 1e-9).
  double cost(const Eigen::VectorXd& K) const {
    double c = 0;
    for (const Eigen::Vector2d& x0 : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)}) {
      Eigen::Vector2d x = x0;
      double discount = 1;
      for (int n = 0; n < 400; ++n) {
        const double u = -K.dot(x);
        c += discount * kDt * (x.squaredNorm() + 0.1 * u * u);
        x = A * x + B * u;
        discount *= kGamma;
      }
    }
    return c;
  }
};

TEST(WeightPerturbation, LearnsTheLqrGainOfTheDoubleIntegrator) {
  const DiscreteDoubleIntegrator sys;
  const Eigen::RowVector2d K_star = sys.lqr_gain();
  Rng rng(3, 0);
  const auto r = weight_perturbation([&](const Eigen::VectorXd& K) { return sys.cost(K); },
                                     Eigen::Vector2d(0.5, 0.5),
                                     {.sigma = 0.02, .rate = 40.0, .iterations = 4000}, rng);
  EXPECT_LT(r.cost.back(), r.cost.front());
  EXPECT_NEAR(r.w[0], K_star[0], 0.03 * K_star[0]);
  EXPECT_NEAR(r.w[1], K_star[1], 0.03 * K_star[1]);
}

/// Scalar x' = a x + b u, g = q x² + r u², γ: the discounted LQR gain in closed form via dlqr.
struct ScalarLqr {
  double a = 1.0, b = 0.5, q = 1.0, r = 0.5, gamma = 0.9;
  double gain() const {
    return dlqr(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r), gamma)
        .K(0, 0);
  }
};

TEST(Reinforce, LearnsTheScalarLqrGain) {
  const ScalarLqr sys;
  const double sigma = 0.2;
  // θ is the feedback coefficient: u = θ x + σ ε, so θ* = −K.
  auto rollout = [&](const Eigen::VectorXd& theta, Rng& rng) {
    Episode ep{0, Eigen::VectorXd::Zero(1)};
    double x = 1, discount = 1;
    for (int n = 0; n < 60; ++n) {
      const double eps = rng.normal();
      const double u = theta[0] * x + sigma * eps;
      ep.cost += discount * (sys.q * x * x + sys.r * u * u);
      ep.eligibility[0] += eps / sigma * x;  // ∂ log N(u; θx, σ²)/∂θ
      x = sys.a * x + sys.b * u;
      discount *= sys.gamma;
    }
    return ep;
  };
  Rng rng(4, 0);
  const auto r =
      reinforce(rollout, Eigen::VectorXd::Constant(1, -0.2),
                {.rate = 0.002, .baseline_rate = 0.05, .episodes = 20000, .batch = 10}, rng);
  EXPECT_NEAR(-r.theta[0], sys.gain(), 0.05 * sys.gain());
}

TEST(TdLambda, LearnsTheRandomWalkValuesForEveryLambda) {
  // Sutton & Barto's 5-state random walk: terminal states beyond both ends, cost 1 on leaving
  // right, γ = 1; the value of state s (1..5) is s/6.
  for (double lambda : {0.0, 0.6, 1.0}) {
    TdLambda td(5, {.discount = 1.0, .lambda = lambda});
    Rng rng(6, static_cast<std::uint64_t>(lambda * 10));
    auto phi = [](int s) { return Eigen::VectorXd(Eigen::VectorXd::Unit(5, s - 1)); };
    for (int episode = 0; episode < 20000; ++episode) {
      const double rate = 0.1 / (1 + episode / 200.0);  // Robbins–Monro: Σ = ∞, Σ² < ∞
      td.reset_trace();
      int s = 3;
      while (true) {
        const int next = s + (rng.uniform() < 0.5 ? -1 : 1);
        const bool terminal = next == 0 || next == 6;
        const double cost = next == 6 ? 1.0 : 0.0;
        td.update(phi(s), cost, terminal ? Eigen::VectorXd::Zero(5) : phi(next), terminal, rate);
        if (terminal) break;
        s = next;
      }
    }
    for (int s = 1; s <= 5; ++s) {
      EXPECT_NEAR(td.weights()[s - 1], s / 6.0, 0.03) << "lambda " << lambda << " state " << s;
    }
  }
}

TEST(QLearning, LearnsQStarOfADeterministicChain) {
  // States 0..5; actions 0 = left (a wall at 0), 1 = right; state 5 is the goal (terminal);
  // cost 1 per step, γ = 0.9. V*(s) = (1 − γ^d)/(1 − γ), d = 5 − s; Q*(s, right) = V*(s),
  // Q*(s, left) = 1 + γ V*(max(s − 1, 0)).
  const double gamma = 0.9;
  auto v_star = [&](int s) { return (1 - std::pow(gamma, 5 - s)) / (1 - gamma); };
  QLearning ql(6, 2, {.discount = gamma, .epsilon = 0.5});
  Rng rng(8, 0);
  for (int episode = 0; episode < 3000; ++episode) {
    int s = static_cast<int>(rng.below(5));
    for (int step = 0; step < 100; ++step) {
      const int a = ql.act(s, rng);
      const int next = a == 1 ? s + 1 : std::max(s - 1, 0);
      const bool terminal = next == 5;
      ql.update(s, a, 1.0, next, terminal, 0.2);
      if (terminal) break;
      s = next;
    }
  }
  for (int s = 0; s < 5; ++s) {
    EXPECT_NEAR(ql.q(s, 1), v_star(s), 1e-6) << s;
    EXPECT_NEAR(ql.q(s, 0), 1 + gamma * v_star(std::max(s - 1, 0)), 1e-6) << s;
    EXPECT_EQ(ql.greedy(s), 1);
  }
}

TEST(ActorCritic, LearnsTheScalarLqrGain) {
  const ScalarLqr sys;
  // Critic features [x², 1] represent J of any linear policy with additive noise exactly;
  // actor feature [x]: u = θ x + σ ε.
  ActorCritic ac(1, 2,
                 {.discount = sys.gamma,
                  .lambda = 0.5,
                  .critic_rate = 0.05,
                  .actor_rate = 0.005,
                  .exploration = 0.2});
  ac.theta()[0] = -0.2;
  Rng rng(10, 0);
  auto phi = [](double x) { return Eigen::Vector2d(x * x, 1.0); };
  for (int episode = 0; episode < 20000; ++episode) {
    double x = rng.uniform(-1, 1);
    ac.reset_traces();
    for (int n = 0; n < 30; ++n) {
      const Eigen::VectorXd psi = Eigen::VectorXd::Constant(1, x);
      double eps;
      const double u = ac.act(psi, rng, &eps);
      const double cost = sys.q * x * x + sys.r * u * u;
      const double next = sys.a * x + sys.b * u;
      ac.learn(psi, eps, phi(x), cost, phi(next), false);
      x = next;
    }
  }
  EXPECT_NEAR(-ac.theta()[0], sys.gain(), 0.05 * sys.gain());
  // The critic's quadratic coefficient approaches the LQR cost-to-go S (noise only adds a
  // constant).
  const double s =
      dlqr(Eigen::MatrixXd::Constant(1, 1, sys.a), Eigen::MatrixXd::Constant(1, 1, sys.b),
           Eigen::MatrixXd::Constant(1, 1, sys.q), Eigen::MatrixXd::Constant(1, 1, sys.r),
           sys.gamma)
          .S(0, 0);
  EXPECT_NEAR(ac.critic().weights()[0], s, 0.1 * s);
}

}  // namespace
}  // namespace gaitlab::control
