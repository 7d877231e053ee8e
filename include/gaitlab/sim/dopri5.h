#pragma once
/// The Dormand–Prince 5(4) embedded Runge–Kutta pair with its 4th-order dense output
/// (Dormand & Prince 1980; dense output of Hairer, Nørsett & Wanner, "Solving ODEs I", II.6).
///
/// Written here rather than taken from Boost.Odeint because Odeint has no event location and
/// its dense-output stepper cannot be re-stepped to an event time; bench/README.md measures the
/// two side by side. Fixed-size states only: no heap allocation per step.
#include <algorithm>
#include <cmath>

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

  /// Takes one step of size h; returns the RMS scaled error norm (<= 1 means acceptable).
  double attempt(const M& m, double t, const State& x, const State& f0, double h, double rtol,
                 double atol) {
    constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    constexpr double a21 = 1.0 / 5;
    constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
    constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
    constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                     a54 = -212.0 / 729;
    constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                     a64 = 49.0 / 176, a65 = -5103.0 / 18656;
    constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192,
                     a75 = -2187.0 / 6784, a76 = 11.0 / 84;
    constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                     e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
    t0_ = t;
    h_ = h;
    x0_ = x;
    k1_ = f0;
    k2_ = m.derivative(t + c2 * h, State(x + h * (a21 * k1_)));
    k3_ = m.derivative(t + c3 * h, State(x + h * (a31 * k1_ + a32 * k2_)));
    k4_ = m.derivative(t + c4 * h, State(x + h * (a41 * k1_ + a42 * k2_ + a43 * k3_)));
    k5_ = m.derivative(t + c5 * h,
                       State(x + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_)));
    k6_ = m.derivative(t + h,
                       State(x + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_)));
    x1_ = x + h * (a71 * k1_ + a73 * k3_ + a74 * k4_ + a75 * k5_ + a76 * k6_);
    k7_ = m.derivative(t + h, x1_);
    const State err = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
    const State scale = (atol + rtol * x0_.cwiseAbs().cwiseMax(x1_.cwiseAbs()).array()).matrix();
    dense_ready_ = false;
    return std::sqrt((err.array() / scale.array()).square().mean());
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
  State x0_, x1_, k1_, k2_, k3_, k4_, k5_, k6_, k7_;
  State r1_, r2_, r3_, r4_, r5_;
  bool dense_ready_ = false;
};

}  // namespace gaitlab::sim
