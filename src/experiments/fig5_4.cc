#include "gaitlab/experiments/fig5_4.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/experiments/toddler_learning_time.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/models/toddler/policy.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/util/median.h"
#include "gaitlab/util/random.h"
#include "gaitlab/util/short_number.h"
#include "gaitlab/version.h"

namespace gaitlab::experiments {

namespace w3 = models::walker3d;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// steps_to_converge.csv and the metrics of learning time over the seeds: today's convergence
// criterion in steps, and the thesis's measure, robot time until the learning curve levels off.
// Returns the learning times it reported.
LearningTimes report_steps_to_converge(RunContext& ctx, const w3::LearningParams& p,
                                       const LevelOffSpec& level,
                                       const std::vector<w3::SeedRun>& runs) {
  io::Metrics& m = *ctx.metrics;
  const LearningTimes t = learning_times(runs, level);
  io::CsvTable steps{{"seed_index", "seed", "steps_to_converge", "steps_run", "trials", "falls",
                      "placing_falls", "simulated_s", "placing_s", "robot_s", "evaluation_s",
                      "evaluation_placing_s", "steps_to_level_off", "robot_s_to_level_off"},
                     {}};
  std::vector<double> placing_per_trial;
  for (int i = 0; i < p.seeds; ++i) {
    const auto& r = runs[i];
    const double lo_step = level.steps > 0 ? t.steps_to_level_off[i] : kNaN;
    const double lo_minutes = level.steps > 0 ? t.minutes_to_level_off[i] : kNaN;
    steps.add_row({static_cast<double>(i), static_cast<double>(ctx.seed * 1000 + i),
                   t.steps_to_converge[i], static_cast<double>(r.cost.size()),
                   static_cast<double>(r.trials), static_cast<double>(r.falls),
                   static_cast<double>(r.placing_falls), r.simulated, r.placing, r.robot_clock,
                   r.evaluating, r.evaluation_placing, lo_step, 60 * lo_minutes});
    if (r.trials > 0) placing_per_trial.push_back(r.placing / r.trials);
    m.add("steps_to_converge_seed_" + std::to_string(i), t.steps_to_converge[i], "steps");
    if (level.steps > 0) {
      m.add("steps_to_level_off_seed_" + std::to_string(i), lo_step, "steps");
      m.add("robot_minutes_to_level_off_seed_" + std::to_string(i), lo_minutes, "min");
    }
  }
  ctx.writer->write_csv("steps_to_converge.csv", steps);
  m.add("median_placing_seconds_per_trial", median(placing_per_trial), "s").note =
      "simulated time the placing controller (thesis 5.6) takes to walk the robot to the chosen "
      "section rate before each trial (each seed's mean; the median over seeds)";
  auto& med = m.add("median_steps_to_converge", t.median_steps_to_converge, "steps");
  med.note =
      "first of confirm_checks consecutive evaluations (every check_every steps) whose fixed "
      "point is within tolerance of x_d, still walking; not the thesis's measure (its 960 steps "
      "are robot time to the level-off: median_steps_to_level_off)";
  m.add("median_robot_minutes_to_converge", t.median_minutes_to_converge, "min").note =
      "robot time (learning, placing, falls and their pick-ups, evaluation walks) to the step "
      "above";
  m.add("seeds_converged", t.converged).reference = p.seeds;
  m.add("seeds", p.seeds);
  if (level.steps == 0) return t;
  const std::string rule = "the trailing " + std::to_string(level.rule.window) +
                           "-step average of the per-step cost first comes within " +
                           short_number(100 * level.rule.tolerance) +
                           "% above its final level (the mean of the last " +
                           short_number(100 * level.rule.final_fraction) + "% of " +
                           std::to_string(level.steps) + " steps)";
  auto& ls = m.add("median_steps_to_level_off", t.median_steps_to_level_off, "steps");
  ls.thesis = 960;
  ls.note = "learning curve levelled off: " + rule;
  const double minutes = t.median_minutes_to_level_off;
  auto& lm = m.add("median_robot_minutes_to_level_off", minutes, "min");
  lm.thesis = 20;
  lm.note =
      "robot time (learning with D(t), placing, falls and their pick-ups, evaluation walks) "
      "to the level-off; thesis: within 20 minutes on the robot";
  auto& ratio = m.add("level_off_time_log2_ratio", std::log2(minutes / 20));
  ratio.thesis = 0;
  ratio.tolerance = 1;
  ratio.note =
      "log2(median robot minutes to level off / the thesis's 20): issue 13's target is "
      "within a factor of 2";
  m.add("seeds_levelled_off", t.levelled_off).reference = p.seeds;
  return t;
}

// Fig. 5-4: the learning curve of every seed (cost and its running average per step), and the
// evaluations of the deterministic policy.
void write_learning_curves(RunContext& ctx, const std::vector<w3::SeedRun>& runs) {
  io::CsvTable curve{{"seed_index", "step", "cost", "average_cost", "sim_time", "robot_time"}, {}};
  io::CsvTable checks{{"seed_index", "step", "fixed_point", "converged"}, {}};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    double sum = 0;
    for (std::size_t n = 0; n < r.cost.size(); ++n) {
      sum += r.cost[n];
      curve.add_row({static_cast<double>(i), static_cast<double>(n + 1), r.cost[n],
                     sum / static_cast<double>(n + 1), r.sim_time[n], r.robot_time[n]});
    }
    for (const auto& c : r.checks) checks.add_row({static_cast<double>(i), c[0], c[1], c[2]});
  }
  ctx.writer->write_csv("learning_curve.csv", curve);
  ctx.writer->write_csv("evaluations.csv", checks);
}

