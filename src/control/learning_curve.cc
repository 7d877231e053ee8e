#include "gaitlab/control/learning_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gaitlab::control {

void LevelOffRule::validate() const {
  if (window < 1) {
    throw std::invalid_argument("LevelOffRule: window = " + std::to_string(window) +
                                " out of range [1, inf) steps");
  }
  if (!(final_fraction > 0 && final_fraction <= 1)) {
    throw std::invalid_argument("LevelOffRule: final_fraction = " + std::to_string(final_fraction) +
                                " out of range (0, 1]");
  }
  if (!(tolerance >= 0) || !std::isfinite(tolerance)) {
    throw std::invalid_argument("LevelOffRule: tolerance = " + std::to_string(tolerance) +
                                " out of range [0, inf)");
  }
}

LevelOff level_off(std::span<const double> cost, const LevelOffRule& rule) {
  rule.validate();
  LevelOff out;
  const std::size_t n = cost.size();
  const auto window = static_cast<std::size_t>(rule.window);
  const auto final_count = static_cast<std::size_t>(
      std::max(1.0, std::ceil(rule.final_fraction * static_cast<double>(n))));
  if (n < window || n < final_count) return out;
  double level = 0;
  for (std::size_t i = n - final_count; i < n; ++i) level += cost[i];
  out.final_level = level / static_cast<double>(final_count);
  const double band = (1 + rule.tolerance) * out.final_level;
  // The trailing moving average, and the first full window whose average is in the band.
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += cost[i];
    if (i >= window) sum -= cost[i - window];
    if (i + 1 >= window && sum / static_cast<double>(window) <= band) {
      out.step = static_cast<int>(i + 1);
      break;
    }
  }
  return out;
}

}  // namespace gaitlab::control
