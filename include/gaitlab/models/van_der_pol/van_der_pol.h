#pragma once
/// The Van der Pol oscillator (thesis 3.4, Fig. 3-2):  ẍ + μ(x² − 1)ẋ + x = 0,  μ >= 0.
///
/// For μ > 0 it has a single stable limit cycle, of amplitude ≈ 2 for small μ and period
/// 2π(1 + μ²/16 − 5μ⁴/3072 + O(μ⁶)) (Strogatz 1994, 7.6; Andersen & Geer 1982); its
/// nontrivial Floquet multiplier is exp(−μ ∮ (x² − 1) dt), the integral of the divergence.
#include <cmath>
#include <stdexcept>
#include <string>

#include "gaitlab/sim/state.h"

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
