// fig4-6 (the compass gait) end to end through its experiment function with quick settings:
// the fixed point agrees with Goswami et al. 1996 and is a fixed point of the simulated map,
// the gait is stable at 3°, and the period-doubling slope is found by continuation.
#include "gaitlab/experiments/fig4_6.h"

#include <gtest/gtest.h>

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

TEST(Fig46, FixedPointEigenvaluesAndPeriodDoubling) {
  const io::Metrics m = testing_support::run_experiment_quick(
      &run_fig4_6, "fig4-6",
      "[basin]\npoints = 8\n[bifurcation]\npoints = 24\nbrute_force_points = 6\n"
      "transient_steps = 10\nrecorded_steps = 2\nmin_slope_deg = 3.0\nmax_slope_deg = 5.0\n",
      {"trajectory.csv", "limit_cycle.csv", "basin.csv", "continuation.csv",
       "continuation_period2.csv", "brute_force.csv", "fixed_point.csv"});
  for (const char* name : {"fixed_point_stance_angle", "fixed_point_stance_rate",
                           "fixed_point_swing_rate", "fixed_point_map_residual"}) {
    const auto* metric = m.find(name);
    ASSERT_NE(metric, nullptr) << name;
    EXPECT_EQ(metric->agrees(), std::optional<bool>(true)) << name << " = " << metric->value;
  }
  EXPECT_LT(m.find("spectral_radius")->value, 1);
  EXPECT_EQ(m.find("thesis_initial_condition_walks")->value, 1);
  // The flip: between 4.3° and 4.5° for these parameters (the multiplier is −0.90 at 4.3° and
  // −1.11 at 4.5°).
  const double flip = m.find("period_doubling_slope")->value;
  EXPECT_GT(flip, 4.3);
  EXPECT_LT(flip, 4.5);
}

TEST(Fig46, RejectsInvertedSlopeRange) {
  io::Metrics m;
  io::Config config = io::Config::from_string(
      "[bifurcation]\nmin_slope_deg = 5.0\nmax_slope_deg = 3.0\n", "test.toml", true);
  RunContext ctx{1, 1, true, nullptr, &m, &config};
  EXPECT_THROW(run_fig4_6(config, ctx), io::ConfigError);
}

}  // namespace
}  // namespace gaitlab::experiments
