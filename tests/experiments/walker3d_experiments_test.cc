// fig4-10, fig5-2, fig5-3 and table5-7 end to end at small settings: their files are written,
// animation.json holds the robot, and the numbers are in the expected places.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "gaitlab/experiments/fig4_10.h"
#include "gaitlab/experiments/fig5_2.h"
#include "gaitlab/experiments/fig5_3.h"
#include "gaitlab/experiments/table5_7.h"
#include "gaitlab/io/config.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/models/toddler/params.h"

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

using testing_support::metric_value;
using testing_support::read_csv;
using testing_support::read_file;
using testing_support::run_experiment_kept;
using testing_support::run_experiment_quick;

TEST(Fig410, PassiveWalkerTracesEigenvaluesAndBasin) {
  auto run = run_experiment_kept(
      &run_fig4_10, "fig4-10",
      "[trajectory]\nduration = 6.0\n[stability]\ntrials = 3\nduration = 8.0\nresamples = 10\n"
      "[basin]\nroll_max = 0.6\npoints = 4\nduration = 8.0\nboundary_repeats = 2\n"
      "[feet_tradeoff]\ntorsional_friction = [0.005, 0.003]\nsole_impedance = [0.5, 0.7]\n"
      "sole_damping_ratio = [1.0, 0.6]\nhip_damping = [0.0, 0.02]\n");
  for (const char* f : {"trajectory.csv", "roll_filtered.csv", "basin.csv", "basin_outcomes.csv",
                        "eigenvalues_slope_0_027.csv", "eigenvalues_slope_0_035.csv",
                        "section_spread_slope_0_027.csv", "noise_sweep.csv", "feet_tradeoff.csv",
                        "animation.json"}) {
    EXPECT_TRUE(std::filesystem::exists(run.dir / f)) << f;
  }
  // The noise sweep ([quick]: scale 0, beside 1) runs the same robots: the sensors act on
  // nothing. Without noise the sensed section spreads as the true one (the filter and the
  // section's timing aside); with it, the rates spread several times as far.
  const io::Metrics& m = run.metrics;
  EXPECT_EQ(metric_value(m, "noise_sweep_true_state_unchanged"), 1);
  const auto sweep = read_csv(run.dir / "noise_sweep.csv");
  EXPECT_EQ(sweep.header, "noise_scale,slope,largest_eigenvalue,sensed_spread_ratio_max");
  std::map<std::pair<double, double>, double> ratio;  // (scale, slope) -> spread ratio
  for (const auto& v : sweep.rows) {  // the eigenvalue is NaN where there are too few crossings
    ASSERT_EQ(v.size(), 4u);
    ratio[{v[0], v[1]}] = v[3];
  }
  ASSERT_EQ(ratio.size(), 4u);
  for (const double slope : {0.027, 0.035}) {
    EXPECT_LT(ratio.at({0.0, slope}), 2.0) << slope;
    EXPECT_GT(ratio.at({1.0, slope}), 2 * ratio.at({0.0, slope})) << slope;
  }
  EXPECT_DOUBLE_EQ(metric_value(m, "slope_0_027_sensed_spread_ratio_max"), ratio.at({1.0, 0.027}));

  // The feet's trade-off: the reported walker's rows are its reported fits and basin; the first
  // variant is the reported walker again, measured anew on the same trials, releases, basin
  // starts and further releases (common random numbers), so its rows are the reported rows
  // exactly; the counts are the table's.
  const auto feet = read_csv(run.dir / "feet_tradeoff.csv");
  EXPECT_EQ(feet.header,
            "torsional_friction,sole_impedance,sole_damping_ratio,hip_damping,reported,slope,"
            "largest_eigenvalue,true_state_largest_eigenvalue,trials_fell,releases,"
            "releases_walking,stand_boundary,fall_roll");
  enum Column {
    kFriction,
    kImpedance,
    kDampingRatio,
    kHip,
    kReported,
    kSlope,
    kLargest,
    kTrueState,
    kFell,
    kReleases,
    kWalking,
    kStand,
    kFallRoll
  };
  ASSERT_EQ(feet.rows.size(), 6u);  // (the reported walker and 2 variants) × 2 slopes
  for (std::size_t i = 0; i < feet.rows.size(); ++i) {
    EXPECT_EQ(feet.rows[i][kReported], i < 2 ? 1 : 0) << i;
    EXPECT_DOUBLE_EQ(feet.rows[i][kSlope], i % 2 == 0 ? 0.027 : 0.035) << i;
    // The basin's measurements are made down the first slope only, as the basin's are.
    EXPECT_EQ(std::isnan(feet.rows[i][kStand]), i % 2 == 1) << i;
    EXPECT_EQ(std::isnan(feet.rows[i][kFallRoll]), i % 2 == 1) << i;
  }
  // (With 3 trials the bootstrap of 0.035 rad's fits finds resamples it cannot fit, and its
  // metrics are NaN; the table's fits of all trials are still made.)
  EXPECT_DOUBLE_EQ(feet.rows[0][kLargest], metric_value(m, "slope_0_027_largest_eigenvalue"));
  EXPECT_DOUBLE_EQ(feet.rows[0][kTrueState],
                   metric_value(m, "slope_0_027_true_state_largest_eigenvalue"));
  EXPECT_DOUBLE_EQ(feet.rows[0][kStand], metric_value(m, "basin_stand_boundary"));
  EXPECT_DOUBLE_EQ(feet.rows[0][kFallRoll], metric_value(m, "basin_fall_roll"));
  for (std::size_t k = 0; k < 2; ++k) {
    for (std::size_t c = 0; c < feet.rows[k].size(); ++c) {
      if (c == kReported) continue;
      const double again = feet.rows[2 + k][c], reported = feet.rows[k][c];
      if (std::isnan(reported)) {  // the basin's columns on the second slope, a fit of 3 trials
        EXPECT_TRUE(std::isnan(again)) << "slope " << k << ", column " << c;
      } else {
        EXPECT_EQ(again, reported) << "slope " << k << ", column " << c;
      }
    }
  }
  EXPECT_EQ(feet.rows[4][kFriction], 0.003);
  EXPECT_EQ(feet.rows[4][kImpedance], 0.7);
  EXPECT_EQ(feet.rows[4][kDampingRatio], 0.6);
  EXPECT_EQ(feet.rows[4][kHip], 0.02);
  int agreeing = 0, walking_on = 0, in_range = 0, meeting_all = 0;
  for (std::size_t v = 1; v <= 2; ++v) {
    const auto& a = feet.rows[2 * v];
    const auto& b = feet.rows[2 * v + 1];
    const bool agrees =
        std::abs(a[kLargest] - 0.88) <= 0.05 && std::abs(b[kLargest] - 0.88) <= 0.05;
    const bool walks_on = a[kWalking] == a[kReleases] && b[kWalking] == b[kReleases];
    const bool ranges =
        std::abs(a[kStand] - 1.25 * 0.03) <= 0.01 && std::abs(a[kFallRoll] - 0.49) <= 0.01;
    agreeing += agrees ? 1 : 0;
    walking_on += walks_on ? 1 : 0;
    in_range += ranges ? 1 : 0;
    meeting_all += agrees && walks_on && a[kFell] == 0 && b[kFell] == 0 && ranges ? 1 : 0;
  }
  EXPECT_EQ(metric_value(m, "feet_tradeoff_variants"), 2);
  EXPECT_EQ(metric_value(m, "feet_tradeoff_agreeing"), agreeing);
  EXPECT_EQ(metric_value(m, "feet_tradeoff_walking_on"), walking_on);
  EXPECT_EQ(metric_value(m, "feet_tradeoff_in_walking_range"), in_range);
  EXPECT_EQ(metric_value(m, "feet_tradeoff_meeting_all"), meeting_all);
  EXPECT_GE(feet.rows[0][kWalking], 1);  // fig4-10's walker walks at the end of a short release

  // The outcomes' shares ([quick]: 2 releases from each sampled roll, the first the basin's own
  // starts): they add up to 1, the basin's outcome has at least half a share at its roll, and
  // basin_fall_roll is where the share that fell first reaches a half, between two sampled rolls.
  // Beyond ψ (0.6 rad) every release falls.
  const auto basin = read_csv(run.dir / "basin.csv");
  const auto shares = read_csv(run.dir / "basin_outcomes.csv");
  EXPECT_EQ(shares.header, "initial_roll,releases,stood,walked,fell");
  ASSERT_EQ(shares.rows.size(), 4u);
  ASSERT_EQ(basin.rows.size(), 4u);
  double fall_roll = -1;
  for (std::size_t i = 0; i < shares.rows.size(); ++i) {
    const auto& row = shares.rows[i];
    EXPECT_EQ(row[0], basin.rows[i][0]) << i;
    EXPECT_EQ(row[1], 2) << i;
    EXPECT_NEAR(row[2] + row[3] + row[4], 1.0, 1e-12) << i;
    EXPECT_GE(row[2 + static_cast<std::size_t>(basin.rows[i][1])], 0.5) << i;
    if (fall_roll < 0 && row[4] >= 0.5) {
      const auto& before = shares.rows[i - 1];  // at rest upright, nothing falls
      fall_roll = before[0] + (0.5 - before[4]) / (row[4] - before[4]) * (row[0] - before[0]);
    }
  }
  EXPECT_EQ(shares.rows.back()[4], 1.0);
  EXPECT_DOUBLE_EQ(metric_value(m, "basin_fall_roll"), fall_roll);
  EXPECT_GT(fall_roll, 0.2);
  // [2φ, ψ] holds the sampled rolls 0.2 and 0.4.
  EXPECT_DOUBLE_EQ(metric_value(m, "basin_walked_in_thesis_range"),
                   (shares.rows[1][3] + shares.rows[2][3]) / 2);
  std::filesystem::remove_all(run.dir);
  ASSERT_NE(m.find("trajectory_fell"), nullptr);
  EXPECT_EQ(m.find("trajectory_fell")->value, 0);
  EXPECT_GE(m.find("trajectory_footfalls")->value, 6);
  EXPECT_EQ(m.find("basin_stands_below")->value, 0);  // at rest upright, it stays
  EXPECT_EQ(m.find("basin_stands_below")->thesis, std::optional<double>(1.25 * 0.03));
  // Stands at 0, walks at 0.2: the boundary is bisected between them.
  ASSERT_NE(m.find("basin_stand_boundary"), nullptr);
  EXPECT_GT(m.find("basin_stand_boundary")->value, 0.0);
  EXPECT_LT(m.find("basin_stand_boundary")->value, 0.2);
  EXPECT_NE(m.find("slope_0_027_largest_eigenvalue"), nullptr);
}

