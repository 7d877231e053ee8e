#pragma once
/// A single grid of overlapping binary tiles (thesis 5.6: "35 tiles for the policy (5 in θ_roll ×
/// 7 in θ̇_roll) and 11 tiles for the value function"). Unlike TileCoding (several offset
/// tilings, (tiles + 1)^D features each), the feature count here is exactly Π tiles_d: tile j of
/// axis d is centred at c_j = lo_d + j·h_d, h_d = (hi_d − lo_d)/(tiles_d − 1), and covers
/// |x_d − c_j| < overlap·h_d. With overlap in (0.5, 1) a point activates one or two tiles per
/// axis, so the 5 × 7 grid resolves 9 × 13 regions while neighbouring tiles share updates.
/// Features are normalised over the active set, φ_i(x) = 1/|active(x)|, so f(x) = Σ w_i φ_i(x)
/// is the mean of the active weights. Points outside the box are clamped onto it.
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace gaitlab::control {

/// Overlapping tiles over a D-dimensional box; at most 2^D tiles are active at a point.
template <int D>
class OverlappingTiles {
 public:
  static constexpr int kMaxActive = 1 << D;

  struct Params {
    std::array<double, D> lo;
    std::array<double, D> hi;  // > lo
    std::array<int, D> tiles;  // tile centres per axis, >= 2 (they include lo and hi)
    double overlap = 0.75;     // half-width of a tile in centre spacings, in (0.5, 1]
  };

  /// The indices of the active tiles of one point and their common feature value.
  struct Active {
    std::array<int, kMaxActive> index{};
    int count = 0;
    double feature() const { return 1.0 / count; }  // φ_i of each active tile
  };

  /// Throws std::invalid_argument naming the parameter out of range.
  explicit OverlappingTiles(Params p) : p_(p) {
    if (!(p_.overlap > 0.5 && p_.overlap <= 1.0)) {
      throw std::invalid_argument("OverlappingTiles: overlap must be in (0.5, 1]");
    }
    size_ = 1;
    for (int d = D - 1; d >= 0; --d) {
      if (!(p_.hi[d] > p_.lo[d])) {
        throw std::invalid_argument("OverlappingTiles: hi[" + std::to_string(d) + "] must be > lo");
      }
      if (p_.tiles[d] < 2) {
        throw std::invalid_argument("OverlappingTiles: tiles[" + std::to_string(d) +
                                    "] must be >= 2");
      }
      stride_[d] = size_;
      size_ *= p_.tiles[d];
    }
  }

  const Params& params() const { return p_; }
  /// Number of features (weights): Π tiles_d.
  int size() const { return size_; }
  /// The centre of tile j along axis d.
  double centre(int d, int j) const { return p_.lo[d] + j * spacing(d); }

  /// The active tiles at x (any type with x[d]); allocation-free.
  template <class Vec>
  Active active(const Vec& x) const {
    // Per axis: the one or two tiles whose open interval contains the clamped coordinate.
    std::array<std::array<int, 2>, D> axis{};
    std::array<int, D> n{};
    for (int d = 0; d < D; ++d) {
      const double h = spacing(d);
      const double xd = std::min(std::max(static_cast<double>(x[d]), p_.lo[d]), p_.hi[d]);
      const int j = std::min(static_cast<int>(std::floor((xd - p_.lo[d]) / h)), p_.tiles[d] - 1);
      for (int k = j; k <= std::min(j + 1, p_.tiles[d] - 1); ++k) {
        if (std::abs(xd - centre(d, k)) < p_.overlap * h) axis[d][n[d]++] = k;
      }
    }
    Active a;
    a.count = 1;
    for (int d = 0; d < D; ++d) a.count *= n[d];
    for (int c = 0; c < a.count; ++c) {
      int rest = c, index = 0;
      for (int d = 0; d < D; ++d) {
        index += axis[d][rest % n[d]] * stride_[d];
        rest /= n[d];
      }
      a.index[c] = index;
    }
    return a;
  }

  /// f(x) = Σ_i w_i φ_i(x), the mean of the active weights; w.size() == size().
  template <class Vec>
  double value(std::span<const double> w, const Vec& x) const {
    const Active a = active(x);
    double s = 0;
    for (int c = 0; c < a.count; ++c) s += w[a.index[c]];
    return s * a.feature();
  }

 private:
  double spacing(int d) const { return (p_.hi[d] - p_.lo[d]) / (p_.tiles[d] - 1); }

  Params p_;
  std::array<int, D> stride_{};
  int size_ = 1;
};

}  // namespace gaitlab::control
