// A user's own C++ model bound at full speed (docs/python.md, "Binding your own C++ model"):
// the model is a plain struct satisfying sim::ContinuousModel, and one statement binds it.
// Built by python/CMakeLists.txt as the module `damped_oscillator` (the target
// gaitlab_example_user_model), imported by tests/python/test_user_model.py.
#include <cmath>

#include "gaitlab/python/bind.h"
#include "gaitlab/sim/state.h"

/// A damped harmonic oscillator ẍ + 2ζωẋ + ω²x = 0; energy ½ẋ² + ½ω²x² (per unit mass).
struct DampedOscillator {
  struct Params {
    double omega = 1.0;    // ω [rad/s], > 0
    double damping = 0.1;  // ζ, >= 0
  };
  /// State (x, ẋ).
  struct State : gaitlab::sim::StateVector<2> {
    using StateVector::StateVector;
  };
  Params p;

  DampedOscillator() = default;
  /// Throws std::invalid_argument (ValueError in Python) on a non-positive ω.
  explicit DampedOscillator(Params params) : p(params) {
    if (!(p.omega > 0)) throw std::invalid_argument("DampedOscillator: omega must be > 0");
  }
  State derivative(double /*t*/, const State& x) const {
    return State(x[1], -2 * p.damping * p.omega * x[1] - p.omega * p.omega * x[0]);
  }
  double energy(const State& x) const {
    return 0.5 * x[1] * x[1] + 0.5 * p.omega * p.omega * x[0] * x[0];
  }
};

PYBIND11_MODULE(damped_oscillator, m) {
  gaitlab::python::ModelClass<DampedOscillator>(m, "DampedOscillator", "ẍ + 2ζωẋ + ω²x = 0.",
                                                {"position", "velocity"})
      .param("omega", &DampedOscillator::Params::omega, "ω [rad/s], > 0")
      .param("damping", &DampedOscillator::Params::damping, "ζ, >= 0")
      .done();
}
