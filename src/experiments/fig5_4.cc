#include "gaitlab/experiments/fig5_4.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/control/learning_curve.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/models/toddler/policy.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/util/median.h"
#include "gaitlab/util/random.h"
#include "gaitlab/util/short_number.h"
#include "gaitlab/version.h"

namespace gaitlab::experiments {

namespace w3 = models::walker3d;
using control::ToddlerLearner;
using control::ToddlerLearnerParams;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The thesis's measure of learning time (issue 13): every seed learns `steps` steps (past
// convergence) and its learning curve's level-off is timed in robot time.
struct LevelOffSpec {
  int steps = 0;  // > 0: every seed learns this many steps, no stop at convergence
  control::LevelOffRule rule;
};

LevelOffSpec read_level_off(io::Config& run) {
  LevelOffSpec s;
  s.steps = static_cast<int>(run.integer("level_steps", s.steps, 0, 10000000));
  s.rule.window = static_cast<int>(run.integer("level_window", s.rule.window, 1, 100000));
  s.rule.final_fraction =
      run.number("level_final_fraction", s.rule.final_fraction, io::Range{0, 1, false, true});
  s.rule.tolerance = run.number("level_tolerance", s.rule.tolerance, io::Range::at_least(0));
  return s;
}

// Every rank's SeedRuns of its block shared with every rank (records, w, v and visit counts, as
// JSON text: doubles round-trip exactly).
void share_seed_runs(const parallel::MpiWorld& world, int seeds, std::vector<w3::SeedRun>& runs) {
  const parallel::Block mine = parallel::block_of(seeds, world.rank(), world.size());
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = mine.begin; i < mine.end; ++i) {
    out.push_back({{"record", w3::seed_run_to_json(runs[i])},
                   {"w", runs[i].w},
                   {"v", runs[i].v},
                   {"visits", runs[i].visits}});
  }
  const auto texts = world.all_gather_text(out.dump());
  for (int r = 0; r < world.size(); ++r) {
    const parallel::Block b = parallel::block_of(seeds, r, world.size());
    const auto in = nlohmann::json::parse(texts[r]);
    for (std::size_t i = b.begin; i < b.end; ++i) {
      const auto& j = in.at(i - b.begin);
      w3::seed_run_from_json(j.at("record"), runs[i]);
      runs[i].w = j.at("w").get<std::vector<double>>();
      runs[i].v = j.at("v").get<std::vector<double>>();
      runs[i].visits = j.at("visits").get<std::vector<std::int64_t>>();
    }
  }
}

// The steps seed i learns, and whether it stops at convergence: the figure seed (0) learns
// figure_steps in full; with level_steps > 0 every seed learns at least that many (the level-off
// needs the curve past convergence), otherwise the others stop at convergence or max_steps.
std::pair<int, bool> seed_steps(const w3::LearningParams& p, const LevelOffSpec& level,
                                std::size_t i) {
  if (i == 0) return {std::max(p.figure_steps, level.steps), false};
  if (level.steps > 0) return {level.steps, false};
  return {p.max_steps, true};
}

// Learning from a blank slate, one seed per index, in parallel (one MuJoCo data per thread and
// environment); seed_steps says how long each learns. Under mpirun
// each rank learns its block of the seeds and every rank then holds all of them. Only rank 0
// keeps checkpoints (its own seeds'); on --resume the other ranks' seeds learn afresh, to the
// same result, since each seed's learning depends on its seed alone.
std::vector<w3::SeedRun> learn_all_seeds(const w3::LearningParams& p, const LevelOffSpec& level,
                                         RunContext& ctx) {
  const parallel::MpiWorld world;
  const parallel::Block mine = parallel::block_of(p.seeds, world.rank(), world.size());
  std::vector<w3::SeedRun> runs(p.seeds);
  std::size_t total_steps = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(p.seeds); ++i) {
    total_steps += static_cast<std::size_t>(seed_steps(p, level, i).first);
  }
  io::Progress progress("fig5-4 learning steps", total_steps);
  const std::string settings = ctx.settings_text({"run.interrupt_after_trials"});
  parallel::parallel_for(mine.size(), ctx.threads, [&](std::size_t k) {
    const std::size_t i = mine.begin + k;
    ToddlerLearnerParams q = p.learner;
    q.learner.seed = ctx.seed * 1000 + i;
    ToddlerLearner learner(q);
    const auto [steps, stop_at_convergence] = seed_steps(p, level, i);
    const std::string checkpoint =
        world.rank() == 0 ? ctx.checkpoint_path("seed-" + std::to_string(i) + ".json") : "";
    runs[i] = w3::learn_seed(p, q.learner.seed, learner, steps, stop_at_convergence,
                             {checkpoint, settings}, &progress);
  });
  if (world.size() > 1) share_seed_runs(world, p.seeds, runs);
  return runs;
}

