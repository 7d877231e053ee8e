#pragma once
/// Fixed points of return maps by Newton's method on r(x) − x, with the map's Jacobian (by
/// central finite differences, or exact when the map provides one) and its eigenvalues: the
/// Floquet multipliers of the periodic orbit (thesis 3.4; Goswami et al. 1996 for walkers).
#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "gaitlab/analysis/return_map.h"

namespace gaitlab::analysis {

/// Eigenvalues of a real square matrix, sorted by decreasing modulus (ties: by real part).
Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXd& a);

/// Settings of the Newton iteration.
struct FixedPointOptions {
  double tolerance = 1e-10;  // converged when max|r(x) − x| <= tolerance
  int max_iterations = 50;
  // Central-difference step, relative_step · max(1, |x_j|): with a map accurate to δ the
  // Jacobian error is ~ δ/h + h²|r'''|, so 1e-4 suits maps simulated to ~1e-10.
  double relative_step = 1e-4;
  int max_halvings = 20;  // backtracking of a Newton step that does not reduce |F|
};

/// A fixed point x* = r(x*) with its Jacobian, eigenvalues and period. When `converged` is
/// false, `x` is the best point found and `message` says why the iteration stopped.
template <int K>
struct FixedPoint {
  using Vector = Eigen::Matrix<double, K, 1>;
  using Matrix = Eigen::Matrix<double, K, K>;
  bool converged = false;
  Vector x = Vector::Zero();
  Matrix jacobian = Matrix::Zero();  // dr/dx at x
  Eigen::VectorXcd eigenvalues;      // of the Jacobian, by decreasing modulus
  double period = 0;                 // return time at x [time]
  double residual = 0;               // max|r(x) − x|
  int iterations = 0;
  int map_evaluations = 0;
  std::string message;

  /// Largest eigenvalue modulus (the spectral radius).
  double spectral_radius() const { return eigenvalues.size() ? std::abs(eigenvalues[0]) : 0.0; }
  /// Locally exponentially stable: every multiplier strictly inside the unit circle.
  bool stable() const { return converged && spectral_radius() < 1; }
};

/// A map that also provides its exact Jacobian: map.jacobian(c) -> K × K matrix.
template <class Map>
concept HasExactJacobian = ReturnMapLike<Map> &&
    requires(const Map& m, const typename Map::Coords& c) {
  {
    m.jacobian(c)
    } -> std::convertible_to<
        Eigen::Matrix<double, Map::Coords::RowsAtCompileTime, Map::Coords::RowsAtCompileTime>>;
};

/// The Jacobian of map at c: exact if the map has one, else central differences with steps
/// relative_step · max(1, |c_j|). Returns nullopt if the map fails to return at a probe point.
/// `evaluations` (if given) is incremented by the number of map calls.
template <ReturnMapLike Map>
std::optional<Eigen::Matrix<double, Map::Coords::RowsAtCompileTime, Map::Coords::RowsAtCompileTime>>
jacobian(const Map& map, const typename Map::Coords& c, double relative_step = 1e-4,
         int* evaluations = nullptr) {
  constexpr int K = Map::Coords::RowsAtCompileTime;
  using Matrix = Eigen::Matrix<double, K, K>;
  if constexpr (HasExactJacobian<Map>) {
    return Matrix(map.jacobian(c));
  } else {
    Matrix j;
    for (int col = 0; col < K; ++col) {
      const double h = relative_step * std::max(1.0, std::abs(c[col]));
      typename Map::Coords plus = c, minus = c;
      plus[col] += h;
      minus[col] -= h;
      const auto rp = map(plus);
      const auto rm = map(minus);
      if (evaluations) *evaluations += 2;
      if (!rp.returned || !rm.returned) return std::nullopt;
      j.col(col) = (rp.next - rm.next) / (plus[col] - minus[col]);
    }
    return j;
  }
}

/// Newton's method on F(x) = r(x) − x from `guess`, with backtracking; on convergence the
/// Jacobian, its eigenvalues and the period are evaluated at the fixed point.
template <ReturnMapLike Map>
FixedPoint<Map::Coords::RowsAtCompileTime> find_fixed_point(const Map& map,
                                                            const typename Map::Coords& guess,
                                                            const FixedPointOptions& opt = {}) {
  constexpr int K = Map::Coords::RowsAtCompileTime;
  using Vector = Eigen::Matrix<double, K, 1>;
  using Matrix = Eigen::Matrix<double, K, K>;
  FixedPoint<K> fp;
  Vector x = guess;
  auto r = map(x);
  ++fp.map_evaluations;
  if (!r.returned) {
    fp.x = x;
    fp.message = "the map does not return from the initial guess (" +
                 std::string(sim::to_string(r.status)) + ")";
    return fp;
  }
  Vector F = r.next - x;
  double norm = F.cwiseAbs().maxCoeff();
  for (fp.iterations = 0; fp.iterations < opt.max_iterations && norm > opt.tolerance;
       ++fp.iterations) {
    const auto j = jacobian(map, x, opt.relative_step, &fp.map_evaluations);
    if (!j) {
      fp.message = "the map does not return near x while forming the Jacobian";
      break;
    }
    const Matrix jf = *j - Matrix::Identity();
    const Vector step = -jf.fullPivLu().solve(F);
    if (!step.allFinite()) {
      fp.message = "singular Jacobian of r(x) − x (a multiplier equal to 1)";
      break;
    }
    double lambda = 1;
    bool improved = false;
    for (int k = 0; k <= opt.max_halvings; ++k, lambda /= 2) {
      const Vector trial = x + lambda * step;
      const auto rt = map(trial);
      ++fp.map_evaluations;
      if (!rt.returned) continue;
      const Vector Ft = rt.next - trial;
      const double nt = Ft.cwiseAbs().maxCoeff();
      if (nt < norm) {
        x = trial;
        r = rt;
        F = Ft;
        norm = nt;
        improved = true;
        break;
      }
    }
    if (!improved) {
      fp.message = "no Newton step reduced |r(x) − x| (at the limit of the map's accuracy?)";
      break;
    }
  }
  fp.x = x;
  fp.residual = norm;
  fp.period = r.period;
  fp.converged = norm <= opt.tolerance;
  if (!fp.converged && fp.message.empty()) fp.message = "iteration limit reached";
  if (const auto j = jacobian(map, x, opt.relative_step, &fp.map_evaluations)) {
    fp.jacobian = *j;
    fp.eigenvalues = sorted_eigenvalues(Eigen::MatrixXd(*j));
  }
  return fp;
}

}  // namespace gaitlab::analysis
