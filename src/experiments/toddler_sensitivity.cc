#include "gaitlab/experiments/toddler_sensitivity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "gaitlab/io/results.h"

#include "gaitlab/experiments/toddler_learning_time.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/util/short_number.h"

namespace gaitlab::experiments {

namespace w3 = models::walker3d;

namespace {

// A parameter the study scales, by name (its [sensitivity] switch and [walker] key); its index
// here is sensitivity.csv's `parameter` (−1: the calibrated robot), which the figure names.
struct Scaled {
  const char* name;
  double w3::Params::*field;
};

constexpr std::array<Scaled, 5> kParameters{{
    {"servo_kd", &w3::Params::servo_kd},
    {"servo_kp", &w3::Params::servo_kp},
    {"rolling_friction", &w3::Params::rolling_friction},
    {"hip_damping", &w3::Params::hip_damping},
    {"sole_time_constant", &w3::Params::sole_time_constant},
}};

// "x0_5" for a factor of 0.5: a metric-name-safe factor.
std::string factor_tag(double f) {
  std::string s(1, 'x');
  s += short_number(f);
  std::replace(s.begin(), s.end(), '.', '_');
  return s;
}

}  // namespace

void run_toddler_sensitivity(io::Config& config, RunContext& ctx) {
  w3::LearningParams p = w3::read_learning(config);
  p.resume = ctx.resume;
  const LevelOffSpec level = read_level_off(config.table("run"));
  io::Config& s = config.table("sensitivity");
  const std::vector<double> factors =
      s.numbers("factors", {0.5, 2.0}, io::Range::open(0, 100), 1, 10);
  std::array<bool, kParameters.size()> enabled{};
  for (std::size_t i = 0; i < kParameters.size(); ++i) {
    enabled[i] = s.boolean(kParameters[i].name, true);
  }
  config.table("run").require(level.steps > 0, "level_steps > 0 (the level-off is the measure)",
                              {"level_steps"});
  ctx.parameters_read();
  if (p.measure_desired) p.learner.learner.desired_rate = w3::passive_desired_rate(p, ctx.seed);
  io::Metrics& m = *ctx.metrics;
  m.add("desired_rate", p.learner.learner.desired_rate, "rad/s").note =
      "x_d of the calibrated robot's passive gait, kept for every variant";

  io::CsvTable table{
      {"parameter", "factor", "value", "median_robot_minutes_to_level_off", "robot_minutes_q25",
       "robot_minutes_q75", "median_steps_to_level_off", "seeds_levelled_off",
       "median_steps_to_converge", "median_robot_minutes_to_converge", "seeds_converged"},
      {}};
  // Every variant's seeds, the calibrated robot's first, learned as one job.
  struct Variant {
    int index;  // into kParameters; −1: the calibrated robot
    double factor;
  };
  std::vector<Variant> variants{{-1, 1.0}};
  std::vector<SeedSet> sets{{p, "calibrated-"}};
  for (std::size_t i = 0; i < kParameters.size(); ++i) {
    if (!enabled[i]) continue;
    for (const double f : factors) {
      variants.push_back({static_cast<int>(i), f});
      sets.push_back({p, std::string(kParameters[i].name) + "-" + factor_tag(f) + "-"});
      sets.back().params.robot.*kParameters[i].field *= f;
    }
  }
  const auto learned = learn_seed_sets(sets, level, ctx, "toddler-sensitivity");
  const auto study = [&](std::size_t v) {
    const w3::Params& robot = sets[v].params.robot;
    const LearningTimes t = learning_times(learned[v], level);
    const int index = variants[v].index;
    const double value = index < 0 ? 0.0 : robot.*kParameters[index].field;
    table.add_row({double(index), variants[v].factor, value, t.median_minutes_to_level_off,
                   t.minutes_to_level_off_q25, t.minutes_to_level_off_q75,
                   t.median_steps_to_level_off, double(t.levelled_off), t.median_steps_to_converge,
                   t.median_minutes_to_converge, double(t.converged)});
    return t;
  };
  const LearningTimes base = study(0);
  auto& b = m.add("calibrated_robot_minutes_to_level_off", base.median_minutes_to_level_off, "min");
  b.thesis = 20;
  b.note = "median over " + std::to_string(p.seeds) + " seeds of " + std::to_string(level.steps) +
           " steps each; the seeds' quartiles " + short_number(base.minutes_to_level_off_q25) +
           " to " + short_number(base.minutes_to_level_off_q75) + " min";
  std::size_t v = 1;
  for (std::size_t i = 0; i < kParameters.size(); ++i) {
    if (!enabled[i]) continue;
    const Scaled& k = kParameters[i];
    double lo_f = 0, hi_f = 0, lo_t = 0, hi_t = 0;
    for (const double f : factors) {
      const w3::Params& robot = sets[v].params.robot;
      const LearningTimes t = study(v++);
      m.add(std::string(k.name) + "_" + factor_tag(f) + "_robot_minutes_to_level_off",
            t.median_minutes_to_level_off, "min")
          .note = std::string(k.name) + " = " + short_number(robot.*k.field) + " (" +
                  short_number(f) + "× the calibrated), " + std::to_string(t.levelled_off) +
                  " of " + std::to_string(p.seeds) + " seeds levelled off, quartiles " +
                  short_number(t.minutes_to_level_off_q25) + " to " +
                  short_number(t.minutes_to_level_off_q75) + " min";
      if (lo_f == 0 || f < lo_f) lo_f = f, lo_t = t.median_minutes_to_level_off;
      if (f > hi_f) hi_f = f, hi_t = t.median_minutes_to_level_off;
    }
    if (hi_f > lo_f) {
      m.add(std::string(k.name) + "_elasticity", std::log(hi_t / lo_t) / std::log(hi_f / lo_f))
          .note = "d log(robot minutes to level off) / d log(" + std::string(k.name) +
                  ") between the factors " + short_number(lo_f) + " and " + short_number(hi_f);
    }
  }
  ctx.writer->write_csv("sensitivity.csv", table);
  ctx.remove_checkpoints();  // the seeds' checkpoints of a completed run are no longer needed
}

}  // namespace gaitlab::experiments
