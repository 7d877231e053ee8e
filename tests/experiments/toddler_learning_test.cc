// fig5-4 end to end on its own TOML (quick settings): on the MuJoCo Toddler the learner turns
// the blank slate's standing fixed point into walking, every figure's series and a loadable
// learned policy are written, and an interrupted run resumed from its checkpoints ends exactly
// where the uninterrupted one does. toddler-adaptation's quick form walks through a slope change.
#include "gaitlab/experiments/fig5_4.h"
#include "gaitlab/experiments/toddler_adaptation.h"
#include "gaitlab/models/toddler/policy.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

namespace fs = std::filesystem;
using models::walker3d::ToddlerPolicyController;
using models::walker3d::ToddlerPolicyFile;
using testing_support::read_file;

/// The experiment's TOML at quick settings with some [quick] keys set (quick_toml_text).
io::Config quick_config(const char* file,
                        const std::vector<std::pair<std::string, std::string>>& keys = {}) {
  const std::string text = testing_support::quick_toml_text(file, keys);
  io::Config c = io::Config::from_string(text, file, /*quick=*/true);
  c.string("experiment", "");
  c.integer("seed", 1);
  return c;
}

/// One fig5-4 run into `dir` (kept), with its metrics.
io::Metrics run_into(const fs::path& dir, io::Config& config, bool resume = false) {
  io::Metrics metrics;
  io::RunWriter writer(dir);
  RunContext ctx{1, 2, true, &writer, &metrics, &config};
  ctx.resume = resume;
  run_fig5_4(config, ctx);
  config.finish();
  writer.commit();
  return metrics;
}

TEST(Fig54, LearningLowersTheErrorAndWritesEveryFigure) {
  testing_support::TempDir tmp;
  io::Config config = quick_config("fig5-4.toml");
  const auto m = run_into(tmp.path() / "run", config);
  const fs::path dir = tmp.path() / "run";
  for (const char* f : {"learning_curve.csv", "steps_to_converge.csv", "evaluations.csv",
                        "roll_from_standing.csv", "policy.csv", "return_map_before.csv",
                        "return_map_after.csv", "learned_policy.json", "learned_value.json"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  // x_d from the passive gait down 0.03 rad: a walking gait, not standing.
  ASSERT_NE(m.find("desired_rate"), nullptr);
  EXPECT_GT(m.find("desired_rate")->value, 0.3);
  // Before learning (w = 0, the passive robot on flat ground) every crossing is slower than
  // the one before: the return map's only fixed point is standing still. After the quick
  // run's 60 steps the policy walks, with its fixed point at least halfway to x_d.
  const auto before = read_file(dir / "return_map_before.csv");
  std::istringstream in(before);
  std::string line;
  std::getline(in, line);
  int pairs = 0;
  while (std::getline(in, line)) {
    double trial, x, next;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &trial, &x, &next), 3);
    EXPECT_LT(next, x);
    ++pairs;
  }
  EXPECT_GT(pairs, 5);
  ASSERT_NE(m.find("fixed_point_after"), nullptr);
  EXPECT_GT(m.find("fixed_point_after")->value, 0.5 * m.find("desired_rate")->value);
  // The learned policy file loads back with the same weights.
  const auto policy = ToddlerPolicyFile::load((dir / "learned_policy.json").string());
  EXPECT_EQ(policy.w.size(), 35u);
  double norm = 0;
  for (double w : policy.w) norm += w * w;
  EXPECT_GT(norm, 0.0);
}

/// A one-seed learning run of a few trials with checkpoints every 0.05 s, for the resume tests
/// (the last entry is learner.desired_rate).
std::vector<std::pair<std::string, std::string>> small_learning_run() {
  return {{"run.seeds", "1"},
          {"run.figure_steps", "25"},
          {"run.check_every", "100"},
          {"run.map_trials", "1"},
          {"run.table_trials", "0"},
          {"run.standing_time", "1.0"},
          {"run.checkpoint_interval", "0.05"},
          {"learner.measure_desired", "false"},
          {"learner.desired_rate", "0.8"}};
}