// Fig. 5-5: roll from standing still under the learned policy, sampled at 100 Hz.
void write_roll_from_standing(RunContext& ctx, const w3::LearningParams& p, w3::Environment& env,
                              const w3::SeedRun& fig) {
  // With sensor noise alone, and with D(t) as while learning (the figure's series).
  const w3::PolicyRun quiet = w3::run_policy(env, p, fig.w, 0.0, p.standing_time, ctx.seed, 900000);
  w3::EnvironmentOptions disturbed = w3::plain_options(p.robot);
  disturbed.disturbance_torque = p.learning_disturbance;
  w3::Environment robot(p.robot, disturbed, ctx.seed, 9);
  io::CsvTable roll{{"time", "roll", "roll_rate"}, {}};
  double next_sample = 0;
  const w3::PolicyRun standing = w3::run_policy(robot, p, fig.w, 0.0, p.standing_time, ctx.seed,
                                                900001, [&](const w3::Coordinates& c) {
                                                  if (c.time + 1e-9 < next_sample) return;
                                                  next_sample += 0.01;
                                                  roll.add_row({c.time, c.roll, c.roll_rate});
                                                });
  ctx.writer->write_csv("roll_from_standing.csv", roll);
  // Walking off, not jitter: crossings at half x_d or faster (the gait's are near x_d).
  const double xd = p.learner.learner.desired_rate;
  const auto walking = [&](const w3::PolicyRun& r) {
    int n = 0;
    for (const auto& c : r.crossings) n += c.at.roll_rate >= 0.5 * xd ? 1 : 0;
    return static_cast<double>(n);
  };
  double largest = 0;
  for (const auto& row : roll.rows) largest = std::max(largest, std::abs(row[1]));
  io::Metrics& m = *ctx.metrics;
  m.add("standing_start_walking_crossings", walking(quiet)).note =
      "return-map crossings at >= 0.5 x_d in standing_time from θ = θ̇ = 0, sensor noise alone "
      "breaking the symmetry (thesis Fig. 5-5: the learned controller walks off)";
  m.add("standing_start_walking_crossings_disturbed", walking(standing)).note =
      "the same with D(t) at run.learning_disturbance, as while learning (the figure's series)";
  m.add("standing_start_largest_roll_disturbed", largest, "rad").note =
      "largest |θ_roll| of that run";
}

// Fig. 5-6: the learned policy surface on a 41 × 41 grid over the policy's tile domain.
void write_policy_surface(RunContext& ctx, const w3::LearningParams& p, const w3::SeedRun& fig) {
  const auto& a = p.learner.learner;
  io::CsvTable surface{{"roll", "roll_rate", "u"}, {}};
  control::ToddlerActorCritic view(a);
  view.set_w(fig.w);
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) {
      const double th = -a.roll_limit + 2 * a.roll_limit * i / 40;
      const double thd = -a.rate_limit + 2 * a.rate_limit * j / 40;
      surface.add_row({th, thd, view.policy(th, thd)});
    }
  }
  ctx.writer->write_csv("policy.csv", surface);
}

