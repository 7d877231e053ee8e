#pragma once
/// The classical fixed-step 4th-order Runge–Kutta method, with cubic Hermite dense output
/// (3rd order, from the states and derivatives at both ends of a step) for event location.
#include "gaitlab/sim/flatten.h"
#include "gaitlab/sim/hybrid_model.h"

namespace gaitlab::sim {

/// RK4 stepper with the same interface as Dopri5 (attempt/state/derivative/dense); it has no
/// error estimate, so attempt() returns 0 and the simulator only uses it with fixed steps.
template <ContinuousModel M>
class Rk4 {
 public:
  using State = typename M::State;
  static constexpr int kOrder = 4;
  static constexpr bool kHasErrorEstimate = false;
  /// Derivative evaluations per attempt(): 3 new stages and the end point's derivative.
  static constexpr int kStepEvaluations = 4;

  /// Takes one step of size h from (t, x) with f0 = f(t, x); always "acceptable" (returns a
  /// zero error, in the same mean-square units as Dopri5::attempt). Flattened as
  /// Dopri5::attempt is: otherwise whether the model's derivative is inlined here depends on
  /// what else the translation unit instantiates (the compass gait's RK4 map took 1.4× as long
  /// once the bench also instantiated its Taylor jet).
  GAITLAB_FLATTEN double attempt(const M& m, double t, const State& x, const State& f0, double h,
                                 double /*rtol*/, double /*atol*/) {
    t0_ = t;
    h_ = h;
    x0_ = x;
    f0_ = f0;
    const State k2 = m.derivative(t + h / 2, State(x + (h / 2) * f0));
    const State k3 = m.derivative(t + h / 2, State(x + (h / 2) * k2));
    const State k4 = m.derivative(t + h, State(x + h * k3));
    x1_ = x + (h / 6) * (f0 + 2 * k2 + 2 * k3 + k4);
    f1_ = m.derivative(t + h, x1_);  // the next step's first stage
    return 0.0;
  }

  const State& state() const { return x1_; }
  const State& derivative() const { return f1_; }

  /// Cubic Hermite interpolant on the last step at time t in [t0, t0 + h].
  State dense(double t) const {
    const double s = (t - t0_) / h_;
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
                 h11 = s3 - s2;
    return State(h00 * x0_ + (h10 * h_) * f0_ + h01 * x1_ + (h11 * h_) * f1_);
  }

 private:
  double t0_ = 0, h_ = 0;
  State x0_, f0_, x1_, f1_;
};

}  // namespace gaitlab::sim