TEST(Fig54, ResumedFromCheckpointsEqualsUninterrupted) {
  testing_support::TempDir tmp;
  auto small = small_learning_run();
  io::Config straight = quick_config("fig5-4.toml", small);
  run_into(tmp.path() / "straight", straight);

  auto interrupt = small;
  interrupt.emplace_back("run.interrupt_after_trials", "2");
  io::Config interrupted = quick_config("fig5-4.toml", interrupt);
  EXPECT_THROW(run_into(tmp.path() / "resumed", interrupted), std::runtime_error);
  EXPECT_FALSE(fs::exists(tmp.path() / "resumed" / "learning_curve.csv"));
  EXPECT_TRUE(fs::exists(tmp.path() / "resumed.checkpoints" / "seed-0.json"));
  io::Config resumed = quick_config("fig5-4.toml", small);
  run_into(tmp.path() / "resumed", resumed, /*resume=*/true);

  for (const char* f : {"learning_curve.csv", "learned_policy.json", "learned_value.json"}) {
    EXPECT_EQ(read_file(tmp.path() / "straight" / f), read_file(tmp.path() / "resumed" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "resumed.checkpoints"));  // removed when complete
}

// Column `name` of the first data row of a CSV file.
double first_row_value(const fs::path& file, const std::string& name) {
  std::istringstream in(read_file(file));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::istringstream hs(header), rs(row);
  std::string h, v;
  while (std::getline(hs, h, ',') && std::getline(rs, v, ',')) {
    if (h == name) return std::stod(v);
  }
  ADD_FAILURE() << "no column " << name << " in " << file;
  return 0;
}

TEST(Fig54, RobotTimeIsSimulatedLearningAndPlacingPlusPickUpsPlusEvaluationWalks) {
  testing_support::TempDir tmp;
  // No evaluation runs in 60 steps (check_every 100): the robot time is the simulated time of
  // the trials and of the placing before each, and pickup_time for every fall.
  auto small = small_learning_run();
  small.emplace_back("placing.pickup_time", "7.0");
  io::Config config = quick_config("fig5-4.toml", small);
  run_into(tmp.path() / "run", config);
  const fs::path steps = tmp.path() / "run" / "steps_to_converge.csv";
  const double trials = first_row_value(steps, "trials");
  const double simulated = first_row_value(steps, "simulated_s");
  const double placing = first_row_value(steps, "placing_s");
  const double falls = first_row_value(steps, "falls") + first_row_value(steps, "placing_falls");
  ASSERT_GT(trials, 1);
  // Placing runs in simulated time, a part of the trials' time: at least a crossing per trial.
  EXPECT_GT(placing, 0.5 * (trials - 1));
  EXPECT_LT(placing, simulated);
  EXPECT_NEAR(first_row_value(steps, "robot_s"), simulated + 7.0 * falls, 1e-9);
  EXPECT_EQ(first_row_value(steps, "evaluation_s"), 0.0);
  // With evaluations every 10 steps, each adds its placing from standing (issue 13 item 4: no
  // teleport onto the section) and the length of its walk (up to 12 s).
  auto checked = small;
  checked.emplace_back("run.check_every", "10");
  io::Config with_checks = quick_config("fig5-4.toml", checked);
  run_into(tmp.path() / "checked", with_checks);
  const fs::path steps2 = tmp.path() / "checked" / "steps_to_converge.csv";
  const double extra =
      first_row_value(steps2, "robot_s") - first_row_value(steps2, "simulated_s") -
      7.0 * (first_row_value(steps2, "falls") + first_row_value(steps2, "placing_falls"));
  const double evaluating = first_row_value(steps2, "evaluation_s");
  const double placing2 = first_row_value(steps2, "evaluation_placing_s");
  EXPECT_NEAR(extra, evaluating, 1e-9);
  EXPECT_GT(placing2, 1.0);  // the robot was walked to each push, from standing
  EXPECT_GT(evaluating - placing2, 1.0);
  EXPECT_LE(evaluating - placing2, 6 * 12.0 + 1e-9);  // at most 6 evaluations of one 12 s push
}

TEST(Fig54, TheDisturbanceActsWhileItLearns) {
  testing_support::TempDir tmp;
  auto calm = small_learning_run();
  calm.emplace_back("run.learning_disturbance", "0.0");
  io::Config a = quick_config("fig5-4.toml", calm);
  io::Config b = quick_config("fig5-4.toml", small_learning_run());  // the committed 0.01 N m
  run_into(tmp.path() / "calm", a);
  run_into(tmp.path() / "disturbed", b);
  EXPECT_NE(read_file(tmp.path() / "calm" / "learning_curve.csv"),
            read_file(tmp.path() / "disturbed" / "learning_curve.csv"));
}

// A checkpoint that is truncated, of another format, or written under other settings is refused
// with an error naming the file, never resumed into a wrong result.
TEST(Fig54, AHostileCheckpointIsRefusedNamingItsFile) {
  testing_support::TempDir tmp;
  auto small = small_learning_run();
  auto interrupt = small;
  interrupt.emplace_back("run.interrupt_after_trials", "2");
  io::Config interrupted = quick_config("fig5-4.toml", interrupt);
  const fs::path out = tmp.path() / "run";
  EXPECT_THROW(run_into(out, interrupted), std::runtime_error);
  const fs::path checkpoint = tmp.path() / "run.checkpoints" / "seed-0.json";
  ASSERT_TRUE(fs::exists(checkpoint));
  const std::string good = read_file(checkpoint);

  struct Case {
    std::string name, contents, expected;
    std::vector<std::pair<std::string, std::string>> overrides;
  };
  auto other = small;
  other.back().second = "0.81";  // learner.desired_rate: another configuration
  nlohmann::json damaged = nlohmann::json::parse(good);
  damaged["record"] = 3;  // format and settings right, the record not an object
  const std::vector<Case> cases = {
      {"truncated", good.substr(0, good.size() / 2), "truncated or corrupt", small},
      {"empty", "", "truncated or corrupt", small},
      {"another format", R"({"format": "gaitlab-toddler-learning-0"})", "not a learning checkpoint",
       small},
      {"damaged contents", damaged.dump(), "damaged", small},
      {"other settings", good, "other settings", other},
  };
  for (const Case& c : cases) {
    std::ofstream(checkpoint, std::ios::trunc) << c.contents;
    io::Config resumed = quick_config("fig5-4.toml", c.overrides);
    try {
      run_into(out, resumed, /*resume=*/true);
      ADD_FAILURE() << c.name << ": resumed";
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      // Under other settings every seed's checkpoint is refused, and the seeds learn as one
      // job on several threads: whichever is read first is named.
      const fs::path named = c.name == "other settings" ? checkpoint.parent_path() : checkpoint;
      EXPECT_NE(msg.find(named.string()), std::string::npos) << c.name << ": " << msg;
      EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << ": " << msg;
    }
    EXPECT_FALSE(fs::exists(out / "learning_curve.csv")) << c.name;
  }
}

TEST(Fig54, BadValueNamesTheKey) {
  io::Config c = quick_config("fig5-4.toml", {{"learner.discount", "1.5"}});
  testing_support::TempDir tmp;
  try {
    run_into(tmp.path() / "bad", c);
    FAIL() << "no error";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("learner.discount"), std::string::npos) << e.what();
  }
  // The placing controller's keys: a range of its own, and one against another key.
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"placing.max_thrust", "0.7"},
                                                        {"placing.start_thrust", "0.3"},
                                                        {"placing.proportional_gain", "-0.01"}}) {
    io::Config bad = quick_config("fig5-4.toml", {{key, value}});
    try {
      run_into(tmp.path() / "bad", bad);
      FAIL() << key << " = " << value << " accepted";
    } catch (const io::ConfigError& e) {
      const std::string field = key.substr(key.find('.') + 1);
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

// The learned policy committed for table 5.7 loads, and walks Toddler on flat ground from a
// small push (the passive robot would stop within a few steps).
TEST(ToddlerPolicyFile, CommittedPolicyWalksOnFlatGround) {
  const auto policy =
      ToddlerPolicyFile::load(GAITLAB_SOURCE_DIR "/experiments/data/toddler-learned-policy.json");
  ASSERT_EQ(policy.w.size(), 35u);
  ToddlerPolicyController controller(policy);
  models::walker3d::Params robot = models::walker3d::toddler();
  robot.ramp_slope = 0;
  models::walker3d::Environment env(robot, {}, 1);
  env.reset(0, 0.4);
  ASSERT_TRUE(env.run(15.0, &controller));
  const auto& c = env.crossings();
  ASSERT_GE(c.size(), 10u);
  EXPECT_GT(c.back().at.time, 12.0);  // still walking at the end
  EXPECT_GT(c.back().at.roll_rate, 0.5);
  try {
    ToddlerPolicyFile::load("/nonexistent/policy.json");
    ADD_FAILURE() << "a missing policy file was read";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/policy.json: cannot read (No such file"),
              std::string::npos)
        << e.what();
  }
}

// toddler-adaptation at quick settings: a learned policy keeps walking through a change of the
// ramp slope mid-walk (frozen and learning), and the warm-start comparison is written.
TEST(ToddlerAdaptation, LearnedPolicyWalksThroughASlopeChange) {
  io::Config config = quick_config("toddler-adaptation.toml");
  testing_support::TempDir tmp;
  io::Metrics m;
  io::RunWriter writer(tmp.path() / "run");
  RunContext ctx{1, 2, true, &writer, &m, &config};
  run_toddler_adaptation(config, ctx);
  config.finish();
  writer.commit();
  for (const char* f : {"adaptation.csv", "adaptation_trace.csv", "warm_start.csv"}) {
    EXPECT_TRUE(fs::exists(tmp.path() / "run" / f)) << f;
  }
  for (const char* k : {"scenario_0_frozen_walking_at_end", "scenario_0_learning_walking_at_end"}) {
    ASSERT_NE(m.find(k), nullptr) << k;
    EXPECT_EQ(m.find(k)->value, 1.0) << k;
  }
  ASSERT_NE(m.find("median_steps_value_kept"), nullptr);
}

}  // namespace
}  // namespace gaitlab::experiments
