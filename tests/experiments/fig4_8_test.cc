// fig4-8 and frontal-plane end to end at quick settings: their series are written and their
// numbers agree with the references they carry.
#include <gtest/gtest.h>

#include "gaitlab/experiments/fig4_8.h"
#include "gaitlab/experiments/frontal_plane.h"

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

using testing_support::run_experiment_quick;

TEST(Fig48, WalksFromRestToAStableGaitAndReportsTheThesisNumbersBeside) {
  const auto m =
      run_experiment_quick(&run_fig4_8, "fig4-8", "[gait]\nsteps = 20\n[rs_sweep]\npoints = 3\n",
                           {"trajectory.csv", "steps.csv", "rs_sweep.csv"});
  const auto* len = m.find("step_length");
  const auto* speed = m.find("forward_speed");
  const auto* radius = m.find("largest_multiplier");
  ASSERT_NE(len, nullptr);
  ASSERT_NE(speed, nullptr);
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(len->thesis, std::optional<double>(6.50));
  EXPECT_EQ(speed->thesis, std::optional<double>(22.38));
  EXPECT_GT(len->value, 1.0);  // cm: a real step forward
  EXPECT_LT(radius->value, 1.0);
  EXPECT_LT(m.find("fixed_point_residual")->value, 1e-9);
}

TEST(FrontalPlaneExperiment, SimulatedImpactLossAgreesWithTheClosedForm) {
  const auto m = run_experiment_quick(&run_frontal_plane, "frontal-plane",
                                      "[rf_sweep]\npoints = 4\n[trajectory]\nduration = 1.0\n",
                                      {"rf_sweep.csv", "trajectory.csv", "impacts.csv"});
  const auto* loss = m.find("energy_loss_fraction_per_impact");
  ASSERT_NE(loss, nullptr);
  EXPECT_EQ(loss->agrees(), std::optional<bool>(true));
  const auto* rf = m.find("rf_for_target_frequency");
  ASSERT_NE(rf, nullptr);
  EXPECT_GT(rf->value, 0.3);
  EXPECT_LT(rf->value, 2.0);
}

}  // namespace
}  // namespace gaitlab::experiments