// The trade-off's hip variants carry the calibrated Toddler's own hip (the passive walker is
// Toddler with its ankles locked, thesis 4.5): fig4-10.toml's copies, in the committed run and
// in [quick], follow the calibration.
TEST(Fig410, TheHipVariantsHaveTheCalibratedToddlersHip) {
  const double calibrated = models::walker3d::toddler().hip_damping;
  for (const bool quick : {false, true}) {
    io::Config config =
        io::Config::load_file(GAITLAB_SOURCE_DIR "/experiments/fig4-10.toml", quick);
    const auto hips =
        config.table("feet_tradeoff").numbers("hip_damping", {}, io::Range::closed(0, 1), 1, 16);
    int damped = 0;
    for (const double h : hips) {
      if (h == 0) continue;
      EXPECT_EQ(h, calibrated) << (quick ? "[quick]" : "the committed run");
      ++damped;
    }
    EXPECT_GE(damped, 1) << quick;
  }
}

// The parameters a [walker] table can set (read_walker) on which two robots differ.
std::vector<std::string> differences(const models::walker3d::Params& a,
                                     const models::walker3d::Params& b) {
  using P = models::walker3d::Params;
  using H = models::walker3d::HobbyServoParams;
  const std::vector<std::pair<const char*, double P::*>> numbers = {
      {"ramp_slope", &P::ramp_slope},
      {"frontal_radius", &P::frontal_radius},
      {"sagittal_radius", &P::sagittal_radius},
      {"sole_friction", &P::sole_friction},
      {"timestep", &P::timestep},
      {"foot_outer_lateral", &P::foot_outer_lateral},
      {"leg_mass", &P::leg_mass},
      {"computer_mass", &P::computer_mass},
      {"leg_com_below_hip", &P::leg_com_below_hip},
      {"computer_com_below_hip", &P::computer_com_below_hip},
      {"leg_inertia_roll", &P::leg_inertia_roll},
      {"leg_inertia_pitch", &P::leg_inertia_pitch},
      {"leg_inertia_yaw", &P::leg_inertia_yaw},
      {"torsional_friction", &P::torsional_friction},
      {"rolling_friction", &P::rolling_friction},
      {"sole_time_constant", &P::sole_time_constant},
      {"sole_damping_ratio", &P::sole_damping_ratio},
      {"sole_impedance", &P::sole_impedance},
      {"hip_damping", &P::hip_damping},
      {"hip_friction", &P::hip_friction},
      {"computer_pivot_damping", &P::computer_pivot_damping},
      {"computer_pivot_friction", &P::computer_pivot_friction},
      {"arm_damping", &P::arm_damping},
      {"servo_kp", &P::servo_kp},
      {"servo_kd", &P::servo_kd},
      {"servo_torque_limit", &P::servo_torque_limit}};
  const std::vector<std::pair<const char*, double H::*>> servo = {
      {"servo_frame_period", &H::frame_period},
      {"servo_latency", &H::latency},
      {"servo_deadband", &H::deadband},
      {"servo_backlash", &H::backlash},
      {"servo_proportional_band", &H::proportional_band},
      {"servo_no_load_speed", &H::no_load_speed},
      {"servo_stall_torque", &H::stall_torque}};
  std::vector<std::string> out;
  for (const auto& [name, m] : numbers) {
    if (a.*m != b.*m) out.push_back(name);
  }
  for (const auto& [name, m] : servo) {
    if (a.hobby_servo.*m != b.hobby_servo.*m) out.push_back(name);
  }
  if (a.contact_condim != b.contact_condim) out.push_back("contact_condim");
  if (a.servo_model != b.servo_model) out.push_back("servo_model");
  return out;
}

