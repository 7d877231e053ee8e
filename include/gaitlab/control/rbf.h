#pragma once
/// Gaussian radial basis functions on a grid of centres (thesis 2.3): features
/// φ_i(x) = exp(−½ Σ_d ((x_d − c_id)/σ_d)²), optionally normalised to sum to one. A linear
/// approximator f(x) = wᵀφ(x) on them is smooth, with gradient ∂f/∂w = φ(x).
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

namespace gaitlab::control {

/// RBF features with centres on a regular grid over [lo, hi] (counts[d] >= 1 per axis; a count
/// of 1 puts the centre mid-box) and widths σ_d = width_factor × centre spacing.
template <int D>
class RadialBasis {
 public:
  struct Params {
    std::array<double, D> lo;
    std::array<double, D> hi;   // >= lo
    std::array<int, D> counts;  // centres per axis, >= 1
    double width_factor = 1.0;  // σ / spacing, > 0
    bool normalized = false;    // divide by Σ φ (a partition of unity)
  };

  /// Throws std::invalid_argument naming the parameter out of range.
  explicit RadialBasis(Params p) : p_(p) {
    if (!(p_.width_factor > 0))
      throw std::invalid_argument("RadialBasis: width_factor must be > 0");
    size_ = 1;
    for (int d = 0; d < D; ++d) {
      if (p_.counts[d] < 1) throw std::invalid_argument("RadialBasis: counts must be >= 1");
      if (!(p_.hi[d] >= p_.lo[d])) throw std::invalid_argument("RadialBasis: need hi >= lo");
      const double spacing =
          p_.counts[d] > 1 ? (p_.hi[d] - p_.lo[d]) / (p_.counts[d] - 1) : (p_.hi[d] - p_.lo[d]);
      sigma_[d] = p_.width_factor * (spacing > 0 ? spacing : 1.0);
      size_ *= p_.counts[d];
    }
    centres_.resize(size_);
    for (int i = 0; i < size_; ++i) {
      int r = i;
      for (int d = D - 1; d >= 0; --d) {
        const int k = r % p_.counts[d];
        r /= p_.counts[d];
        centres_[i][d] = p_.counts[d] > 1
                             ? p_.lo[d] + (p_.hi[d] - p_.lo[d]) * k / (p_.counts[d] - 1)
                             : 0.5 * (p_.lo[d] + p_.hi[d]);
      }
    }
  }

  int size() const { return size_; }
  const std::array<double, D>& centre(int i) const { return centres_[i]; }

  /// The feature vector φ(x).
  template <class Vec>
  Eigen::VectorXd features(const Vec& x) const {
    Eigen::VectorXd phi(size_);
    for (int i = 0; i < size_; ++i) {
      double s = 0;
      for (int d = 0; d < D; ++d) {
        const double z = (x[d] - centres_[i][d]) / sigma_[d];
        s += z * z;
      }
      phi[i] = std::exp(-0.5 * s);
    }
    if (p_.normalized) phi /= std::max(phi.sum(), 1e-300);
    return phi;
  }

 private:
  Params p_;
  std::array<double, D> sigma_{};
  std::vector<std::array<double, D>> centres_;
  int size_ = 0;
};

}  // namespace gaitlab::control