// Fig. 5-7: the return maps before (w = 0) and after learning, and the fitted fixed point.
void write_return_maps(RunContext& ctx, const w3::LearningParams& p, w3::Environment& env,
                       const w3::SeedRun& fig) {
  const double xd = p.learner.learner.desired_rate;
  const std::vector<double> zero(fig.w.size(), 0.0);
  const io::CsvTable before = w3::return_map_pairs(env, p, zero, ctx.seed, 910000);
  const io::CsvTable after = w3::return_map_pairs(env, p, fig.w, ctx.seed, 920000);
  ctx.writer->write_csv("return_map_before.csv", before);
  ctx.writer->write_csv("return_map_after.csv", after);
  const auto [fp_after, slope_after] = w3::fitted_fixed_point(after);
  io::Metrics& m = *ctx.metrics;
  auto& fpm = m.add("fixed_point_after", fp_after, "rad/s");
  fpm.note =
      "least-squares line through the after-learning return map (thesis: 1.0 rad/s, its "
      "robot's x_d; ours is x_d of our passive gait)";
  fpm.reference = xd;
  fpm.reference_source = "x_d";
  fpm.tolerance = p.tolerance * xd;
  m.add("return_map_slope_after", slope_after).thesis = 0.5;
}

// Table 5.7, learned row: the least-squares return map of the section state from noisy trials.
// Random disturbance torques D(t) (eq. 5.1) excite every direction of the section, as the
// robot's own imperfections do (the noise-free simulation keeps yaw exactly symmetric).
void report_learned_eigenvalues(RunContext& ctx, const w3::LearningParams& p,
                                const w3::SeedRun& fig) {
  const double xd = p.learner.learner.desired_rate;
  w3::EnvironmentOptions disturbed = w3::plain_options(p.robot);
  disturbed.disturbance_torque = p.table_disturbance;
  w3::Environment noisy(p.robot, disturbed, ctx.seed, 8);
  std::vector<analysis::Trial> trials;
  Rng pick(ctx.seed, 930000);
  for (int k = 0; k < p.table_trials; ++k) {
    const double rate = pick.uniform(0.5 * xd, 1.5 * xd);
    const w3::PolicyRun r =
        w3::run_policy(noisy, p, fig.w, rate, p.table_time, ctx.seed, 940000 + k);
    analysis::Trial t;
    for (const auto& c : r.crossings) t.push_back(c.state);
    if (!r.fell && t.size() >= 4) trials.push_back(std::move(t));
  }
  io::Metrics& m = *ctx.metrics;
  m.add("table_trials_used", static_cast<double>(trials.size()));
  try {
    analysis::ReturnMapFitOptions fo;
    fo.skip = 1;
    const auto b = analysis::bootstrap_eigenvalues(trials, fo, p.bootstrap, 0.95, ctx.seed,
                                                   ctx.threads, parallel::MpiWorld{});
    io::CsvTable eig{{"rank", "real", "imag", "modulus", "modulus_low", "modulus_high"}, {}};
    for (std::size_t k = 0; k < b.intervals.size(); ++k) {
      const auto& iv = b.intervals[k];
      eig.add_row({static_cast<double>(k), iv.estimate.real(), iv.estimate.imag(),
                   std::abs(iv.estimate), iv.modulus_low, iv.modulus_high});
    }
    ctx.writer->write_csv("eigenvalues_learned.csv", eig);
    auto& lam = m.add("learned_largest_eigenvalue_modulus", std::abs(b.intervals[0].estimate));
    lam.thesis = std::abs(std::complex<double>(0.74, 0.05));
    lam.note = "95% bootstrap interval [" + std::to_string(b.intervals[0].modulus_low) + ", " +
               std::to_string(b.intervals[0].modulus_high) + "]";
  } catch (const std::invalid_argument& e) {
    m.add("learned_largest_eigenvalue_modulus", kNaN).note = std::string("fit failed: ") + e.what();
  }
}

// learned_policy.json (with its provenance) and learned_value.json of the figure seed.
void write_learned(RunContext& ctx, const w3::LearningParams& p, const w3::SeedRun& fig) {
  w3::ToddlerPolicyFile f;
  f.params = p.learner.learner;
  f.w = fig.w;
  f.provenance = {{"experiment", "fig5-4"},
                  {"seed", ctx.seed * 1000},
                  {"steps", fig.cost.size()},
                  {"simulated_s", fig.simulated},
                  {"desired_rate", p.learner.learner.desired_rate},
                  {"version", std::string(kVersion) + " " + kGitDescribe}};
  ctx.writer->write_json("learned_policy.json", f.to_json());
  nlohmann::ordered_json value;
  value["v"] = fig.v;
  value["value_rate_max"] = p.learner.learner.value_rate_max;
  value["visits"] = fig.visits;
  ctx.writer->write_json("learned_value.json", value);
}

