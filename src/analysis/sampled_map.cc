#include "gaitlab/analysis/sampled_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gaitlab::analysis {

SampledMap sampled_map(const std::vector<std::pair<double, double>>& pairs, double lo, double hi,
                       int bins) {
  if (!(lo < hi) || bins < 2) {
    throw std::invalid_argument("sampled_map: need lo < hi and at least 2 bins");
  }
  const auto n = static_cast<std::size_t>(bins);
  const double width = (hi - lo) / bins;
  SampledMap m;
  m.centres.resize(n);
  m.mean_step.assign(n, 0.0);
  m.samples.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) m.centres[i] = lo + (static_cast<double>(i) + 0.5) * width;
  for (const auto& [x, next] : pairs) {
    if (!(x >= lo && x <= hi) || !std::isfinite(next)) continue;
    const auto i = std::min(n - 1, static_cast<std::size_t>((x - lo) / width));
    m.mean_step[i] += next - x;
    ++m.samples[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    m.mean_step[i] =
        m.samples[i] > 0 ? m.mean_step[i] / m.samples[i] : std::numeric_limits<double>::quiet_NaN();
  }
  // Between neighbouring bins that hold samples (an empty bin between them is skipped).
  std::size_t last = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (m.samples[i] == 0) continue;
    if (last < n) {
      const double a = m.mean_step[last], b = m.mean_step[i];
      if ((a > 0) != (b > 0)) {
        m.fixed_points.push_back(
            {m.centres[last] + (m.centres[i] - m.centres[last]) * a / (a - b), a > 0});
      }
    }
    last = i;
  }
  return m;
}

}  // namespace gaitlab::analysis