// steps_to_converge.csv and the metrics of learning time over the seeds: today's convergence
// criterion in steps, and the thesis's measure, robot time until the learning curve levels off.
void report_steps_to_converge(RunContext& ctx, const w3::LearningParams& p,
                              const LevelOffSpec& level, const std::vector<w3::SeedRun>& runs) {
  io::Metrics& m = *ctx.metrics;
  io::CsvTable steps{{"seed_index", "seed", "steps_to_converge", "steps_run", "trials", "falls",
                      "simulated_s", "robot_s", "steps_to_level_off", "robot_s_to_level_off"},
                     {}};
  std::vector<double> converged, converged_minutes, level_steps, level_minutes;
  int all = 0, levelled = 0;
  const auto minutes_at = [](const w3::SeedRun& r, int step) {
    return step > 0 ? r.robot_time[static_cast<std::size_t>(step) - 1] / 60 : kNaN;
  };
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < p.seeds; ++i) {
    const auto& r = runs[i];
    const double at = r.converged_at < 0 ? kNaN : r.converged_at;
    const control::LevelOff lo =
        level.steps > 0 ? control::level_off(r.cost, level.rule) : control::LevelOff{};
    const double lo_step = lo.step < 0 ? kNaN : lo.step;
    steps.add_row({static_cast<double>(i), static_cast<double>(ctx.seed * 1000 + i), at,
                   static_cast<double>(r.cost.size()), static_cast<double>(r.trials),
                   static_cast<double>(r.falls), r.simulated, r.robot_clock, lo_step,
                   60 * minutes_at(r, lo.step)});
    converged.push_back(r.converged_at < 0 ? inf : r.converged_at);
    converged_minutes.push_back(r.converged_at < 0 ? inf : minutes_at(r, r.converged_at));
    all += r.converged_at >= 0;
    m.add("steps_to_converge_seed_" + std::to_string(i), at, "steps");
    if (level.steps > 0) {
      level_steps.push_back(lo.step < 0 ? inf : lo.step);
      level_minutes.push_back(lo.step < 0 ? inf : minutes_at(r, lo.step));
      levelled += lo.step >= 0;
      m.add("steps_to_level_off_seed_" + std::to_string(i), lo_step, "steps");
      m.add("robot_minutes_to_level_off_seed_" + std::to_string(i), minutes_at(r, lo.step), "min");
    }
  }
  ctx.writer->write_csv("steps_to_converge.csv", steps);
  auto& med = m.add("median_steps_to_converge", median(converged), "steps");
  med.note =
      "first of confirm_checks consecutive evaluations (every check_every steps) whose fixed "
      "point is within tolerance of x_d, still walking; not the thesis's measure (its 960 steps "
      "are robot time to the level-off: median_steps_to_level_off)";
  m.add("median_robot_minutes_to_converge", median(converged_minutes), "min").note =
      "robot time (learning, falls, evaluation walks, reset_time per trial) to the step above";
  m.add("seeds_converged", all).reference = p.seeds;
  m.add("seeds", p.seeds);
  if (level.steps == 0) return;
  const std::string rule = "the trailing " + std::to_string(level.rule.window) +
                           "-step average of the per-step cost first comes within " +
                           short_number(100 * level.rule.tolerance) +
                           "% above its final level (the mean of the last " +
                           short_number(100 * level.rule.final_fraction) + "% of " +
                           std::to_string(level.steps) + " steps)";
  auto& ls = m.add("median_steps_to_level_off", median(level_steps), "steps");
  ls.thesis = 960;
  ls.note = "learning curve levelled off: " + rule;
  const double minutes = median(level_minutes);
  auto& lm = m.add("median_robot_minutes_to_level_off", minutes, "min");
  lm.thesis = 20;
  lm.note =
      "robot time (learning with D(t), falls, evaluation walks, reset_time per trial) to "
      "the level-off; thesis: within 20 minutes on the robot";
  auto& ratio = m.add("level_off_time_log2_ratio", std::log2(minutes / 20));
  ratio.thesis = 0;
  ratio.tolerance = 1;
  ratio.note =
      "log2(median robot minutes to level off / the thesis's 20): issue 13's target is "
      "within a factor of 2";
  m.add("seeds_levelled_off", levelled).reference = p.seeds;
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
    const auto b =
        analysis::bootstrap_eigenvalues(trials, fo, p.bootstrap, 0.95, ctx.seed, ctx.threads);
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

}  // namespace

void run_fig5_4(io::Config& config, RunContext& ctx) {
  w3::LearningParams p = w3::read_learning(config);
  const LevelOffSpec level = read_level_off(config.table("run"));
  p.resume = ctx.resume;  // `gaitlab run --resume`
  ctx.parameters_read();
  if (p.measure_desired) p.learner.learner.desired_rate = w3::passive_desired_rate(p, ctx.seed);
  ctx.metrics->add("desired_rate", p.learner.learner.desired_rate, "rad/s").note =
      p.measure_desired ? "x_d: mean roll rate at the section, passive gait down passive_slope"
                        : "x_d from the config";

  const std::vector<w3::SeedRun> runs = learn_all_seeds(p, level, ctx);
  report_steps_to_converge(ctx, p, level, runs);
  write_learning_curves(ctx, runs);

  const w3::SeedRun& fig = runs[0];
  w3::Environment env(p.robot, w3::plain_options(p.robot), ctx.seed, 7);
  write_roll_from_standing(ctx, p, env, fig);
  write_policy_surface(ctx, p, fig);
  write_return_maps(ctx, p, env, fig);
  if (p.table_trials > 0) report_learned_eigenvalues(ctx, p, fig);
  write_learned(ctx, p, fig);

  // The checkpoints of a completed run are no longer needed.
  std::error_code ignored;
  std::filesystem::remove_all(std::filesystem::path(ctx.checkpoint_path("x")).parent_path(),
                              ignored);
}

}  // namespace gaitlab::experiments
