// toddler-calibrate end to end through the `gaitlab` program: a small fit lowers each stage's
// cost, writes a [walker] table that the walker reader accepts, and resumes from a stopped run to
// the uninterrupted result at another thread count.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/test_support.h"
#include "gaitlab/io/config.h"
#include "gaitlab/models/toddler/config.h"

namespace {
namespace fs = std::filesystem;
using gaitlab::testing_support::read_csv;
using gaitlab::testing_support::read_file;
using gaitlab::testing_support::run_command;
using gaitlab::testing_support::single_quoted;
using gaitlab::testing_support::TempDir;

constexpr const char* kConfig = R"(experiment = "toddler-calibrate"
seed = 2
[gait]
duration = 6.0
window = 3.0
initial_rolls = [0.1, 0.14]
[stage1]
evaluations = 14
checkpoint_every = 4
restarts = 1
[stage1.ranges]
frontal_radius = [0.33, 0.36]
[stage2]
evaluations = 9
checkpoint_every = 2
trials = 3
duration = 5.0
rest_duration = 6.0
profile_points = 2
[stage2.ranges]
servo_kd = [0.1, 0.8]
)";

gaitlab::testing_support::CommandResult run(const fs::path& config, const fs::path& out,
                                            const std::string& args) {
  return run_command(single_quoted(GAITLAB_BINARY) + " --quiet run " +
                     single_quoted(config.string()) + " --out " + single_quoted(out.string()) +
                     " " + args);
}

fs::path write(const TempDir& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir.path() / name;
  std::ofstream(p) << text;
  return p;
}

double metric(const fs::path& run, const std::string& key) {
  return nlohmann::json::parse(read_file(run / "metrics.json"))["metrics"][key]["value"];
}

// `text` with the first `from` in it replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

// kConfig stopped as if killed after `evaluations` (stage1.stop_after_evaluations).
std::string stopping_after(int evaluations, std::string text = kConfig) {
  return replaced(
      text, "checkpoint_every = 4\n",
      "checkpoint_every = 4\nstop_after_evaluations = " + std::to_string(evaluations) + "\n");
}

