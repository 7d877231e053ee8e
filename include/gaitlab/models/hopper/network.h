#pragma once
/// The small network π_w that augments Raibert's controller (thesis 6.3), evaluated from a flat
/// weight vector (HopperNetwork) or from a packed copy (PackedHopperNetwork, what the closed
/// loop runs for up to 32 units, the thesis's 25 among them).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "gaitlab/models/hopper/hopper.h"
#include "gaitlab/models/hopper/network_kernel.h"
#include "gaitlab/models/require_parameter.h"

namespace gaitlab::models {

/// The augmenting network π_w (thesis 6.3): 9 scaled inputs (z_ft, θ, φ, r, ẋ_ft, ż_ft, θ̇, φ̇,
/// ṙ), `hidden` tanh units, 2 linear outputs scaled to (τ [N m], F [N]): a hip torque and a
/// force along the leg (Hopper's u[0] and u[2]), added to Raibert's commands (6.3:
/// u = π_raibert + π_w). The leg output is a force, not a further set-point offset: a
/// set-point that moves continuously with the state (r and ṙ are inputs) lets the stop move
/// with the leg, and the stop damper's jump then holds the leg in a sliding mode on it (with
/// an offset output, the weights CMA-ES found ended 22 of 50 fresh drops in Zeno chatter).
/// The thesis calls u_1 "the linear force from the pneumatic spring". Its weights use the
/// layout of
/// control::Mlp(9, hidden, 2): W1 (hidden × 9, column-major), b1, W2 (2 × hidden,
/// column-major), b2; 12·hidden + 2 values (302 for the thesis's 25). w = 0 gives u = 0
/// exactly, so the zero vector is the plain Raibert controller. The thesis squashes the outputs
/// with a sigmoid to the actuator range; a linear output layer keeps π_0 = 0 (a sigmoid's
/// zero-weight output is ½, not 0).
struct HopperNetwork {
  static constexpr int kInputs = 9;
  static constexpr int kOutputs = 2;
  int hidden = 25;           // tanh units, >= 1
  double torque_scale = 50;  // τ per unit output [N m], > 0
  double force_scale = 200;  // F per unit output [N], > 0

  /// Number of weights: hidden·(9 + 1) + 2·(hidden + 1).
  std::size_t parameter_count() const {
    return static_cast<std::size_t>(hidden * (kInputs + 1) + kOutputs * (hidden + 1));
  }
  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const {
    require_parameter(hidden >= 1 && hidden <= 10000, "Hopper network", "hidden", hidden,
                      "[1, 10000]");
    require_finite_parameter(torque_scale > 0, "Hopper network", "torque_scale", torque_scale,
                             "(0, inf)");
    require_finite_parameter(force_scale > 0, "Hopper network", "force_scale", force_scale,
                             "(0, inf)");
  }
  /// The inputs, shifted and scaled so that hopping keeps most of them in [−1, 1].
  static Eigen::Matrix<double, kInputs, 1> inputs(const Hopper::State& x) {
    Eigen::Matrix<double, kInputs, 1> in;
    in << x.foot_z() - 1.0, x.leg_angle() / M_PI, x.body_angle() / M_PI,
        (x.leg_length() - 0.9) / 0.1, x.foot_x_rate() / 3, x.foot_z_rate() / 5,
        x.leg_angle_rate() / 10, x.body_angle_rate() / 5, x.leg_length_rate() / 2;
    return in;
  }
  /// π_w(x) for weights w (w.size() == parameter_count()); allocation-free.
  Hopper::Input operator()(std::span<const double> w, const Hopper::State& x) const {
    const auto in = inputs(x);
    const std::size_t h = static_cast<std::size_t>(hidden);
    const double* w1 = w.data();
    const double* b1 = w1 + h * kInputs;
    const double* w2 = b1 + h;
    const double* b2 = w2 + h * kOutputs;
    double y0 = b2[0], y1 = b2[1];
    for (std::size_t j = 0; j < h; ++j) {
      double a = b1[j];
      for (std::size_t i = 0; i < kInputs; ++i) a += w1[i * h + j] * in[static_cast<int>(i)];
      const double z = std::tanh(a);
      y0 += w2[2 * j] * z;
      y1 += w2[2 * j + 1] * z;
    }
    return {torque_scale * y0, 0, force_scale * y1};
  }
};

/// π_w with its weights copied into PackedNetworkWeights, evaluated by the fastest build of
/// network_kernel.h the CPU runs (hidden <= kHidden). Its outputs equal HopperNetwork's: bit
/// for bit on the portable build, to rounding on the AVX2 one
/// (tests/models/hopper/network_test.cc).
class PackedHopperNetwork {
 public:
  static constexpr int kHidden = PackedNetworkWeights::kUnits;
  /// Whether `net` fits the packed form.
  static bool fits(const HopperNetwork& net) { return net.hidden <= kHidden; }
  /// Packs w (net.parameter_count() values; fits(net), else std::invalid_argument).
  PackedHopperNetwork(const HopperNetwork& net, std::span<const double> w)
      : torque_scale_(net.torque_scale), force_scale_(net.force_scale) {
    if (!fits(net) || w.size() != net.parameter_count()) {
      throw std::invalid_argument("PackedHopperNetwork: needs hidden <= " +
                                  std::to_string(kHidden) + " and parameter_count() weights");
    }
    const std::size_t h = static_cast<std::size_t>(net.hidden);
    constexpr std::size_t n_in = HopperNetwork::kInputs;
    packed_.hidden = net.hidden;
    for (std::size_t j = 0; j < h; ++j) {
      for (std::size_t i = 0; i < n_in; ++i) packed_.w1[i][j] = w[i * h + j];
      packed_.b1[j] = w[n_in * h + j];
      packed_.w2[0][j] = w[(n_in + 1) * h + 2 * j];
      packed_.w2[1][j] = w[(n_in + 1) * h + 2 * j + 1];
    }
    packed_.b2[0] = w[(n_in + 3) * h];
    packed_.b2[1] = w[(n_in + 3) * h + 1];
  }
  /// π_w(x); allocation-free.
  Hopper::Input operator()(const Hopper::State& x) const {
    const auto in = HopperNetwork::inputs(x);
    double y[2];
    evaluate_packed_network(packed_, in.data(), y);
    return {torque_scale_ * y[0], 0, force_scale_ * y[1]};
  }
  /// The packed weights (for tests of the kernel's builds).
  const PackedNetworkWeights& packed() const { return packed_; }

 private:
  PackedNetworkWeights packed_;
  double torque_scale_, force_scale_;
};

}  // namespace gaitlab::models
