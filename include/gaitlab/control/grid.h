#pragma once
/// Regular n-dimensional state grids and the interpolation of values stored on their nodes
/// (thesis 2.4.2: value iteration on a discretised continuous state space).
///
/// A grid is a product of axes. A bounded axis has `points` nodes from min to max inclusive and
/// clamps queries outside [min, max] to its edge (the "edge effects" of thesis 2.6.1); a
/// periodic axis (an angle) has `points` nodes covering [min, max) with max − min the period,
/// and wraps. Nodes are stored with the last axis varying fastest.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

namespace gaitlab::control {

/// One axis of a StateGrid.
struct GridAxis {
  double min = 0;  // first node
  double max = 1;  // last node (bounded), or min + period (periodic); > min
  int points = 2;  // >= 2
  bool periodic = false;

  /// Distance between neighbouring nodes.
  double spacing() const { return periodic ? (max - min) / points : (max - min) / (points - 1); }
  /// Coordinate of node i.
  double node(int i) const { return min + spacing() * i; }
};

/// How a value between nodes is interpolated.
enum class Interpolation {
  kMultilinear,  // the 2^D corners of the enclosing cell (bilinear in 2-D)
  kBarycentric,  // the D + 1 vertices of the enclosing simplex of the Kuhn triangulation
                 // (Munos & Moore 1998): cheaper in high dimension, piecewise linear
};

/// The nodes and weights that interpolate one point: value = Σ weight[k] · J[index[k]].
template <int K>
struct Stencil {
  std::array<std::int32_t, K> index;
  std::array<double, K> weight;
};

/// The enclosing cell of a point in separable form: its lowest node, the index offset to the
/// next node along each axis (a stride, or a wrap for a periodic axis), and the fraction along
/// each axis. The corner c (bit D−1−d set = upper along axis d) has weight Π f or (1 − f).
template <int D>
struct Cell {
  std::int32_t base;
  std::array<std::int32_t, D> up;
  std::array<double, D> frac;
};

/// A D-dimensional regular grid.
template <int D>
class StateGrid {
 public:
  static_assert(D >= 1 && D <= 8, "grids of 1 to 8 dimensions");
  /// Number of nodes in the multilinear stencil (2^D) and the barycentric one (D + 1).
  static constexpr int kCorners = 1 << D;
  static constexpr int kSimplex = D + 1;

  /// Throws std::invalid_argument naming the axis unless points >= 2 and min < max, both
  /// finite, and the total node count fits in 31 bits.
  explicit StateGrid(const std::array<GridAxis, D>& axes) : axes_(axes) {
    std::int64_t n = 1;
    for (int d = D - 1; d >= 0; --d) {
      const GridAxis& a = axes_[d];
      const std::string name = "StateGrid: axis " + std::to_string(d);
      if (a.points < 2) throw std::invalid_argument(name + " points must be >= 2");
      if (!(a.min < a.max) || !std::isfinite(a.min) || !std::isfinite(a.max)) {
        throw std::invalid_argument(name + " needs finite min < max");
      }
      stride_[d] = static_cast<std::int32_t>(n);
      n *= a.points;
      if (n > (std::int64_t{1} << 31) - 1) throw std::invalid_argument(name + ": too many nodes");
    }
    size_ = static_cast<std::int32_t>(n);
  }

  const std::array<GridAxis, D>& axes() const { return axes_; }
  const GridAxis& axis(int d) const { return axes_[d]; }
  std::int32_t size() const { return size_; }
  std::int32_t stride(int d) const { return stride_[d]; }

  /// The multi-index of node i (0 <= i < size()).
  std::array<int, D> multi_index(std::int32_t i) const {
    std::array<int, D> m;
    for (int d = 0; d < D; ++d) {
      m[d] = static_cast<int>(i / stride_[d]);
      i %= stride_[d];
    }
    return m;
  }
  /// The coordinates of node i.
  template <class Vec>
  Vec node(std::int32_t i) const {
    const auto m = multi_index(i);
    Vec x;
    for (int d = 0; d < D; ++d) x[d] = axes_[d].node(m[d]);
    return x;
  }