// The chapter-5 experiments run the calibrated Toddler. Their [walker] tables spell out its
// parameters, so that a stored run's config says which robot it ran; this keeps those copies
// equal to toddler(), the committed calibration, in the committed runs and in [quick]. Only
// the slope is their own.
TEST(Chapter5Experiments, TheirWalkerTablesAreTheCalibratedToddler) {
  namespace w3 = models::walker3d;
  struct Copy {
    const char* file;
    const char* table;
    double slope;  // [rad]
  };
  for (const Copy& c : {Copy{"fig5-2", "walker", 0.0}, Copy{"fig5-3", "walker", 0.0},
                        Copy{"table5-7", "passive", 0.027}, Copy{"table5-7", "flat", 0.0}}) {
    for (const bool quick : {false, true}) {
      io::Config config = io::Config::load_file(
          std::string(GAITLAB_SOURCE_DIR "/experiments/") + c.file + ".toml", quick);
      w3::Params calibrated = w3::toddler();
      calibrated.ramp_slope = c.slope;
      const w3::Params read = w3::read_walker(config.table(c.table), calibrated);
      EXPECT_EQ(differences(read, calibrated), std::vector<std::string>{})
          << c.file << " [" << c.table << "]" << (quick ? " [quick]" : "");
    }
  }
}