// Issue 13, item 4: the same learning with the cost of eq. 5.6 over the whole section state
// (LoopParams::section_cost): p is the main run's with section_cost_params, `runs` its seeds,
// reported beside the main run's.
w3::LearningParams section_cost_params(w3::LearningParams p, int seeds) {
  p.loop.section_cost = true;
  p.seeds = seeds;
  return p;
}

void report_section_cost(RunContext& ctx, const w3::LearningParams& p, const LevelOffSpec& level,
                         const std::vector<w3::SeedRun>& runs, const LearningTimes& main) {
  const int seeds = p.seeds;
  const LearningTimes t = learning_times(runs, level);
  io::Metrics& m = *ctx.metrics;
  m.add("section_cost_seeds", seeds);
  m.add("section_cost_seeds_converged", t.converged).reference = seeds;
  const auto beside_main = [&](const std::string& name, double value, const char* unit,
                               double main_value) -> io::Metric& {
    io::Metric& x = m.add(name, value, unit);
    x.reference = main_value;
    x.reference_source = "the roll-rate cost (the main run)";
    return x;
  };
  beside_main("section_cost_median_steps_to_converge", t.median_steps_to_converge, "steps",
              main.median_steps_to_converge);
  beside_main("section_cost_median_robot_minutes_to_converge", t.median_minutes_to_converge, "min",
              main.median_minutes_to_converge);
  beside_main("section_cost_median_robot_minutes_to_level_off", t.median_minutes_to_level_off,
              "min", main.median_minutes_to_level_off)
      .note =
      "learning with the cost of eq. 5.6 over the whole section state (yaw left out), timed to "
      "its own curve's level-off";
  std::vector<double> final_rate;
  for (const auto& r : runs) {
    for (auto it = r.checks.rbegin(); it != r.checks.rend(); ++it) {
      if (std::isfinite((*it)[1])) {
        final_rate.push_back((*it)[1]);
        break;
      }
    }
  }
  m.add("section_cost_median_last_fixed_point", median(final_rate), "rad/s").reference =
      p.learner.learner.desired_rate;
}

}  // namespace

void run_fig5_4(io::Config& config, RunContext& ctx) {
  w3::LearningParams p = w3::read_learning(config);
  const LevelOffSpec level = read_level_off(config.table("run"));
  const int section_cost_seeds =
      static_cast<int>(config.table("run").integer("section_cost_seeds", 0, 0, 1000));
  p.resume = ctx.resume;  // `gaitlab run --resume`
  ctx.parameters_read();
  if (p.measure_desired) p.learner.learner.desired_rate = w3::passive_desired_rate(p, ctx.seed);
  ctx.metrics->add("desired_rate", p.learner.learner.desired_rate, "rad/s").note =
      p.measure_desired ? "x_d: mean roll rate at the section, passive gait down passive_slope"
                        : "x_d from the config";

  // The main seeds and the section-state cost's, learned as one job.
  std::vector<SeedSet> sets{{p, ""}};
  if (section_cost_seeds > 0) {
    sets.push_back({section_cost_params(p, section_cost_seeds), "section-cost-"});
  }
  const auto learned = learn_seed_sets(sets, level, ctx, "fig5-4 learning steps");
  const std::vector<w3::SeedRun>& runs = learned[0];
  const LearningTimes times = report_steps_to_converge(ctx, p, level, runs);
  write_learning_curves(ctx, runs);
  if (section_cost_seeds > 0) report_section_cost(ctx, sets[1].params, level, learned[1], times);

  const w3::SeedRun& fig = runs[0];
  w3::Environment env(p.robot, w3::plain_options(p.robot), ctx.seed, 7);
  write_roll_from_standing(ctx, p, env, fig);
  write_policy_surface(ctx, p, fig);
  write_return_maps(ctx, p, env, fig);
  if (p.table_trials > 0) report_learned_eigenvalues(ctx, p, fig);
  write_learned(ctx, p, fig);

  // The checkpoints of a completed run are no longer needed.
  ctx.remove_checkpoints();
}

}  // namespace gaitlab::experiments
