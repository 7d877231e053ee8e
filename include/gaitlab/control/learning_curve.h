#pragma once
/// When a learning curve levels off: the rule by which issue 13 times learning as the thesis
/// timed it on the robot (5.6: "converges ... within 20 minutes"; Fig. 5-4 plots the average
/// error per step). The curve is the per-step cost; its moving average over `window` steps is
/// compared with the final level, the mean cost of the last `final_fraction` of the steps. The
/// curve has levelled off at the first step where the moving average comes within `tolerance` ×
/// the final level above it (a curve below its final level has levelled off). The first entry,
/// not the last: a noisy curve's average leaves a 10% band now and then long after learning
/// has slowed (measured on fig5-4's curves, the last exit falls within 50 steps of the end).
#include <cstddef>
#include <span>

namespace gaitlab::control {

/// The rule's settings. Invariants (LevelOffRule::validate): window >= 1, 0 < final_fraction
/// <= 1, tolerance >= 0.
struct LevelOffRule {
  int window = 50;              // steps of the trailing moving average
  double final_fraction = 0.2;  // the last share of the steps whose mean is the final level
  double tolerance = 0.1;       // "within 10% of its final level"

  /// Throws std::invalid_argument naming the field and its range.
  void validate() const;
};

/// Where a curve levels off: `step` is the count of steps learned (1-based: the moving average
/// ending at cost[step − 1] is the first within the band), or −1 when the curve is shorter than
/// the window or the final share, or its average never enters the band.
struct LevelOff {
  int step = -1;
  double final_level = 0;  // mean of the final share
};

/// Applies `rule` to `cost` (one value per learning step).
LevelOff level_off(std::span<const double> cost, const LevelOffRule& rule);

}  // namespace gaitlab::control