// The feet's variants pair element i of each list: lists of different lengths are refused
// before anything runs, naming both keys.
TEST(Fig410, FeetVariantsOfUnequalListsAreRefusedByName) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"torsional_friction = [0.003, 0.004]\nsole_impedance = [0.7]\n", "sole_impedance"},
      {"torsional_friction = [0.003, 0.004]\nsole_impedance = [0.7, 0.7]\n"
       "sole_damping_ratio = [0.6]\n",
       "sole_damping_ratio"},
      {"torsional_friction = [0.003, 0.004]\nsole_impedance = [0.7, 0.7]\n"
       "sole_damping_ratio = [0.6, 0.6]\nhip_damping = [0.02, 0.02, 0.02]\n",
       "hip_damping"}};
  for (const auto& [lists, other] : cases) {
    try {
      run_experiment_kept(&run_fig4_10, "fig4-10", "[feet_tradeoff]\n" + lists);
      ADD_FAILURE() << "no error: " << lists;
    } catch (const io::ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("feet_tradeoff.torsional_friction"), std::string::npos) << what;
      EXPECT_NE(what.find("feet_tradeoff." + other), std::string::npos) << what;
    }
  }
}

TEST(Fig52, FeedForwardCycleAndAnimation) {
  auto run = run_experiment_kept(&run_fig5_2, "fig5-2", "[trajectory]\nduration = 4.0\n");
  EXPECT_EQ(run.metrics.find("cycle_fell")->value, 0);
  const auto json = nlohmann::json::parse(read_file(run.dir / "animation.json"));
  EXPECT_EQ(json["format"], "gaitlab-animation");
  EXPECT_EQ(json["ramp_slope"], 0.0);
  bool mesh_with_faces = false;
  for (const auto& body : json["bodies"]) {
    for (const auto& shape : body["shapes"]) {
      if (shape["kind"] == "mesh" && !shape["faces"].empty()) mesh_with_faces = true;
    }
  }
  EXPECT_TRUE(mesh_with_faces);  // the soles, as MuJoCo's convex hulls
  EXPECT_NEAR(static_cast<double>(json["times"].size()), 4.0 * 25, 2);
  std::filesystem::remove_all(run.dir);
}

