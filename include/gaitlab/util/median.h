#pragma once
/// The median and the quantiles of a sample.
#include <algorithm>
#include <limits>
#include <vector>

namespace gaitlab {

/// The median of v (the mean of the two middle values for an even count); NaN when empty.
/// Infinite entries count as values (a seed that never converged counts as the largest).
inline double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/// The q-quantile of v, q in [0, 1], interpolating linearly between order statistics; NaN when
/// empty. Infinite entries count as the largest values: a quantile that falls on an order
/// statistic is that value, and one between a finite value and infinity is infinity.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(at);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  const double fraction = at - static_cast<double>(lo);
  if (fraction == 0 || v[lo] == v[hi]) return v[lo];
  return v[lo] + fraction * (v[hi] - v[lo]);
}

}  // namespace gaitlab
