#pragma once
/// The median of a sample.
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

}  // namespace gaitlab
