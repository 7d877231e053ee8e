#pragma once
/// Natural-parameter continuation of a fixed point of a family of return maps r_p(x) in one
/// parameter p (thesis 4.2, Fig. 4-6's period-doubling route): each point is found by
/// Newton's method (fixed_point.h) from a secant prediction through the two points before it.
#include <cstddef>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/analysis/return_map.h"

namespace gaitlab::analysis {

/// One point of a branch: the parameter, the fixed point x* = r_p(x*), its return time, its
/// spectral radius, its most negative real multiplier (−1 marks a period-doubling flip) and
/// its stability. `converged` is false where the continuation did not reach.
template <int K>
struct BranchPoint {
  double parameter = 0;
  bool converged = false;
  Eigen::Matrix<double, K, 1> x = Eigen::Matrix<double, K, 1>::Zero();
  double period = 0;
  double spectral_radius = 0;
  double most_negative_real = 0;  // the most negative real eigenvalue (0 if none is < 0)
  bool stable = false;
};

/// The most negative of the real eigenvalues in `e` (|imaginary part| < 1e-9), or 0 if none
/// is negative.
double most_negative_real_eigenvalue(const Eigen::VectorXcd& e);

/// Continues the fixed point of `map_at(p)` (a callable returning a return map for parameter
/// p) over `parameters` (monotone), from index `start`, where x0 is a good guess, outward in
/// both directions with a secant predictor; each direction stops at its first failure to
/// converge to `tolerance`.
template <class MapAt, int K>
requires ReturnMapLike<std::invoke_result_t<const MapAt&, double>> std::vector<BranchPoint<K>>
continue_fixed_point(const MapAt& map_at, const std::vector<double>& parameters, int start,
                     const Eigen::Matrix<double, K, 1>& x0, double tolerance) {
  using Vector = Eigen::Matrix<double, K, 1>;
  const int n = static_cast<int>(parameters.size());
  std::vector<BranchPoint<K>> out(parameters.size());
  for (int k = 0; k < n; ++k)
    out[static_cast<std::size_t>(k)].parameter = parameters[static_cast<std::size_t>(k)];
  for (int dir : {+1, -1}) {
    Vector prev = x0, prev2 = x0;
    int solved = 0;
    for (int k = dir > 0 ? start : start - 1; k >= 0 && k < n; k += dir) {
      if (dir < 0 && solved == 0 && out[static_cast<std::size_t>(start)].converged) {
        prev = prev2 = out[static_cast<std::size_t>(start)].x;
      }
      const auto map = map_at(parameters[static_cast<std::size_t>(k)]);
      const Vector predict = solved >= 2 ? Vector(2 * prev - prev2) : prev;
      const auto f = find_fixed_point(map, predict, {.tolerance = tolerance});
      if (!f.converged) break;
      auto& o = out[static_cast<std::size_t>(k)];
      o.converged = true;
      o.x = f.x;
      o.period = f.period;
      o.spectral_radius = f.spectral_radius();
      o.most_negative_real = most_negative_real_eigenvalue(f.eigenvalues);
      o.stable = f.stable();
      prev2 = prev;
      prev = f.x;
      ++solved;
    }
  }
  return out;
}

}  // namespace gaitlab::analysis
