// The noisy trials of the stability analysis (stability_trials.h) as rows for the ranks: a
// trial survives the row exactly, a row of another shape is refused, and the trials run on 2 or
// 3 ranks (threads standing in for MPI ranks) are the trials of one process.
#include "gaitlab/models/toddler/stability_trials.h"

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "../../support/thread_group.h"
#include "gaitlab/models/toddler/params.h"

namespace gaitlab::models::walker3d {
namespace {

void expect_same(const TrialResult& a, const TrialResult& b) {
  EXPECT_EQ(a.fell, b.fell);
  EXPECT_EQ(a.footfalls, b.footfalls);
  EXPECT_EQ(a.distance, b.distance);
  ASSERT_EQ(a.crossings.size(), b.crossings.size());
  for (std::size_t k = 0; k < a.crossings.size(); ++k) EXPECT_EQ(a.crossings[k], b.crossings[k]);
  ASSERT_EQ(a.sensed.size(), b.sensed.size());
  for (std::size_t k = 0; k < a.sensed.size(); ++k) EXPECT_EQ(a.sensed[k], b.sensed[k]);
}

TEST(StabilityTrials, ATrialSurvivesItsRowExactly) {
  TrialResult t;
  t.fell = true;
  t.footfalls = 17;
  t.distance = 0.1 + 1e-17;
  for (int k = 0; k < 3; ++k) t.crossings.push_back(Eigen::VectorXd::LinSpaced(7, k, 1.0 / 3));
  // No sensed crossings: an empty list keeps its place.
  expect_same(trial_from_row(trial_to_row(t)), t);
  t.sensed = t.crossings;
  t.sensed[1][4] = -2.5e-300;
  expect_same(trial_from_row(trial_to_row(t)), t);
}

TEST(StabilityTrials, ARowOfAnotherShapeIsRefused) {
  TrialResult t;
  t.crossings.push_back(Eigen::VectorXd::Ones(7));
  const parallel::Row row = trial_to_row(t);
  parallel::Row shorter(row.begin(), row.end() - 1), longer = row;
  longer.push_back(0);
  EXPECT_THROW(trial_from_row(shorter), std::invalid_argument);
  EXPECT_THROW(trial_from_row(longer), std::invalid_argument);
  EXPECT_THROW(trial_from_row(parallel::Row{0, 0}), std::invalid_argument);
}

TEST(StabilityTrials, TrialsOnSeveralRanksAreTheTrialsOfOneProcess) {
  TrialSpec s;
  s.trials = 5;
  s.duration = 3;
  const EnvironmentOptions env;
  const ControllerFactory none = [] { return std::unique_ptr<Controller>(); };
  const auto alone = run_trials(passive_walker(), env, s, none, 7, 100, 2, "test");
  ASSERT_EQ(alone.size(), 5u);
  for (const int size : {2, 3}) {
    const auto ranks = testing_support::run_on_ranks(size, [&](testing_support::ThreadGroup g) {
      return run_trials(passive_walker(), env, s, none, 7, 100, 1, "test", g);
    });
    for (const auto& trials : ranks) {
      ASSERT_EQ(trials.size(), alone.size()) << size << " ranks";
      for (std::size_t i = 0; i < trials.size(); ++i) expect_same(trials[i], alone[i]);
    }
  }
}

}  // namespace
}  // namespace gaitlab::models::walker3d