// One fit, checked as it runs whole, then stopped inside stage 2 (after 14 + 14 + 3
// evaluations) and resumed at another thread count: the resumed run replays stage 1, its
// restart and the start of stage 2 from their checkpoints and ends with the whole run's files,
// the profile's included. (One test, since each ctest test is its own process and the whole
// run is the costly part of both.)
TEST(ToddlerCalibrate, EachStageLowersItsCostAndAStoppedFitResumesToTheWholeRun) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const auto r = run(write(dir, "c.toml", kConfig), out, "--threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_LE(metric(out, "stage1_final_cost"), metric(out, "stage1_initial_cost"));
  EXPECT_EQ(metric(out, "stage1_evaluations"), 28);  // 14, and 14 of the restart
  EXPECT_LE(metric(out, "stage1_restart_1_cost"), metric(out, "stage1_initial_cost"));
  EXPECT_EQ(metric(out, "stage1_restart_1_cost"), metric(out, "stage1_final_cost"));
  EXPECT_LE(metric(out, "stage2_final_cost"), metric(out, "stage2_initial_cost"));
  EXPECT_EQ(metric(out, "stage2_evaluations"), 9);
  // The written table is a [walker] table of the fitted robot, accepted by the reader, and the
  // fitted robot keeps Toddler's 2.9 kg.
  auto table = gaitlab::io::Config::from_string(read_file(out / "calibrated_walker.toml"), "t");
  const auto p = gaitlab::models::walker3d::read_walker(table.table("walker"),
                                                        gaitlab::models::walker3d::toddler());
  EXPECT_NEAR(p.total_mass(), gaitlab::models::walker3d::toddler().total_mass(), 1e-5);
  EXPECT_NEAR(p.leg_mass, metric(out, "fitted_leg_mass"), 1e-5);
  EXPECT_NEAR(p.tipping_roll(), metric(out, "psi"), 1e-5);
  // Every loss stage 2 fits is in the table (written to 6 significant figures).
  using Params = gaitlab::models::walker3d::Params;
  const std::pair<const char*, double Params::*> losses[] = {
      {"servo_kd", &Params::servo_kd},
      {"rolling_friction", &Params::rolling_friction},
      {"hip_damping", &Params::hip_damping},
      {"sole_time_constant", &Params::sole_time_constant}};
  for (const auto& [name, field] : losses) {
    const double fitted = metric(out, std::string("fitted_") + name);
    EXPECT_NEAR(p.*field, fitted, 5e-6 * std::abs(fitted) + 1e-12) << name;
  }
  EXPECT_EQ(p.contact_condim, 6);  // stage 2 fits rolling friction, which acts with condim 6
  // The configured ranges hold the fit.
  EXPECT_GE(p.frontal_radius, 0.33);
  EXPECT_LE(p.frontal_radius, 0.36);
  EXPECT_GE(p.servo_kd, 0.1);
  EXPECT_LE(p.servo_kd, 0.8);

  // Stage 2's profile: each of the 4 losses at both ends of its range and at the fit. The fit's
  // rows are the fit, re-measured on the same trials: the same cost as the search's best, and
  // none cheaper than the search found unless the metrics say so.
  const auto profile = read_csv(out / "profile.csv").rows;
  ASSERT_EQ(profile.size(), 4u * 3u);
  const double ranges[4][2] = {{0.1, 0.8}, {0.0, 0.003}, {0.0, 0.1}, {0.002, 0.02}};
  int cheaper = 0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const auto& row = profile[i];
    const auto loss = static_cast<std::size_t>(row[0]);
    ASSERT_EQ(loss, i / 3);
    const bool fitted = row[2] == 1;
    EXPECT_EQ(fitted, i % 3 == 1) << "the fit lies between the range's ends, row " << i;
    if (fitted) {
      EXPECT_EQ(row[3], metric(out, "stage2_final_cost"));
    } else {
      EXPECT_DOUBLE_EQ(row[1], ranges[loss][i % 3 == 0 ? 0 : 1]);
    }
    cheaper += row[3] < metric(out, "stage2_final_cost") ? 1 : 0;
  }
  EXPECT_EQ(cheaper, metric(out, "stage2_profile_cheaper_points"));

  const fs::path resumed_out = dir.path() / "resumed";
  const auto stopped = run(write(dir, "stop.toml", stopping_after(31)), resumed_out, "--threads 2");
  EXPECT_EQ(stopped.exit_code, 1) << stopped.output;
  EXPECT_NE(stopped.output.find("--resume"), std::string::npos) << stopped.output;
  ASSERT_TRUE(fs::exists(resumed_out.string() + ".checkpoint/stage1.json"));
  ASSERT_TRUE(fs::exists(resumed_out.string() + ".checkpoint/stage1-restart1.json"));
  ASSERT_TRUE(fs::exists(resumed_out.string() + ".checkpoint/stage2.json"));
  const auto resumed = run(dir.path() / "c.toml", resumed_out, "--threads 1 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  // A completed fit leaves no checkpoints behind, resumed or not.
  EXPECT_FALSE(fs::exists(resumed_out.string() + ".checkpoint"));
  EXPECT_FALSE(fs::exists(out.string() + ".checkpoint"));
  for (const char* f : {"calibrated_walker.toml", "convergence.csv", "profile.csv"}) {
    EXPECT_EQ(read_file(resumed_out / f), read_file(out / f)) << f;
  }
  EXPECT_GT(metric(resumed_out, "stage1_replayed"), 0);
  EXPECT_GT(metric(resumed_out, "stage2_replayed"), 0);
}

// Stopped where stage 1's first simplex ends, the run stops there and says so, rather than
// running its restart and stage 2 to the end.
TEST(ToddlerCalibrate, AFitStoppedBetweenItsSearchesStopsThere) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const auto stopped = run(write(dir, "stop.toml", stopping_after(14)), out, "--threads 2");
  EXPECT_EQ(stopped.exit_code, 1) << stopped.output;
  EXPECT_NE(stopped.output.find("stopped after 14 evaluations"), std::string::npos)
      << stopped.output;
  EXPECT_TRUE(fs::exists(out.string() + ".checkpoint/stage1.json"));
  EXPECT_FALSE(fs::exists(out.string() + ".checkpoint/stage1-restart1.json"));
  EXPECT_FALSE(fs::exists(out / "metrics.json"));
}

