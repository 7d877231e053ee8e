// The passive gait's measures (passive_gait.h): Toddler's default robot walks from every start
// at about the thesis's frequency and step, deterministically and at any thread and rank count;
// a start survives its row for the ranks exactly.
#include "gaitlab/models/toddler/passive_gait.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "../../support/thread_group.h"

namespace gaitlab::models::walker3d {
namespace {

TEST(PassiveGait, ToddlerWalksFromEveryStartNearTheThesissGait) {
  PassiveGaitSpec s;
  s.duration = 12;
  s.window = 6;
  const PassiveGait g = measure_passive_gait(toddler(), s, 2);
  EXPECT_EQ(g.starts, 3);
  EXPECT_EQ(g.walked, 3);
  EXPECT_EQ(g.fell, 0);
  EXPECT_GT(g.frequency, 0.7);  // thesis 0.8 Hz; the uncalibrated robot ~1.0
  EXPECT_LT(g.frequency, 1.2);
  EXPECT_GT(g.step_length, 0.03);  // thesis 6.5 cm
  EXPECT_LT(g.step_length, 0.10);
  EXPECT_GT(g.section_roll_rate, 0.4);  // thesis x_d 1.0 rad/s
  // The average of the starts' own measures, at any thread count.
  const PassiveGait one = measure_passive_gait(toddler(), s, 1);
  EXPECT_EQ(one.frequency, g.frequency);
  EXPECT_EQ(one.step_length, g.step_length);
  double sum = 0;
  for (double roll : s.initial_rolls) sum += measure_passive_start(toddler(), s, roll).frequency;
  EXPECT_NEAR(sum / 3, g.frequency, 1e-12);
}

TEST(PassiveGait, TheStartsSplitBetweenRanksGiveTheSingleProcessGait) {
  PassiveGaitSpec s;
  s.duration = 6;
  s.window = 3;
  const PassiveGait alone = measure_passive_gait(toddler(), s, 1);
  const auto ranks = testing_support::run_on_ranks(
      2, [&](auto group) { return measure_passive_gait(toddler(), s, 1, group); });
  for (const PassiveGait& g : ranks) {
    EXPECT_EQ(g.starts, alone.starts);
    EXPECT_EQ(g.walked, alone.walked);
    EXPECT_EQ(g.frequency, alone.frequency);
    EXPECT_EQ(g.step_length, alone.step_length);
    EXPECT_EQ(g.section_roll_rate, alone.section_roll_rate);
  }
  const PassiveGait start{.starts = 1,
                          .walked = 1,
                          .fell = 0,
                          .frequency = 0.8125,
                          .step_length = 0.0651,
                          .section_roll_rate = 1.0 / 3};
  const PassiveGait back = passive_start_from_row(passive_start_to_row(start));
  EXPECT_EQ(back.walked, 1);
  EXPECT_EQ(back.frequency, start.frequency);
  EXPECT_EQ(back.step_length, start.step_length);
  EXPECT_EQ(back.section_roll_rate, start.section_roll_rate);
  EXPECT_THROW(passive_start_from_row(parallel::Row{1, 0, 0.8}), std::invalid_argument);
}

TEST(PassiveGait, AStartThatFallsIsCountedNotMeasured) {
  PassiveGaitSpec s;
  s.duration = 6;
  s.window = 3;
  s.initial_rolls = {toddler().tipping_roll() + 0.1};  // released beyond ψ
  const PassiveGait g = measure_passive_gait(toddler(), s);
  EXPECT_EQ(g.fell, 1);
  EXPECT_EQ(g.walked, 0);
  EXPECT_EQ(g.frequency, 0);
  s.window = 7;
  EXPECT_THROW(measure_passive_gait(toddler(), s), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::models::walker3d
