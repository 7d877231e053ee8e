// fig4-4 (the rimless wheel's maps, basins and bifurcation) end to end through its experiment
// function, with quick settings: its numbers agree with the closed forms and its series are
// written.
#include "gaitlab/experiments/fig4_4.h"

#include <gtest/gtest.h>

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

using testing_support::expect_agrees;
using testing_support::run_experiment_quick;

TEST(Fig44, MapsFixedPointsBasinsAndBifurcation) {
  const auto m = run_experiment_quick(
      &run_fig4_4, "fig4-4",
      "[basin]\npoints = 101\nplane_points = 20\n[return_map]\nsimulated_points = 21\n"
      "[bifurcation]\npoints = 41\nsimulated_points = 3\n",
      {"return_map.csv", "simulated_map.csv", "basin.csv", "bifurcation.csv", "basin_plane.csv",
       "fixed_points.csv"});
  expect_agrees(m, "rolling_fixed_point_simulated_map");
  expect_agrees(m, "rolling_fixed_point_analytic_map");
  expect_agrees(m, "simulated_vs_analytic_max_gap");
  expect_agrees(m, "basin_agreement");
  expect_agrees(m, "rolling_onset_slope");
  EXPECT_LT(m.find("max_two_step_contraction_measure")->value, 0);
  const double rolling = m.find("basin_rolling_fraction")->value;
  EXPECT_GT(rolling, 0.3);
  EXPECT_LT(rolling, 0.7);
}

TEST(Fig44, RejectsOutOfRangeSlope) {
  EXPECT_THROW(run_experiment_quick(&run_fig4_4, "fig4-4-bad", "[model]\nslope = 2.0\n", {}),
               io::ConfigError);
}

}  // namespace
}  // namespace gaitlab::experiments
