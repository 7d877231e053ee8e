#pragma once
/// A generic actor–critic (thesis 2.5; the structure reused by the Toddler learner of chapter 5):
/// a linear TD(λ) critic Ĵ(x) = vᵀφ(x) and a Gaussian actor u = θᵀψ(x) + σ ε, ε ~ N(0, I),
/// both updated online from the critic's TD error δ = g + γ Ĵ(x') − Ĵ(x):
///   critic: TD(λ) (td_lambda.h);
///   actor:  e_θ ← γλ e_θ + ∂/∂θ log π = γλ e_θ + (ε/σ) ψ(x),  θ ← θ − β δ e_θ
/// (δ > 0 means the action did worse than expected, so θ moves away from it; cost is
/// minimised). For a scalar input; the actor's features ψ and the critic's φ are any vectors.
#include <stdexcept>

#include <Eigen/Core>

#include "gaitlab/control/td_lambda.h"
#include "gaitlab/util/random.h"

namespace gaitlab::control {

/// Online actor–critic with a scalar Gaussian policy.
class ActorCritic {
 public:
  struct Params {
    double discount = 0.9;     // γ, in [0, 1]
    double lambda = 0.5;       // λ of both traces, in [0, 1]
    double critic_rate = 0.1;  // α, > 0
    double actor_rate = 0.01;  // β, > 0
    double exploration = 0.1;  // σ of the policy noise, > 0
  };

  /// Throws std::invalid_argument on feature counts < 1 or parameters out of range.
  ActorCritic(int actor_features, int critic_features, Params p)
      : p_(p),
        critic_(critic_features, {p.discount, p.lambda}),
        theta_(Eigen::VectorXd::Zero(actor_features)),
        e_(theta_) {
    if (actor_features < 1) throw std::invalid_argument("ActorCritic: actor_features >= 1");
    if (!(p.critic_rate > 0) || !(p.actor_rate > 0) || !(p.exploration > 0)) {
      throw std::invalid_argument("ActorCritic: rates and exploration must be > 0");
    }
  }

  Eigen::VectorXd& theta() { return theta_; }
  const Eigen::VectorXd& theta() const { return theta_; }
  TdLambda& critic() { return critic_; }
  const TdLambda& critic() const { return critic_; }

  /// The mean action θᵀψ.
  double mean_action(const Eigen::VectorXd& psi) const { return theta_.dot(psi); }

  /// Draws the exploring action for actor features ψ; remember the returned noise ε for learn().
  double act(const Eigen::VectorXd& psi, Rng& rng, double* noise) const {
    const double eps = rng.normal();
    if (noise) *noise = eps;
    return mean_action(psi) + p_.exploration * eps;
  }

  /// Learns from one transition: actor features ψ(x), the noise ε of the action taken, the
  /// critic features φ(x) and φ(x'), the cost g, terminal flag. Returns δ.
  double learn(const Eigen::VectorXd& psi, double noise, const Eigen::VectorXd& phi, double cost,
               const Eigen::VectorXd& phi_next, bool terminal) {
    e_ = p_.discount * p_.lambda * e_ + (noise / p_.exploration) * psi;
    const double delta = critic_.update(phi, cost, phi_next, terminal, p_.critic_rate);
    theta_ -= p_.actor_rate * delta * e_;
    if (terminal) e_.setZero();
    return delta;
  }

  /// Clears both traces (start of an episode).
  void reset_traces() {
    e_.setZero();
    critic_.reset_trace();
  }

 private:
  Params p_;
  TdLambda critic_;
  Eigen::VectorXd theta_, e_;
};

}  // namespace gaitlab::control
