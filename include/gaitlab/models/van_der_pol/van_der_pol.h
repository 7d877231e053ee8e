#pragma once
/// The Van der Pol oscillator (thesis 3.4, Fig. 3-2):  ẍ + μ(x² − 1)ẋ + x = 0,  μ >= 0.
///
/// For μ > 0 it has a single stable limit cycle, of amplitude ≈ 2 for small μ and period
/// 2π(1 + μ²/16 − 5μ⁴/3072 + O(μ⁶)) (Strogatz 1994, 7.6; Andersen & Geer 1982); its
/// nontrivial Floquet multiplier is exp(−μ ∮ (x² − 1) dt), the integral of the divergence.
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "gaitlab/sim/state.h"
#include "gaitlab/sim/taylor.h"

namespace gaitlab::models {

/// The Van der Pol oscillator as a ContinuousModel (dimensionless time and position).
struct VanDerPol {
  struct Params {
    double mu = 0.2;  // damping parameter μ, >= 0 (thesis Fig. 3-2: 0.2)
  };
  /// State (x, ẋ).
  struct State : sim::StateVector<2> {
    using StateVector::StateVector;
    double position() const { return (*this)[0]; }
    double velocity() const { return (*this)[1]; }
  };

  Params p;

  VanDerPol() = default;
  /// Throws std::invalid_argument naming the parameter if μ < 0 or not finite.
  explicit VanDerPol(Params params) : p(params) {
    if (!(p.mu >= 0) || !std::isfinite(p.mu)) {
      throw std::invalid_argument("VanDerPol: mu = " + std::to_string(p.mu) +
                                  " is out of range; allowed [0, inf)");
    }
  }

  State derivative(double /*t*/, const State& s) const {
    const double x = s.position(), v = s.velocity();
    return State(v, -p.mu * (x * x - 1) * v - x);
  }

  /// The Taylor jet of order P for sim::Method::kTaylor (sim/taylor.h): c[k] = (x, ẋ)^(k)(t)/k!,
  /// k = 0..P. With y = ẋ, w = x² and u = (1 − w)·y (Cauchy products of the coefficient
  /// sequences), the equations x' = y, y' = μu − x give
  ///   x_{k+1} = y_k/(k + 1),   y_{k+1} = (μ·u_k − x_k)/(k + 1),
  ///   w_k = Σ_{j=0..k} x_j·x_{k−j},   u_k = (1 − w_0)·y_k − Σ_{j=1..k} w_j·y_{k−j}:
  /// about 0.75·P² multiply-adds, unrolled (every length is a compile-time constant), on the
  /// stack.
  ///
  /// The recurrence is serial from one order to the next, so the terms of the newest
  /// coefficients are added last, and y_{k+1} is formed as α_k·y_k − β_k with
  /// α_k = μ(1 − w_0)/(k + 1) known from the start: one multiply and one subtraction lie between
  /// y_k and y_{k+1}, and the products of older coefficients overlap that chain.
  template <int P>
  void taylor_jet(double /*t*/, const State& s, std::span<State, P + 1> c) const {
    sim::TaylorSequence<P> x, y, w;  // x, ẋ and x²
    x.set(0, s[0]);
    y.set(0, s[1]);
    w.set(0, s[0] * s[0]);
    const double mu = p.mu, mu_a = mu * (1 - w[0]);
    c[0] = s;
    sim::for_each_order<P>([&]<int k>() {
      if constexpr (k >= 1) {
        // w_k: the pairs j < k − j doubled, the middle square when k is even, the pair with
        // x_k (j = 0) last.
        double middle = 0;
        if constexpr (k % 2 == 0) middle = x[k / 2] * x[k / 2];
        w.set(k, middle + 2 * (sim::cauchy<k, 1, (k - 1) / 2>(x, x) + x[0] * x[k]));
      }
      // Σ_{j=1..k} w_j·y_{k−j}: j = 2..k−1, then w_k·y_0 and w_1·y_{k−1}, the newest.
      double sum = sim::cauchy<k, 2, k - 1>(w, y);
      if constexpr (k >= 2) sum += w[k] * y[0];
      if constexpr (k >= 1) sum += w[1] * y[k - 1];
      constexpr double inv = sim::kTaylorInverse[k];  // 1/(k + 1)
      const double x1 = y[k] * inv;
      const double y1 = (mu_a * inv) * y[k] - (mu * sum + x[k]) * inv;
      x.set(k + 1, x1);
      y.set(k + 1, y1);
      c[k + 1] = State(x1, y1);
    });
  }

  /// Divergence of the vector field, −μ(x² − 1): its integral over a period gives the log of
  /// the return map's slope at the fixed point.
  double divergence(const State& s) const { return -p.mu * (s.position() * s.position() - 1); }

  /// The small-μ series of the limit cycle's period, 2π(1 + μ²/16 − 5μ⁴/3072).
  static double period_series(double mu) {
    constexpr double kTwoPi = 6.283185307179586;
    const double m2 = mu * mu;
    return kTwoPi * (1 + m2 / 16 - 5 * m2 * m2 / 3072);
  }
};

}  // namespace gaitlab::models