TEST(Fig53, FeedbackTrajectoryAndThrustSweepAreWritten) {
  const auto m = run_experiment_quick(
      &run_fig5_3, "fig5-3",
      "[trajectory]\nduration = 4.0\n[thrust_sweep]\nalphas = [0.0, 0.08]\nduration = 12.0\n"
      "[rate_map]\nstarts = 5\ncrossings = 4\nrate_max = 1.5\nbins = 6\n",
      {"trajectory.csv", "roll_filtered.csv", "animation.json", "thrust_sweep.csv", "rate_map.csv",
       "rate_map_steps.csv"});
  EXPECT_NE(m.find("cycle_roll_amplitude"), nullptr);
  ASSERT_NE(m.find("thrust_sweep_runs"), nullptr);
  EXPECT_EQ(m.find("thrust_sweep_runs")->value, 2);
  EXPECT_EQ(m.find("thrust_0_alpha")->value, 0.0);
  EXPECT_EQ(m.find("thrust_1_alpha")->value, 0.08);
  // With no thrust the rocking from 0.15 rad only dies away (in 12 s below ω1): no gait.
  EXPECT_EQ(m.find("thrust_0_walking")->value, 0);
  EXPECT_EQ(m.find("thrust_0_fell")->value, 0);
  EXPECT_LT(m.find("thrust_0_final_section_roll_rate")->value, 0.5);
  EXPECT_EQ(m.find("thrust_sweep_walking")->thesis, std::optional<double>(2));
  EXPECT_EQ(m.find("thrust_sweep_rate_rises_with_alpha")->thesis, std::optional<double>(1));
  // Without thrust, on flat ground, every cycle only loses energy: the section rate falls from
  // every start, so the sampled map has no fixed point at all.
  EXPECT_TRUE(std::isnan(m.find("rate_map_0_stable_rate")->value));
  EXPECT_TRUE(std::isnan(m.find("rate_map_0_unstable_rate")->value));
  EXPECT_EQ(m.find("rate_map_alphas_with_stable_gait")->thesis, std::optional<double>(2));
}

TEST(Table57, RowsWithoutALearnedPolicyOmitTheLearnedRow) {
  const auto m =
      run_experiment_quick(&run_table5_7, "table5-7",
                           "[trials]\ntrials = 3\nduration = 6.0\nresamples = 10\n"
                           "[learned]\npolicy = \"\"\n[alpha_sweep]\nalpha = "
                           "[]\n[feedback_sweep]\nalpha = []\n[pivot_sweep]\ndamping = []\n",
                           {"eigenvalues_passive.csv", "eigenvalues_feed_forward.csv",
                            "eigenvalues_feedback.csv", "animation.json"});
  for (const char* key : {"passive_trials", "feed_forward_trials", "feedback_trials"}) {
    ASSERT_NE(m.find(key), nullptr) << key;
    EXPECT_EQ(m.find(key)->value, 3) << key;
  }
  ASSERT_NE(m.find("learned_row"), nullptr);
  EXPECT_EQ(m.find("learned_row")->value, 0);
  // The same seed on one thread: the same trials, so the same fit (any thread count).
  const auto one = run_experiment_quick(
      &run_table5_7, "table5-7",
      "[trials]\ntrials = 3\nduration = 6.0\nresamples = 10\n[learned]\npolicy = \"\"\n"
      "[alpha_sweep]\nalpha = []\n[feedback_sweep]\nalpha = []\n[pivot_sweep]\ndamping = []\n",
      {},
      /*threads=*/1);
  for (const char* key : {"passive_crossings", "feed_forward_crossings", "feedback_crossings",
                          "feedback_trials_fell"}) {
    ASSERT_NE(one.find(key), nullptr) << key;
    EXPECT_EQ(one.find(key)->value, m.find(key)->value) << key;
  }
}

