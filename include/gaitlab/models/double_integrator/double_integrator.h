#pragma once
/// The double integrator ẍ = u (thesis 2.6.1): a unit mass pushed by a force u on a
/// frictionless line. State (x [m], ẋ [m/s]), input u [N], optionally limited to |u| <= u_max.
///
/// Its linearisation is exact: A = [[0, 1], [0, 0]], B = [0, 1]ᵀ; with Q = I, R = 1 the LQR
/// gain is K = [1, √3] and the cost-to-go S = [[√3, 1], [1, √3]].
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "gaitlab/sim/state.h"

namespace gaitlab::models {

/// ẍ = u as a control::ControlledModel (and control::InputLimited).
struct DoubleIntegrator {
  struct Params {
    double max_force = std::numeric_limits<double>::infinity();  // u_max [N], > 0
  };
  /// State (x, ẋ).
  struct State : sim::StateVector<2> {
    using StateVector::StateVector;
    double position() const { return (*this)[0]; }
    double velocity() const { return (*this)[1]; }
  };
  using Input = Eigen::Matrix<double, 1, 1>;

  Params p;

  DoubleIntegrator() = default;
  /// Throws std::invalid_argument naming the parameter unless u_max > 0.
  explicit DoubleIntegrator(Params params) : p(params) {
    if (!(p.max_force > 0)) {
      throw std::invalid_argument("DoubleIntegrator: max_force = " + std::to_string(p.max_force) +
                                  " is out of range; allowed (0, inf]");
    }
  }

  State derivative(double /*t*/, const State& x, const Input& u) const {
    return State(x.velocity(), u[0]);
  }
  Input input_min() const { return Input(-p.max_force); }
  Input input_max() const { return Input(p.max_force); }
};

}  // namespace gaitlab::models
