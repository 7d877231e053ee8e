#pragma once
/// A small multilayer perceptron with one tanh hidden layer (thesis 2.3 and 6.3, the network
/// that augments the hopper controller): y = W₂ tanh(W₁ x + b₁) + b₂, with its parameter
/// gradient by back-propagation. Parameters are one flat vector, so any learner that updates a
/// weight vector (weight perturbation, REINFORCE, actor–critic) can train it.
#include <cmath>
#include <stdexcept>

#include <Eigen/Core>

#include "gaitlab/util/random.h"

namespace gaitlab::control {

/// MLP with `inputs` → `hidden` tanh units → `outputs` linear units.
class Mlp {
 public:
  /// Throws std::invalid_argument unless all three sizes are >= 1.
  Mlp(int inputs, int hidden, int outputs) : n_in_(inputs), n_h_(hidden), n_out_(outputs) {
    if (inputs < 1 || hidden < 1 || outputs < 1) {
      throw std::invalid_argument("Mlp: inputs, hidden and outputs must be >= 1");
    }
    params_ = Eigen::VectorXd::Zero(size());
  }

  /// Number of parameters: h·(in + 1) + out·(h + 1).
  int size() const { return n_h_ * (n_in_ + 1) + n_out_ * (n_h_ + 1); }
  int inputs() const { return n_in_; }
  int outputs() const { return n_out_; }
  Eigen::VectorXd& params() { return params_; }
  const Eigen::VectorXd& params() const { return params_; }

  /// Sets the weights to N(0, 1/fan-in) draws (biases zero) from rng.
  void randomize(Rng& rng) {
    params_.setZero();
    for (int i = 0; i < n_h_ * n_in_; ++i) params_[i] = rng.normal() / std::sqrt(n_in_);
    const int w2 = n_h_ * (n_in_ + 1);
    for (int i = 0; i < n_out_ * n_h_; ++i) params_[w2 + i] = rng.normal() / std::sqrt(n_h_);
  }

  /// y(x).
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const {
    return W2() * (W1() * x + b1()).array().tanh().matrix() + b2();
  }

  /// ∂y_k/∂params for output k (a vector of size()), by back-propagation.
  Eigen::VectorXd gradient(const Eigen::VectorXd& x, int k = 0) const {
    const Eigen::VectorXd h = (W1() * x + b1()).array().tanh().matrix();
    Eigen::VectorXd g = Eigen::VectorXd::Zero(size());
    // Output layer: ∂y_k/∂W2(k, j) = h_j, ∂y_k/∂b2(k) = 1.
    const int w2 = n_h_ * (n_in_ + 1);
    for (int j = 0; j < n_h_; ++j) g[w2 + j * n_out_ + k] = h[j];  // column-major W2
    g[w2 + n_out_ * n_h_ + k] = 1;
    // Hidden layer: δ_j = W2(k, j)(1 − h_j²); ∂/∂W1(j, i) = δ_j x_i; ∂/∂b1(j) = δ_j.
    for (int j = 0; j < n_h_; ++j) {
      const double delta = W2()(k, j) * (1 - h[j] * h[j]);
      for (int i = 0; i < n_in_; ++i) g[i * n_h_ + j] = delta * x[i];  // column-major W1
      g[n_h_ * n_in_ + j] = delta;
    }
    return g;
  }

 private:
  using ConstMap = Eigen::Map<const Eigen::MatrixXd>;
  using ConstVec = Eigen::Map<const Eigen::VectorXd>;
  ConstMap W1() const { return ConstMap(params_.data(), n_h_, n_in_); }
  ConstVec b1() const { return ConstVec(params_.data() + n_h_ * n_in_, n_h_); }
  ConstMap W2() const { return ConstMap(params_.data() + n_h_ * (n_in_ + 1), n_out_, n_h_); }
  ConstVec b2() const {
    return ConstVec(params_.data() + n_h_ * (n_in_ + 1) + n_out_ * n_h_, n_out_);
  }

  int n_in_, n_h_, n_out_;
  Eigen::VectorXd params_;
};

}  // namespace gaitlab::control
