#pragma once
/// Tile coding (CMAC; Sutton & Barto 1998, 8.3.2; thesis 2.3, 5.5): `tilings` overlapping
/// grids over a box in D dimensions, each offset by a fraction of a tile, so that a point
/// activates exactly one tile per tiling. A linear approximator on these binary features,
/// f(x) = Σ w[active(x)], generalises locally with resolution tile width / tilings.
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace gaitlab::control {

/// Tile coding over [lo_d, hi_d] in each of D dimensions (points outside are clamped).
template <int D>
class TileCoding {
 public:
  struct Params {
    std::array<double, D> lo;
    std::array<double, D> hi;  // > lo
    std::array<int, D> tiles;  // tiles across [lo, hi] per dimension, >= 1
    int tilings = 8;           // >= 1
  };

  /// Throws std::invalid_argument naming the parameter out of range.
  explicit TileCoding(Params p) : p_(p) {
    if (p_.tilings < 1) throw std::invalid_argument("TileCoding: tilings must be >= 1");
    per_tiling_ = 1;
    for (int d = D - 1; d >= 0; --d) {
      if (!(p_.hi[d] > p_.lo[d])) {
        throw std::invalid_argument("TileCoding: hi[" + std::to_string(d) + "] must be > lo");
      }
      if (p_.tiles[d] < 1) {
        throw std::invalid_argument("TileCoding: tiles[" + std::to_string(d) + "] must be >= 1");
      }
      stride_[d] = per_tiling_;
      per_tiling_ *= p_.tiles[d] + 1;  // one extra tile per axis for the offset tilings
    }
  }

  /// Number of features (weights): tilings × Π (tiles_d + 1).
  int size() const { return p_.tilings * per_tiling_; }
  int tilings() const { return p_.tilings; }

  /// Writes the active feature of each tiling into out (out.size() == tilings()). Tiling k is
  /// displaced by k·(2d + 1)/tilings of a tile along axis d (asymmetric offsets, which avoid the
  /// diagonal artefacts of equal offsets; Miller & Glanz 1996).
  template <class Vec>
  void active(const Vec& x, std::span<int> out) const {
    for (int k = 0; k < p_.tilings; ++k) {
      int index = k * per_tiling_;
      for (int d = 0; d < D; ++d) {
        const double width = (p_.hi[d] - p_.lo[d]) / p_.tiles[d];
        const double clamped = std::min(std::max(static_cast<double>(x[d]), p_.lo[d]), p_.hi[d]);
        double offset = static_cast<double>(k * (2 * d + 1) % p_.tilings) / p_.tilings;
        int t = static_cast<int>(std::floor((clamped - p_.lo[d]) / width + offset));
        t = std::min(std::max(t, 0), p_.tiles[d]);
        index += t * stride_[d];
      }
      out[k] = index;
    }
  }

  /// f(x) = Σ_k w[active_k(x)]; w.size() == size().
  template <class Vec>
  double value(std::span<const double> w, const Vec& x) const {
    std::vector<int> a(p_.tilings);
    active(x, a);
    double v = 0;
    for (int i : a) v += w[i];
    return v;
  }

 private:
  Params p_;
  std::array<int, D> stride_{};
  int per_tiling_ = 1;
};

}  // namespace gaitlab::control