// table5-7 at 3 trials of 14 s with every sweep off but `table` ("[table]\n" + `body`), and the
// learned row omitted unless `learned`.
std::string one_sweep(const std::string& table, const std::string& body, bool learned = false) {
  std::string toml = "[trials]\ntrials = 3\nduration = 14.0\nresamples = 10\n";
  if (!learned) toml += "[learned]\npolicy = \"\"\n";
  const std::pair<std::string, std::string> sweeps[] = {{"omega_sweep", "omega"},
                                                        {"alpha_sweep", "alpha"},
                                                        {"feedback_sweep", "alpha"},
                                                        {"pivot_sweep", "damping"}};
  for (const auto& [name, key] : sweeps) {
    toml.append("[").append(name).append("]\n");
    toml.append(name == table ? body : key + " = []\n");
  }
  return toml;
}

// table5-7 run with one_sweep(table, body, learned): the sweep's <table>.csv and the metrics
// (the run's folder removed).
struct SweepRun {
  testing_support::Csv sweep;
  io::Metrics metrics;
};
SweepRun run_one_sweep(const std::string& table, const std::string& body, bool learned = false) {
  auto run = run_experiment_kept(&run_table5_7, "table5-7", one_sweep(table, body, learned));
  SweepRun out{read_csv(run.dir / (table + ".csv")), std::move(run.metrics)};
  std::filesystem::remove_all(run.dir);
  return out;
}

// A sweep's CSV (omega_sweep.csv, alpha_sweep.csv) of 2 sets × 3 values, the third value the
// first again: checks its columns and that within a set a value given twice gives the same rows
// (every value runs on the same trials); returns per value the mean over the sets of column
// `col` (5: the pipeline's eigenvalue, 6: the true state's) and whether no trial of any set fell.
struct SweepMeans {
  std::vector<double> mean = std::vector<double>(3, 0.0);
  std::vector<bool> steady = std::vector<bool>(3, true);
};
SweepMeans check_sweep(const testing_support::Csv& sweep, const std::string& key, std::size_t col) {
  SweepMeans out;
  EXPECT_EQ(sweep.header, key +
                              ",replicate,trials,trials_fell,crossings,largest_eigenvalue,"
                              "true_state_largest_eigenvalue");
  EXPECT_EQ(sweep.rows.size(), 6u);  // 2 sets × 3 values
  if (sweep.rows.size() != 6u) return out;
  for (std::size_t set = 0; set < 2; ++set) {
    const auto& first = sweep.rows[3 * set];
    const auto& again = sweep.rows[3 * set + 2];
    EXPECT_EQ(first[1], static_cast<double>(set));
    EXPECT_EQ(first[2], 5);
    for (std::size_t c = 0; c < first.size(); ++c) {
      EXPECT_EQ(again[c], first[c]) << key << ", set " << set << ", column " << c;
    }
  }
  for (std::size_t k = 0; k < sweep.rows.size(); ++k) {
    const auto& r = sweep.rows[k];
    EXPECT_TRUE(std::isfinite(r[col])) << key << " " << r[0] << ": too few crossings to fit";
    out.mean[k % 3] += r[col] / 2;
    out.steady[k % 3] = out.steady[k % 3] && r[3] == 0;
  }
  return out;
}

