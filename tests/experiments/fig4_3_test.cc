// fig4-3 (the rimless wheel's limit cycle) end to end through its experiment function, with
// quick settings: its numbers agree with the closed forms and its series are written.
#include "gaitlab/experiments/fig4_3.h"

#include <gtest/gtest.h>

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

using testing_support::expect_agrees;
using testing_support::run_experiment_quick;

TEST(Fig43, RollingLimitCycleAgreesWithClosedForms) {
  const auto m = run_experiment_quick(&run_fig4_3, "fig4-3", "[trajectory]\nduration = 3.0\n",
                                      {"trajectory.csv", "limit_cycle.csv", "impacts.csv"});
  expect_agrees(m, "rolling_fixed_point");
  expect_agrees(m, "rolling_multiplier");
  expect_agrees(m, "step_period");
  EXPECT_LT(m.find("stance_energy_drift")->value, 1e-8);
}

}  // namespace
}  // namespace gaitlab::experiments
