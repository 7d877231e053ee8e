#pragma once
/// The Dormand–Prince 5(4) embedded Runge–Kutta pair with its 4th-order dense output
/// (Dormand & Prince 1980; dense output of Hairer, Nørsett & Wanner, "Solving ODEs I", II.6).
///
/// Written here rather than taken from Boost.Odeint because Odeint has no event location and
/// its dense-output stepper cannot be re-stepped to an event time; bench/README.md measures the
/// two side by side. Fixed-size states only: no heap allocation per step.
#include <algorithm>
#include <cmath>

#include "gaitlab/sim/flatten.h"
#include "gaitlab/sim/hybrid_model.h"

namespace gaitlab::sim {

/// One Dormand–Prince stepper for a model. attempt() takes a step of any size from (t, x) with
/// the derivative f0 = f(t, x) known (first-same-as-last), and leaves the new state, its
/// derivative and what dense output needs; the error estimate is scaled by atol + rtol·|x|.
template <ContinuousModel M>
class Dopri5 {
 public:
  using State = typename M::State;
  static constexpr int kOrder = 5;
  static constexpr bool kHasErrorEstimate = true;
  /// Derivative evaluations per attempt(): 5 new stages and the end point's derivative.
  static constexpr int kStepEvaluations = 6;

  /// Takes one step of size h; returns the mean square of the scaled error (<= 1 means
  /// acceptable; the square root is left to the caller, which needs only its logarithm).
  ///
  /// The stage sums are written component by component, x_i + (h a_i1) k1_i + ... with the
  /// newest stage last, as scalar code: for the small states of our models this keeps each
  /// stage's dependency chain short and avoids the store-to-packet-load stalls that Eigen's
  /// 2-wide packets cost when a model writes its derivative one component at a time
  /// (bench/README.md measures the difference).
  ///
  /// `flatten` (GAITLAB_FLATTEN) inlines the model's derivative (and all it calls) into the step
  /// whatever else the translation unit instantiates: in a large unit, such as the Python module's,
  /// GCC's unit-growth limits otherwise leave it out of line and the step runs ~20% slower.
  GAITLAB_FLATTEN double attempt(const M& m, double t, const State& x, const State& f0, double h,
                                 double rtol, double atol) {
    constexpr int N = State::RowsAtCompileTime;
    constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    constexpr double a21 = 1.0 / 5;
    constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
    constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
    constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                     a54 = -212.0 / 729;
    constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                     a65 = -5103.0 / 18656;
    constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                     a76 = 11.0 / 84;
    constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                     e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
    // The stages live in locals (registers) and are stored for the dense output only at the
    // end: reading a stage back from memory as a packet right after the model stored it one
    // component at a time stalls the pipeline on every stage.
    const State& k1 = f0;
    State y;
    for (int i = 0; i < N; ++i) y[i] = x[i] + (h * a21) * k1[i];
    const State k2 = m.derivative(t + c2 * h, y);
    for (int i = 0; i < N; ++i) y[i] = x[i] + (h * a31) * k1[i] + (h * a32) * k2[i];
    const State k3 = m.derivative(t + c3 * h, y);
    for (int i = 0; i < N; ++i) {
      y[i] = x[i] + (h * a41) * k1[i] + (h * a42) * k2[i] + (h * a43) * k3[i];
    }
    const State k4 = m.derivative(t + c4 * h, y);
    for (int i = 0; i < N; ++i) {
      y[i] = x[i] + (h * a51) * k1[i] + (h * a52) * k2[i] + (h * a53) * k3[i] + (h * a54) * k4[i];
    }
    const State k5 = m.derivative(t + c5 * h, y);
    for (int i = 0; i < N; ++i) {
      y[i] = x[i] + (h * a61) * k1[i] + (h * a62) * k2[i] + (h * a63) * k3[i] + (h * a64) * k4[i] +
             (h * a65) * k5[i];
    }
    const State k6 = m.derivative(t + h, y);
    State x1;
    for (int i = 0; i < N; ++i) {
      x1[i] = x[i] + (h * a71) * k1[i] + (h * a73) * k3[i] + (h * a74) * k4[i] + (h * a75) * k5[i] +
              (h * a76) * k6[i];
    }
    const State k7 = m.derivative(t + h, x1);
    double sum = 0;
    for (int i = 0; i < N; ++i) {
      const double err = (h * e1) * k1[i] + (h * e3) * k3[i] + (h * e4) * k4[i] + (h * e5) * k5[i] +
                         (h * e6) * k6[i] + (h * e7) * k7[i];
      const double scale = atol + rtol * std::max(std::abs(x[i]), std::abs(x1[i]));
      sum += (err / scale) * (err / scale);
    }
    t0_ = t;
    h_ = h;
    x0_ = x;
    k1_ = k1;
    k3_ = k3;
    k4_ = k4;
    k5_ = k5;
    k6_ = k6;
    k7_ = k7;
    x1_ = x1;
    dense_ready_ = false;
    return sum / N;
  }

  /// The state and derivative at the end of the last attempted step.
  const State& state() const { return x1_; }
  const State& derivative() const { return k7_; }

  /// The dense output at time t in [t0, t0 + h] of the last step (4th order).
  State dense(double t) {
    if (!dense_ready_) prepare_dense();
    const double theta = (t - t0_) / h_;
    const double theta1 = 1 - theta;
    return State(r1_ + theta * (r2_ + theta1 * (r3_ + theta * (r4_ + theta1 * r5_))));
  }

 private:
  void prepare_dense() {
    constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                     d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                     d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;
    r1_ = x0_;
    r2_ = x1_ - x0_;
    r3_ = h_ * k1_ - r2_;
    r4_ = r2_ - h_ * k7_ - r3_;
    r5_ = h_ * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
    dense_ready_ = true;
  }

  double t0_ = 0, h_ = 0;
  State x0_, x1_, k1_, k3_, k4_, k5_, k6_, k7_;
  State r1_, r2_, r3_, r4_, r5_;
  bool dense_ready_ = false;
};

}  // namespace gaitlab::sim
