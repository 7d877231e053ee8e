#pragma once
/// TD(λ) with accumulating eligibility traces (thesis 2.4.3; Sutton 1988) for a linear value
/// estimate Ĵ(x) = wᵀφ(x) of the discounted cost-to-go of the policy being followed:
///   δ = g + γ Ĵ(x') − Ĵ(x),  e ← γλ e + φ(x),  w ← w + α δ e.
/// λ = 0 is the one-step (value-iteration-like) update, λ = 1 the Monte-Carlo one. Converges
/// for linear approximators on-policy (Tsitsiklis & Van Roy 1997) with decaying α.
#include <stdexcept>

#include <Eigen/Core>

namespace gaitlab::control {

/// A linear TD(λ) critic over `features` features.
class TdLambda {
 public:
  struct Params {
    double discount = 0.9;  // γ, in [0, 1]
    double lambda = 0.5;    // λ, in [0, 1]
  };

  /// Throws std::invalid_argument on features < 1 or γ, λ outside [0, 1].
  TdLambda(int features, Params p) : p_(p), w_(Eigen::VectorXd::Zero(features)), e_(w_) {
    if (features < 1) throw std::invalid_argument("TdLambda: features must be >= 1");
    if (!(p.discount >= 0 && p.discount <= 1) || !(p.lambda >= 0 && p.lambda <= 1)) {
      throw std::invalid_argument("TdLambda: discount and lambda must be in [0, 1]");
    }
  }

  const Eigen::VectorXd& weights() const { return w_; }
  Eigen::VectorXd& weights() { return w_; }
  const Eigen::VectorXd& trace() const { return e_; }
  double value(const Eigen::VectorXd& phi) const { return w_.dot(phi); }

  /// Clears the eligibility trace (start of an episode).
  void reset_trace() { e_.setZero(); }

  /// One transition x → x' with cost g; `terminal` means x' ends the episode (Ĵ(x') = 0).
  /// Returns the TD error δ. rate α > 0.
  double update(const Eigen::VectorXd& phi, double cost, const Eigen::VectorXd& phi_next,
                bool terminal, double rate) {
    const double next = terminal ? 0.0 : w_.dot(phi_next);
    const double delta = cost + p_.discount * next - w_.dot(phi);
    e_ = p_.discount * p_.lambda * e_ + phi;
    w_ += rate * delta * e_;
    if (terminal) e_.setZero();
    return delta;
  }

 private:
  Params p_;
  Eigen::VectorXd w_, e_;
};

}  // namespace gaitlab::control