// targets.feedback_falls_scale scales the feedback controller's failed share in stage 2's cost:
// one fit of one evaluation a stage, at two scales, measures the same robot, and the two costs
// differ by that term alone, ((failed share − allowance) / scale)².
TEST(ToddlerCalibrate, TheFeedbackFallsScaleScalesTheirTermOfTheCost) {
  std::string text = replaced(kConfig, "evaluations = 14", "evaluations = 1");
  text = replaced(text, "restarts = 1", "restarts = 0");
  text = replaced(text, "evaluations = 9", "evaluations = 1");
  text = replaced(text, "profile_points = 2", "profile_points = 0");
  // The gait and the trials shortened (the cost's other terms only need to be the same twice).
  text = replaced(text, "duration = 6.0\nwindow = 3.0\ninitial_rolls = [0.1, 0.14]",
                  "duration = 5.0\nwindow = 2.5\ninitial_rolls = [0.12]");
  text =
      replaced(text, "duration = 5.0\nrest_duration = 6.0", "duration = 3.0\nrest_duration = 5.5");
  const double scales[] = {0.05, 0.5};
  double cost[2], share[2];
  for (int k = 0; k < 2; ++k) {
    TempDir dir;
    const fs::path out = dir.path() / "run";
    const std::string config =
        text + "[targets]\nfeedback_falls_scale = " + std::to_string(scales[k]) + "\n";
    const auto r = run(write(dir, "c.toml", config), out, "--threads 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    cost[k] = metric(out, "stage2_final_cost");
    share[k] = metric(out, "feedback_trials_failed") / 3;  // of stage2.trials
  }
  EXPECT_EQ(share[0], share[1]);
  const double allowed = 0.05;  // targets.feedback_falls
  ASSERT_GT(share[0], allowed) << "no failed trial beyond the allowance: the scale has no term";
  const auto term = [&](double scale) { return std::pow((share[0] - allowed) / scale, 2); };
  EXPECT_NEAR(cost[0] - cost[1], term(scales[0]) - term(scales[1]), 1e-9 * cost[0]);
}

// A range must hold the start robot's value and be valid robots at its ends: the run refuses
// others, naming the key, and writes nothing.
TEST(ToddlerCalibrate, ARangeThatCannotHoldTheRobotIsRefusedByName) {
  struct Case {
    const char* range;  // replacing kConfig's frontal_radius range
    const char* key;    // the range's end named, with its value
    const char* need;
  };
  const Case cases[] = {
      {"frontal_radius = [0.36, 0.33]", "frontal_radius[0]' = 0.36", "need at most the start"},
      {"frontal_radius = [0.1, 0.2]", "frontal_radius[1]' = 0.2", "need at least the start"},
      {"frontal_radius = [0.01, 0.45]", "frontal_radius[0]' = 0.01", "need a valid robot"},
      {"frontal_radius = [0.33, 0.36]\nleg_mass = [0.5, 1.5]",
       "leg_mass[1]' = 1.5, 'walker.leg_mass'", "need a valid robot"}};
  for (const auto& [range, key, need] : cases) {
    TempDir dir;
    const std::string text = replaced(kConfig, "frontal_radius = [0.33, 0.36]", range);
    const fs::path out = dir.path() / "run";
    const auto r = run(write(dir, "c.toml", text), out, "--threads 1");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(std::string("'stage1.ranges.") + key), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(need), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

// One profile point cannot span a range: the run refuses it, naming the key, and writes nothing.
TEST(ToddlerCalibrate, OneProfilePointIsRefusedByName) {
  TempDir dir;
  const std::string text = replaced(kConfig, "profile_points = 2", "profile_points = 1");
  const fs::path out = dir.path() / "run";
  const auto r = run(write(dir, "c.toml", text), out, "--threads 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("stage2.profile_points"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 (no profile) or 2 to 100"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