// The oscillator's frequency sweep: within a set every frequency runs on the same trials (a
// frequency given twice gives the same rows), the sets on their own; the best is the frequency
// of the smallest mean true-state eigenvalue without falls, and the sets' own bests are counted.
TEST(Table57, TheOscillatorSweepRunsEachFrequencyOnTheSameTrialsAndPicksTheFastest) {
  const auto [sweep, m] =
      run_one_sweep("omega_sweep", "omega = [0.55, 0.7, 0.55]\ntrials = 5\nreplicates = 2\n");
  ASSERT_EQ(sweep.rows.size(), 6u);
  EXPECT_NE(sweep.rows[3][6], sweep.rows[0][6]);  // the second set has trials of its own
  // The best: the smallest mean over the sets, among frequencies with no fall in any.
  const auto [mean, steady] = check_sweep(sweep, "omega", 6);
  int best = -1;
  for (int i = 0; i < 3; ++i) {
    if (steady[i] && (best < 0 || mean[i] < mean[best])) best = i;
  }
  ASSERT_GE(best, 0);
  EXPECT_EQ(metric_value(m, "omega_sweep_best_omega"), sweep.rows[best][0]);
  EXPECT_DOUBLE_EQ(metric_value(m, "omega_sweep_best_true_state_largest_eigenvalue"), mean[best]);
  EXPECT_GE(metric_value(m, "omega_sweep_best_omega_sets_agreeing"), 0);
  EXPECT_LE(metric_value(m, "omega_sweep_best_omega_sets_agreeing"), 2);
  EXPECT_LE(metric_value(m, "omega_sweep_set_best_omega_low"),
            metric_value(m, "omega_sweep_set_best_omega_high"));
}

// The oscillator's gain sweep (the thesis gives no α): the same sharing of trials as the
// frequency sweep; the closest gain is the one whose mean pipeline eigenvalue is nearest the
// thesis's 0.80 without falls, and the sweep's range of that eigenvalue is reported.
TEST(Table57, TheGainSweepPicksTheGainClosestToTheThesissEigenvalue) {
  const auto [sweep, m] =
      run_one_sweep("alpha_sweep", "alpha = [0.08, 0.04, 0.08]\ntrials = 5\nreplicates = 2\n");
  ASSERT_EQ(sweep.rows.size(), 6u);
  EXPECT_NE(sweep.rows[1][4], sweep.rows[0][4]);  // α changes the gait's crossings
  const auto [mean, steady] = check_sweep(sweep, "alpha", 5);
  int closest = -1;
  for (int i = 0; i < 3; ++i) {
    if (steady[i] && (closest < 0 || std::abs(mean[i] - 0.8) < std::abs(mean[closest] - 0.8))) {
      closest = i;
    }
  }
  ASSERT_GE(closest, 0);
  EXPECT_EQ(metric_value(m, "alpha_sweep_closest_alpha"), sweep.rows[closest][0]);
  EXPECT_DOUBLE_EQ(metric_value(m, "alpha_sweep_closest_largest_eigenvalue"), mean[closest]);
  EXPECT_DOUBLE_EQ(metric_value(m, "alpha_sweep_largest_eigenvalue_low"),
                   std::min(mean[0], mean[1]));
  EXPECT_DOUBLE_EQ(metric_value(m, "alpha_sweep_largest_eigenvalue_high"),
                   std::max(mean[0], mean[1]));
  EXPECT_EQ(m.find("omega_sweep_best_omega"), nullptr);  // an empty sweep runs nothing
}

// The feedback machine's thrust sweep: the same sharing of trials; the fewest falls over the
// sets are found, their share reported, and the thrusts at which nothing fell counted.
TEST(Table57, TheFeedbackSweepFindsTheThrustWithTheFewestFalls) {
  const auto [sweep, m] =
      run_one_sweep("feedback_sweep", "alpha = [0.08, 0.04, 0.08]\ntrials = 5\nreplicates = 2\n");
  ASSERT_EQ(sweep.rows.size(), 6u);
  const auto [mean, steady] = check_sweep(sweep, "alpha", 5);
  std::vector<double> fell(3, 0.0);
  for (std::size_t k = 0; k < sweep.rows.size(); ++k) fell[k % 3] += sweep.rows[k][3];
  std::size_t fewest = 0;
  for (std::size_t i = 1; i < 3; ++i) {
    if (fell[i] < fell[fewest]) fewest = i;
  }
  EXPECT_EQ(metric_value(m, "feedback_sweep_fewest_falls_alpha"), sweep.rows[fewest][0]);
  EXPECT_DOUBLE_EQ(metric_value(m, "feedback_sweep_fewest_falls_share"), fell[fewest] / 10);
  EXPECT_DOUBLE_EQ(metric_value(m, "feedback_sweep_fewest_falls_largest_eigenvalue"), mean[fewest]);
  EXPECT_EQ(metric_value(m, "feedback_sweep_gains_without_falls"),
            static_cast<double>(steady[0] + steady[1] + steady[2]));
  EXPECT_DOUBLE_EQ(metric_value(m, "feedback_sweep_largest_eigenvalue_low"),
                   std::min(mean[0], mean[1]));
}