  /// A point's cell along each axis (lower node index) and fraction in [0, 1] within it, after
  /// clamping (bounded axes) or wrapping (periodic ones).
  template <class Vec>
  void locate(const Vec& x, std::array<int, D>& cell, std::array<double, D>& frac) const {
    for (int d = 0; d < D; ++d) {
      const GridAxis& a = axes_[d];
      double s = (x[d] - a.min) / a.spacing();
      if (a.periodic) {
        s -= a.points * std::floor(s / a.points);
        int c = static_cast<int>(s);
        if (c >= a.points) c = a.points - 1;  // s just below `points` rounded up
        cell[d] = c;
        frac[d] = std::clamp(s - c, 0.0, 1.0);
      } else {
        s = std::clamp(s, 0.0, static_cast<double>(a.points - 1));
        int c = std::min(static_cast<int>(s), a.points - 2);
        cell[d] = c;
        frac[d] = s - c;
      }
    }
  }

  /// The enclosing cell of a point (see Cell).
  template <class Vec>
  Cell<D> cell(const Vec& x) const {
    std::array<int, D> c;
    Cell<D> out;
    locate(x, c, out.frac);
    out.base = 0;
    for (int d = 0; d < D; ++d) {
      out.base += c[d] * stride_[d];
      out.up[d] = (upper_or_lower(d, c[d], true) - c[d]) * stride_[d];
    }
    return out;
  }

  /// The multilinear stencil of a point: 2^D corners, weights Π (f or 1 − f), summing to 1.
  template <class Vec>
  Stencil<kCorners> multilinear(const Vec& x) const {
    const Cell<D> cl = cell(x);
    Stencil<kCorners> st;
    for (int c = 0; c < kCorners; ++c) {
      std::int32_t idx = cl.base;
      double w = 1;
      for (int d = 0; d < D; ++d) {
        const bool up = (c >> (D - 1 - d)) & 1;
        if (up) idx += cl.up[d];
        w *= up ? cl.frac[d] : 1 - cl.frac[d];
      }
      st.index[c] = idx;
      st.weight[c] = w;
    }
    return st;
  }

  /// The barycentric stencil of a point: the Kuhn simplex containing it (axes sorted by
  /// decreasing fraction), D + 1 vertices, weights f_(k) − f_(k+1), summing to 1.
  template <class Vec>
  Stencil<kSimplex> barycentric(const Vec& x) const {
    std::array<int, D> cell;
    std::array<double, D> frac;
    locate(x, cell, frac);
    std::array<int, D> order;
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return frac[a] > frac[b]; });
    Stencil<kSimplex> st;
    std::array<bool, D> up{};
    double previous = 1;
    for (int k = 0; k <= D; ++k) {
      const double f = k < D ? frac[order[k]] : 0.0;
      std::int32_t idx = 0;
      for (int d = 0; d < D; ++d) idx += upper_or_lower(d, cell[d], up[d]) * stride_[d];
      st.index[k] = idx;
      st.weight[k] = previous - f;
      previous = f;
      if (k < D) up[order[k]] = true;
    }
    return st;
  }

  /// Interpolates node values J (size() of them) at x.
  template <class Vec, class Values>
  double interpolate(const Values& J, const Vec& x, Interpolation how) const {
    double v = 0;
    if (how == Interpolation::kMultilinear) {
      const auto st = multilinear(x);
      for (int k = 0; k < kCorners; ++k) v += st.weight[k] * J[st.index[k]];
    } else {
      const auto st = barycentric(x);
      for (int k = 0; k < kSimplex; ++k) v += st.weight[k] * J[st.index[k]];
    }
    return v;
  }

 private:
  int upper_or_lower(int d, int cell, bool up) const {
    if (!up) return cell;
    const int next = cell + 1;
    return (axes_[d].periodic && next == axes_[d].points) ? 0 : next;
  }

  std::array<GridAxis, D> axes_;
  std::array<std::int32_t, D> stride_{};
  std::int32_t size_ = 0;
};

}  // namespace gaitlab::control
