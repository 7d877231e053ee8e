// Value iteration on the compass gait's step-to-step map: it converges; values lie between 0
// and the cost of falling; a node whose every action falls or leaves the grid is worth
// exactly fall_cost; the greedy look-ahead policy keeps walking from a perturbation that the
// clock alone, unstable, falls from; the table split between ranks gives the same values; bad
// options are rejected by name.
#include "gaitlab/models/compass_gait/step_value_iteration.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "../../support/thread_group.h"
#include "actuated_support.h"

namespace gaitlab::models {
namespace {

sim::SimulationOptions options() { return testing::step_options(1e-8); }

OscillatorSwingController::Params clock() { return testing::clock_params(); }
CompassGait level() { return testing::robot_at(0); }

int steps_walked(const StepPolicy& policy, Eigen::Vector4d c, int n) {
  OscillatorSwingController ctl(level(), clock(), policy);
  const auto map =
      analysis::actuated_map(ActuatedCompassGait(level(), std::move(ctl), {}), options());
  for (int k = 0; k < n; ++k) {
    const auto r = map(c);
    if (!r.returned) return k;
    c = r.next;
  }
  return n;
}

TEST(StepValueIteration, ConvergesAndKeepsTheUnstableGaitWalking) {
  const auto d = design_step_lqr(level(), clock(), {}, options(), Eigen::Vector3d(-0.16, 0.7, 0.44),
                                 Eigen::Matrix3d::Identity(), 1.0);
  ASSERT_TRUE(d.found);
  StepValueIterationOptions o;
  o.points = 7;
  o.threads = 2;
  const auto vi = solve_step_value_iteration(level(), clock(), {}, options(), d.gait, o);
  EXPECT_TRUE(vi.converged);
  EXPECT_EQ(vi.successors, 7 * 7 * 7 * static_cast<long long>(o.actions.size()));
  EXPECT_GT(vi.terminal, 0);
  for (double j : vi.value) {
    EXPECT_GE(j, 0);
    EXPECT_LE(j, o.fall_cost + 1e-9);
  }
  // The nodes worth exactly fall_cost are those where every action ends the walk at once.
  EXPECT_NEAR(*std::max_element(vi.value.begin(), vi.value.end()), o.fall_cost, 1e-9);

  const Eigen::Vector4d pushed(d.gait[0], d.gait[1] + 0.03, d.gait[2], 0);
  EXPECT_LT(steps_walked({}, pushed, 100), 100) << "the clock alone falls";
  EXPECT_EQ(steps_walked(vi.policy(), pushed, 100), 100);
}

TEST(StepValueIteration, TheTableSplitBetweenRanksGivesTheSingleProcessResult) {
  const Eigen::Vector3d gait(-0.16, 0.7, 0.44);
  StepValueIterationOptions o;
  o.points = 5;
  const auto alone = solve_step_value_iteration(level(), clock(), {}, options(), gait, o);
  for (const int size : {2, 3}) {
    const auto ranks = gaitlab::testing_support::run_on_ranks(size, [&](auto group) {
      return solve_step_value_iteration(level(), clock(), {}, options(), gait, o, group);
    });
    for (const auto& vi : ranks) {
      EXPECT_EQ(vi.value, alone.value) << size << " ranks";
      EXPECT_EQ(vi.greedy, alone.greedy);
      EXPECT_EQ(vi.sweeps, alone.sweeps);
      EXPECT_EQ(vi.terminal, alone.terminal);
    }
  }
}

TEST(StepValueIteration, RejectsBadOptions) {
  StepValueIterationOptions o;
  o.discount = 1;
  try {
    solve_step_value_iteration(level(), clock(), {}, options(), Eigen::Vector3d(-0.16, 0.7, 0.44),
                               o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("discount"), std::string::npos);
  }
  o = {};
  o.actions.clear();
  EXPECT_THROW(solve_step_value_iteration(level(), clock(), {}, options(),
                                          Eigen::Vector3d(-0.16, 0.7, 0.44), o),
               std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::models