// The computer's pivot damping against three rows: each damping runs the rows' own trials (at
// the calibrated robot's damping, 0, the sweep's rows are the table's), the damping acts, and
// the metrics are what the CSV says. Each row's modes are named: the shares of the largest
// mode's eigenvector add up to 1.
TEST(Table57, ThePivotSweepRunsTheRowsOwnTrialsAtEachDamping) {
  // The calibrated robot's damping, the table's own rows, and a larger one.
  const double calibrated = models::walker3d::toddler().computer_pivot_damping;  // [N m s/rad]
  std::ostringstream body;
  body << std::setprecision(17) << "damping = [" << calibrated << ", 0.002]\n";
  const auto [sweep, m] = run_one_sweep("pivot_sweep", body.str(), /*learned=*/true);
  EXPECT_EQ(sweep.header,
            "computer_pivot_damping,row,trials,trials_fell,largest_eigenvalue,"
            "largest_eigenvalue_low,largest_eigenvalue_high,body_pitch_share");
  ASSERT_EQ(sweep.rows.size(), 6u);  // 2 dampings × the passive, feedback and learned rows
  const char* rows[] = {"passive", "feedback", "learned"};
  const double codes[] = {0, 2, 3};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& own = sweep.rows[k];
    const auto& damped = sweep.rows[3 + k];
    const std::string row = rows[k];
    EXPECT_NEAR(own[0], calibrated, 1e-12);
    EXPECT_EQ(damped[0], 0.002);
    EXPECT_EQ(own[1], codes[k]);
    EXPECT_EQ(damped[1], codes[k]);
    EXPECT_EQ(own[2], 3);
    EXPECT_EQ(own[3], metric_value(m, row + "_trials_fell")) << row;
    EXPECT_DOUBLE_EQ(own[4], metric_value(m, row + "_largest_eigenvalue")) << row;
    EXPECT_NE(damped[4], own[4]) << row << ": the pivot's damping changed nothing";
    EXPECT_LE(own[5], own[6]);  // a percentile interval (it need not hold the estimate)
    EXPECT_GE(own[7], 0);
    EXPECT_LE(own[7], 1);
    EXPECT_DOUBLE_EQ(own[7], metric_value(m, row + "_largest_mode_body_pitch_share")) << row;
    double shares = 0;
    for (const char* g : {"yaw", "leg_pitch", "roll_rate", "body_pitch"}) {
      shares += metric_value(m, row + "_largest_mode_" + g + "_share");
    }
    EXPECT_NEAR(shares, 1.0, 1e-9) << row;
    const double angle = metric_value(m, row + "_largest_mode_angle");
    EXPECT_GE(angle, 0);
    EXPECT_LE(angle, std::numbers::pi);
    for (const char* mode : {"_roll_rate_mode_eigenvalue", "_body_pitch_mode_eigenvalue"}) {
      EXPECT_LE(metric_value(m, row + mode), own[4] + 1e-12) << row << mode;
    }
  }
  double least_below = -1, most_agreeing = -1;
  for (std::size_t d = 0; d < 2; ++d) {
    const auto& passive = sweep.rows[3 * d];
    const auto& feedback = sweep.rows[3 * d + 1];
    const auto& learned = sweep.rows[3 * d + 2];
    if (std::abs(passive[4] - 0.88) <= 0.05) most_agreeing = passive[0];
    if (learned[4] < feedback[4] && least_below < 0) least_below = learned[0];
  }
  EXPECT_EQ(metric_value(m, "pivot_sweep_passive_agrees_most_damping"), most_agreeing);
  EXPECT_EQ(metric_value(m, "pivot_sweep_learned_below_feedback_least_damping"), least_below);
}

}  // namespace
}  // namespace gaitlab::experiments
