#include "gaitlab/experiments/toddler_calibrate.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/SVD>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/io/progress.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/models/toddler/controllers.h"
#include "gaitlab/models/toddler/passive_gait.h"
#include "gaitlab/models/toddler/stability_trials.h"
#include "gaitlab/optimization/sampled_objective.h"
#include "gaitlab/optimization/search.h"
#include "gaitlab/parallel/distributed_map.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/util/random.h"
#include "gaitlab/util/short_number.h"
#include "gaitlab/version.h"
#include "toddler_calibrate_parameters.h"

namespace gaitlab::experiments {

namespace w3 = models::walker3d;
using calibration::FreeParameter;
using calibration::from_range;
using calibration::kStage1;
using calibration::kStage2;
using calibration::robot_at;
using calibration::Stage1;
using calibration::Stage2;

namespace {

// The thesis's targets with the agreement of issue 13 (the normalising scale of each residual).
struct Target {
  double value, tolerance;
};

struct Targets {
  Target frequency{0.8, 0.04};         // [Hz], 5%
  Target step_length{0.065, 0.0065};   // [m], 10%
  Target section_roll_rate{1.0, 0.1};  // x_d [rad/s], 10%
  Target psi{0.49, 0.02};              // [rad]
};

double squared(double residual, const Target& t) {
  const double r = (residual - t.value) / t.tolerance;
  return r * r;
}

// A gait's normalised squared residuals (frequency, step length, x_d); a gait that does not
// walk to the end costs 100 (ten tolerances), so the search leaves such robots.
double gait_cost(const w3::PassiveGait& g, const Targets& t) {
  if (g.walked == 0) return 100;
  return squared(g.frequency, t.frequency) + squared(g.step_length, t.step_length) +
         squared(g.section_roll_rate, t.section_roll_rate);
}

// The fit's own uncertainty (issue 13) about stage 1's optimum: the Jacobian J of the four
// normalised residuals (frequency, step length, x_d, ψ, each over its tolerance; the gait
// averaged over the starts) with respect to the seven parameters, each in units of its range,
// by central differences of ±h of the range. Its singular values say how many combinations of
// the parameters the targets determine (at most four of seven); the diagonal of the resolution
// matrix V_k V_kᵀ (k: singular values above 1e-3 of the largest) how well each parameter is
// determined (1 fully, 0 not at all); and 1/|J e_i| × range, the conditional 1σ of parameter i
// alone (the others held), is the change that raises the cost by one.
struct Identifiability {
  Eigen::MatrixXd jacobian;         // 4 × 7
  Eigen::VectorXd singular_values;  // descending
  int rank = 0;
  std::vector<double> resolution, conditional_sigma;  // per parameter; sigma in its unit
};

Identifiability stage1_identifiability(const w3::Params& base, const Stage1& free,
                                       std::span<const double> z, const w3::PassiveGaitSpec& gait,
                                       const Targets& t, int threads, double h = 0.02) {
  const auto residuals = [&](const w3::Params& p, const w3::PassiveGait& g) {
    if (g.walked == 0) throw std::runtime_error("toddler-calibrate: a perturbed robot stopped");
    Eigen::Vector4d r;
    r << (g.frequency - t.frequency.value) / t.frequency.tolerance,
        (g.step_length - t.step_length.value) / t.step_length.tolerance,
        (g.section_roll_rate - t.section_roll_rate.value) / t.section_roll_rate.tolerance,
        (p.tipping_roll() - t.psi.value) / t.psi.tolerance;
    return r;
  };
  const std::size_t n = free.size();
  Identifiability out;
  out.jacobian.resize(4, static_cast<Eigen::Index>(n));
  const w3::Params at = robot_at(base, free, z);
  std::vector<w3::Params> robots;  // parameter i up, then down
  for (std::size_t i = 0; i < n; ++i) {
    const FreeParameter& f = free[i];
    const double v = f.get(at, base), step = h * (f.hi - f.lo);
    robots.push_back(at);
    robots.push_back(at);
    f.set(robots[2 * i], v + step, base);
    f.set(robots[2 * i + 1], v - step, base);
  }
  // Every start of every perturbed robot, one job for the ranks and their threads.
  const std::size_t starts = gait.initial_rolls.size();
  const auto rows = parallel::distributed_map(
      robots.size() * starts, threads,
      [&](std::size_t k) {
        return w3::passive_start_to_row(
            w3::measure_passive_start(robots[k / starts], gait, gait.initial_rolls[k % starts]));
      },
      [](std::size_t) {}, parallel::MpiWorld{});
  const auto gait_of = [&](std::size_t robot) {
    std::vector<w3::PassiveGait> runs;
    for (std::size_t s = 0; s < starts; ++s) {
      runs.push_back(w3::passive_start_from_row(rows[robot * starts + s]));
    }
    return w3::combine_passive_starts(runs);
  };
  for (std::size_t i = 0; i < n; ++i) {
    out.jacobian.col(static_cast<Eigen::Index>(i)) =
        (residuals(robots[2 * i], gait_of(2 * i)) -
         residuals(robots[2 * i + 1], gait_of(2 * i + 1))) /
        (2 * h);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(out.jacobian, Eigen::ComputeFullV);
  out.singular_values = svd.singularValues();
  const double largest = out.singular_values(0);
  for (Eigen::Index k = 0; k < out.singular_values.size(); ++k) {
    out.rank += out.singular_values(k) > 1e-3 * largest ? 1 : 0;
  }
  const Eigen::MatrixXd vk = svd.matrixV().leftCols(out.rank);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    out.resolution.push_back(vk.row(c).squaredNorm());
    const double norm = out.jacobian.col(c).norm();
    out.conditional_sigma.push_back(norm > 0 ? (free[i].hi - free[i].lo) / norm
                                             : std::numeric_limits<double>::infinity());
  }
  return out;
}

// Stage 1's cost of one start: its gait's and ψ's.
double start_cost(const w3::PassiveGait& g, double psi, const Targets& t) {
  return gait_cost(g, t) + squared(psi, t.psi);
}

// A stage's search settings: evaluations, step (in the unbounded coordinates) and
// checkpoint_every, with these fallbacks.
optimization::SearchOptions read_search(io::Config& t, optimization::Method method,
                                        std::int64_t evaluations, double step,
                                        std::int64_t checkpoint_every) {
  optimization::SearchOptions o;
  o.method = method;
  o.max_evaluations = static_cast<std::uint64_t>(t.integer("evaluations", evaluations, 1, 1000000));
  o.step = t.number("step", step, io::Range::open(0, 3));
  o.checkpoint_every =
      static_cast<std::uint64_t>(t.integer("checkpoint_every", checkpoint_every, 1, 1000000));
  return o;
}

Target read_target(io::Config& t, const std::string& key, Target d) {
  d.value = t.number(key, d.value, io::Range::open(0, 10));
  d.tolerance = t.number(key + "_tolerance", d.tolerance, io::Range::open(0, 10));
  return d;
}

// Stage 2's targets (the thesis's; issue 13's agreement) and how they are measured.
struct LossTargets {
  Target passive_eigenvalue{0.88, 0.05};  // largest, passive down passive_slope (4.5, 5.7)
  double feedback_falls = 0.05;           // the thesis's gains stable: >= 38 of 40 walk on (5.3.2)
  double feedback_falls_scale = 0.05;     // the failed share's excess is scaled by this in the
                                          // cost; read with feedback_falls as its fallback
  double stand_roll = 0.03;               // released at rest below 1.25φ it comes to a stand (4.5)
  double walk_roll = 0.06;                // from 2φ it walks (4.5)
};

struct LossSpec {
  int trials = 20;               // per condition, from the same seeds every evaluation
  double duration = 15;          // [s] each
  int skip = 2;                  // first crossings left out of the fit
  double passive_slope = 0.027;  // [rad] (Table 5.7's passive row, Fig. 4-10)
  double rest_duration = 20;     // [s] of each release at rest
  int profile_points = 6;  // per loss, across its range, for the profile after the fit; 0: none
};

struct LossMeasures {
  double passive_eigenvalue = std::nan("");      // largest modulus, the thesis's pipeline
  int feedback_failed = 0, feedback_trials = 0;  // failed: fell, or stopped walking
  bool stands = false, walks = false;            // from rest at stand_roll, walk_roll
  w3::PassiveGait gait;                          // the stage-1 measures on the robot's own slope
};

// One stage-2 evaluation's simulations as one job (issue 15 item 4): the gait's starts, the two
// releases at rest, the passive trials down the ramp and the feedback trials on flat ground,
// each in the stream it had when they ran as separate batches, so the measures do not depend on
// the split. The ranks take them one at a time (parallel::shared_map), longest first: a fall
// ends a trial early, so fixed shares would leave one rank waiting.
LossMeasures measure_losses(const w3::Params& robot, const w3::EnvironmentOptions& env,
                            const LossSpec& s, const LossTargets& t,
                            const w3::PassiveGaitSpec& gait,
                            const control::FeedbackController::Params& feedback, std::uint64_t seed,
                            int threads) {
  w3::TrialSpec trials;
  trials.trials = s.trials;
  trials.duration = s.duration;
  trials.skip = s.skip;
  w3::Params ramp = robot;
  ramp.ramp_slope = s.passive_slope;
  w3::Params flat = robot;
  flat.ramp_slope = 0;
  const w3::ControllerFactory feedback_controller = [&] {
    return std::unique_ptr<w3::Controller>(new control::FeedbackController(feedback));
  };
  const std::size_t starts = gait.initial_rolls.size(), releases = 2;
  const auto n_trials = static_cast<std::size_t>(s.trials);
  const std::size_t first_passive = starts + releases, first_feedback = first_passive + n_trials;
  const auto job = [&](std::size_t k) -> parallel::Row {
    if (k < starts) {
      return w3::passive_start_to_row(
          w3::measure_passive_start(robot, gait, gait.initial_rolls[k]));
    }
    if (k < first_passive) {
      const double roll = k == starts ? t.stand_roll : t.walk_roll;
      return {double(w3::release_at_rest(ramp, env, roll, s.rest_duration, seed, 5000001).outcome)};
    }
    if (k < first_feedback) {
      return w3::trial_to_row(
          w3::run_trial(ramp, env, trials, w3::servos_at_zero, seed, 1000000, k - first_passive));
    }
    return w3::trial_to_row(
        w3::run_trial(flat, env, trials, feedback_controller, seed, 3000000, k - first_feedback));
  };
  const auto rows = parallel::shared_map(
      first_feedback + n_trials, threads, job, [](std::size_t) {}, parallel::MpiWorld{});

  LossMeasures out;
  std::vector<w3::PassiveGait> runs;
  for (std::size_t k = 0; k < starts; ++k) runs.push_back(w3::passive_start_from_row(rows[k]));
  out.gait = w3::combine_passive_starts(runs);
  using Outcome = w3::RestingStart::Outcome;
  out.stands = Outcome(int(rows[starts][0])) == Outcome::kStands;
  out.walks = Outcome(int(rows[starts + 1][0])) == Outcome::kWalks;
  std::vector<w3::TrialResult> passive, fb;
  for (std::size_t i = 0; i < n_trials; ++i) {
    passive.push_back(w3::trial_from_row(rows[first_passive + i]));
    fb.push_back(w3::trial_from_row(rows[first_feedback + i]));
  }
  try {
    out.passive_eigenvalue =
        std::abs(analysis::fit_linear_return_map(
                     w3::fittable_trials(passive, s.skip, &w3::TrialResult::sensed),
                     w3::thesis_fit_options(s.skip))
                     .eigenvalues[0]);
  } catch (const std::invalid_argument&) {
    // Too few crossings to fit: the eigenvalue stays NaN, which loss_cost charges.
  }
  out.feedback_trials = static_cast<int>(fb.size());
  // A trial that comes to a stand (too few crossings to fit) is no more stable walking than a
  // fall: a torque-limited servo can stop the robot as surely as tip it over.
  for (const auto& r : fb) out.feedback_failed += r.fell || !w3::fittable(r.sensed, s.skip) ? 1 : 0;
  return out;
}

// Stage 2's cost: the eigenvalue's and the gait's scaled squared residuals, the feedback
// controller's failed trials beyond those allowed (in units of feedback_falls_scale), 4 for each
// wrong outcome from rest, 100 for an eigenvalue that cannot be fitted or a gait that does not
// walk.
double loss_cost(const LossMeasures& m, const Targets& g, const LossTargets& t) {
  double c = std::isfinite(m.passive_eigenvalue)
                 ? squared(m.passive_eigenvalue, t.passive_eigenvalue)
                 : 100;
  const double fell = m.feedback_trials ? double(m.feedback_failed) / m.feedback_trials : 1;
  if (fell > t.feedback_falls) {
    c += std::pow((fell - t.feedback_falls) / t.feedback_falls_scale, 2);
  }
  c += (m.stands ? 0 : 4) + (m.walks ? 0 : 4);
  return c + gait_cost(m.gait, g);
}

// One point of stage 2's profile: a loss at `value`, the other losses at the fit.
struct ProfilePoint {
  std::size_t parameter = 0;  // index into stage 2's parameters
  double value = 0;           // in the parameter's unit
  bool fitted = false;        // the fit itself
  double cost = 0;
  LossMeasures measures;
};

// Stage 2's own uncertainty, and the trade-off its targets leave (issue 13): its cost along each
// loss over the whole range (`points` evenly spaced, ends included, and the fit), the other
// losses held at the fit, on the same trials as the fit (common random numbers). A flat profile
// says the targets leave that loss free; a point below the fit's cost says CMA-ES stopped short
// along it; the fewest feedback failures on any profile say whether one loss in its range could
// meet that target with the others as fitted.
std::vector<ProfilePoint> stage2_profile(
    const Stage2& free, const w3::Params& fitted, const w3::Params& base,
    const LossMeasures& at_fit, double fit_cost, int points,
    const std::function<LossMeasures(const w3::Params&)>& measure,
    const std::function<double(const LossMeasures&)>& cost, io::Progress& progress) {
  std::vector<ProfilePoint> out;
  for (std::size_t i = 0; i < free.size(); ++i) {
    const FreeParameter& f = free[i];
    const double v_fit = f.get(fitted, base);
    bool fit_placed = false;
    for (int j = 0; j < points; ++j) {
      const double v = f.lo + (f.hi - f.lo) * j / (points - 1);
      if (!fit_placed && v >= v_fit) {
        out.push_back({i, v_fit, true, fit_cost, at_fit});
        fit_placed = true;
        if (v == v_fit) continue;
      }
      w3::Params p = fitted;
      f.set(p, v, base);
      ProfilePoint point{i, v, false, 0, measure(p)};
      point.cost = cost(point.measures);
      out.push_back(point);
      progress.advance();
    }
    if (!fit_placed) out.push_back({i, v_fit, true, fit_cost, at_fit});
  }
  return out;
}

// `free` with the ranges of `config`'s table `path` ("stage1.ranges", "stage2.ranges"): each
// key a parameter's name, its value [lo, hi] in the parameter's unit (each within ±100, far
// beyond any of these parameters). A range must hold the start robot's value, and the robot
// must be valid at both of its ends; an error names the range's end and the [walker] keys the
// parameter sets.
template <std::size_t N>
std::array<FreeParameter, N> read_ranges(io::Config& config, const std::string& path,
                                         std::array<FreeParameter, N> free,
                                         const w3::Params& start) {
  for (FreeParameter& f : free) {
    const auto r =
        config.table(path).numbers(f.name, {f.lo, f.hi}, io::Range::closed(-100, 100), 2, 2);
    const double v = f.get(start, start);
    // Names the range's end `end` and the [walker] keys the parameter sets.
    const auto refuse = [&](int end, const std::string& need) {
      std::vector<std::string> keys{path + "." + f.name + "[" + std::to_string(end) + "]"};
      std::istringstream sets(f.sets);
      for (std::string key; sets >> key;) keys.push_back("walker." + key);
      config.require(false, need, keys);
    };
    if (!(r[0] <= v)) refuse(0, "at most the start robot's value " + short_number(v));
    if (!(r[1] >= v && r[1] > r[0])) {
      refuse(1, "at least the start robot's value " + short_number(v) + ", above [0]");
    }
    for (int end = 0; end < 2; ++end) {
      w3::Params p = start;
      f.set(p, r[end], start);
      try {
        p.validate();
      } catch (const std::invalid_argument& e) {
        refuse(end, std::string("a valid robot at the range's end (") + e.what() + ")");
      }
    }
    f.lo = r[0];
    f.hi = r[1];
  }
  return free;
}
}  // namespace

void run_toddler_calibrate(io::Config& config, RunContext& ctx) {
  const w3::Params base = w3::read_walker(config.table("walker"), w3::toddler());
  io::Config& gait_table = config.table("gait");
  w3::PassiveGaitSpec gait;
  gait.duration = gait_table.number("duration", gait.duration, io::Range::open(2, 1e3));
  gait.window = gait_table.number("window", gait.window, io::Range::open(1, gait.duration));
  gait.initial_rolls =
      gait_table.numbers("initial_rolls", gait.initial_rolls, io::Range::open(0, 0.5), 1);
  io::Config& target_table = config.table("targets");
  Targets targets;
  targets.frequency = read_target(target_table, "step_frequency", targets.frequency);
  targets.step_length = read_target(target_table, "step_length", targets.step_length);
  targets.section_roll_rate =
      read_target(target_table, "section_roll_rate", targets.section_roll_rate);
  targets.psi = read_target(target_table, "psi", targets.psi);
  io::Config& stage1 = config.table("stage1");
  optimization::SearchOptions options =
      read_search(stage1, optimization::Method::kSimplex, 300, 0.3, 10);
  options.stop_after =
      static_cast<std::uint64_t>(stage1.integer("stop_after_evaluations", 0, 0, 1000000));
  const Stage1 stage1_free = read_ranges(config, "stage1.ranges", kStage1, base);
  // Restarts: fresh simplexes from the best point (optimization::SearchOptions::restarts).
  options.restarts = static_cast<int>(stage1.integer("restarts", 0, 0, 100));
  options.restart_step = stage1.number("restart_step", 0.1, io::Range::open(0, 3));
  LossTargets loss_targets;
  loss_targets.passive_eigenvalue =
      read_target(target_table, "passive_eigenvalue", loss_targets.passive_eigenvalue);
  loss_targets.feedback_falls =
      target_table.number("feedback_falls", loss_targets.feedback_falls, io::Range::open(0, 1));
  loss_targets.feedback_falls_scale = target_table.number(
      "feedback_falls_scale", loss_targets.feedback_falls, io::Range::open(0, 1));
  loss_targets.stand_roll =
      target_table.number("stand_roll", loss_targets.stand_roll, io::Range::open(0, 0.5));
  loss_targets.walk_roll = target_table.number("walk_roll", loss_targets.walk_roll,
                                               io::Range::open(loss_targets.stand_roll, 0.5));
  io::Config& stage2 = config.table("stage2");
  const Stage2 stage2_free = read_ranges(config, "stage2.ranges", kStage2, base);
  LossSpec loss;
  loss.trials = static_cast<int>(stage2.integer("trials", loss.trials, 3, 10000));
  loss.duration = stage2.number("duration", loss.duration, io::Range::open(2, 1e3));
  loss.skip = static_cast<int>(stage2.integer("skip", loss.skip, 0, 100));
  loss.passive_slope =
      stage2.number("passive_slope", loss.passive_slope, io::Range::open(-0.2, 0.2));
  loss.rest_duration = stage2.number("rest_duration", loss.rest_duration, io::Range::open(5, 1e3));
  loss.profile_points =
      static_cast<int>(stage2.integer("profile_points", loss.profile_points, 0, 100));
  stage2.require(loss.profile_points != 1, "0 (no profile) or 2 to 100 (the range's ends and more)",
                 {"profile_points"});
  optimization::SearchOptions options2 =
      read_search(stage2, optimization::Method::kCmaes, 64, 0.5, 8);
  const w3::EnvironmentOptions env =
      w3::read_environment(config.table("environment"), base.timestep);
  const auto feedback = w3::read_feedback(config.table("feedback"));
  ctx.parameters_read();

  std::vector<double> z0;
  for (const auto& f : stage1_free) z0.push_back(from_range(f, f.get(base, base)));
  const auto cost = [&](std::span<const double> z, std::size_t i) {
    const w3::Params p = robot_at(base, stage1_free, z);
    return start_cost(w3::measure_passive_start(p, gait, gait.initial_rolls[i]), p.tipping_roll(),
                      targets);
  };
  optimization::SampledObjective J(gait.initial_rolls.size(), cost, ctx.threads);
  options.seed = ctx.seed;
  // Each stage's checkpoint, for --resume; a completed fit removes them.
  const std::filesystem::path checkpoints = ctx.writer->destination().string() + ".checkpoint";
  options.checkpoint = checkpoints / "stage1.json";
  options.resume = ctx.resume;
  io::Progress progress("toddler-calibrate stage 1",
                        options.max_evaluations * static_cast<std::size_t>(1 + options.restarts));
  options.on_evaluation = [&](std::uint64_t) { progress.advance(); };
  const double initial_cost = J(z0);
  // stage1.stop_after_evaluations counts the evaluations of every search, in order.
  const auto stop_error = [](std::uint64_t used) {
    return std::runtime_error(
        "toddler-calibrate: stopped after " + std::to_string(used) +
        " evaluations (stage1.stop_after_evaluations); continue with --resume");
  };
  const auto stop_left = [&](std::uint64_t used) -> std::uint64_t {
    if (options.stop_after == 0) return 0;
    if (used >= options.stop_after) throw stop_error(used);
    return options.stop_after - used;
  };
  const optimization::SearchResult r = optimization::minimize(J, z0, options);
  if (r.interrupted) throw stop_error(r.evaluations);

  // Stage 2 from stage 1's robot: the losses, by CMA-ES on the same trials every evaluation
  // (common random numbers). Each evaluation's simulations are shared between the ranks and their
  // threads (measure_losses).
  const w3::Params geometry = robot_at(base, stage1_free, r.best_w);
  const Identifiability id =
      stage1_identifiability(base, stage1_free, r.best_w, gait, targets, ctx.threads);
  std::vector<double> z2;
  for (const auto& f : stage2_free) z2.push_back(from_range(f, f.get(geometry, base)));
  const auto measure = [&](const w3::Params& p) {
    return measure_losses(p, env, loss, loss_targets, gait, feedback, ctx.seed, ctx.threads);
  };
  const auto cost2 = [&](const LossMeasures& m) { return loss_cost(m, targets, loss_targets); };
  const optimization::Objective J2 = [&](std::span<const double> z) {
    return cost2(measure(robot_at(geometry, stage2_free, z)));
  };
  options2.seed = splitmix64(ctx.seed ^ 0x57a6e2ULL);
  options2.checkpoint = checkpoints / "stage2.json";
  options2.resume = ctx.resume;
  options2.stop_after = stop_left(r.evaluations);
  io::Progress progress2("toddler-calibrate stage 2", options2.max_evaluations);
  options2.on_evaluation = [&](std::uint64_t) { progress2.advance(); };
  const LossMeasures losses_before = measure(geometry);
  const double initial_cost2 = cost2(losses_before);
  const optimization::SearchResult r2 = optimization::minimize(J2, z2, options2);
  if (r2.interrupted) {
    throw std::runtime_error("toddler-calibrate: stopped in stage 2 after " +
                             std::to_string(r2.evaluations) +
                             " evaluations (stage1.stop_after_evaluations counts both stages); "
                             "continue with --resume");
  }

  // The fitted robot, its gait measured on every start, and each target's residual.
  const w3::Params fitted = robot_at(geometry, stage2_free, r2.best_w);
  const LossMeasures losses_after = measure(fitted);
  const double fit_cost = cost2(losses_after);
  io::Progress progress3("toddler-calibrate stage 2 profile",
                         stage2_free.size() * static_cast<std::size_t>(loss.profile_points));
  const std::vector<ProfilePoint> profile =
      loss.profile_points == 0 ? std::vector<ProfilePoint>{}
                               : stage2_profile(stage2_free, fitted, base, losses_after, fit_cost,
                                                loss.profile_points, measure, cost2, progress3);
  const w3::PassiveGait before =
      w3::measure_passive_gait(base, gait, ctx.threads, parallel::MpiWorld{});
  const w3::PassiveGait after = losses_after.gait;
  io::Metrics& m = *ctx.metrics;
  m.add("stage1_evaluations", static_cast<double>(r.evaluations)).note =
      "downhill simplex evaluations, each " + std::to_string(gait.initial_rolls.size()) +
      " starts of " + short_number(gait.duration) + " s";
  m.add("stage1_initial_cost", initial_cost).note =
      "mean over the starts of Σ ((measure − thesis)/tolerance)², the default robot";
  m.add("stage1_final_cost", r.best_cost);
  for (std::size_t k = 0; k < r.restart_best_costs.size(); ++k) {
    m.add("stage1_restart_" + std::to_string(k + 1) + "_cost", r.restart_best_costs[k]).note =
        "the best cost after this restart of the simplex from the best point";
  }
  // How the ranks and threads shared stage 1 (these two depend on their count).
  m.add("parallel_stage1_starts_run", static_cast<double>(J.scenarios_run())).note =
      "gait starts simulated in stage 1 over all ranks, with those run ahead in idle slots for "
      "the simplex's next candidates";
  m.add("parallel_stage1_starts_prefetched_used", static_cast<double>(J.prefetched_used())).note =
      "of the starts run ahead, those a later evaluation used";
  m.add("stage1_replayed", static_cast<double>(r.replayed)).note =
      "evaluations answered from the checkpoint log (with --resume)";
  const auto report = [&](const std::string& key, double was, double now, const Target& t,
                          const char* unit, const std::string& what) {
    m.add(key + "_default", was, unit).note = what + ", the default robot";
    auto& fit = m.add(key, now, unit);
    fit.thesis = t.value;
    fit.tolerance = t.tolerance;
    fit.note = what + ", the fitted robot";
  };
  report("step_frequency", before.frequency, after.frequency, targets.frequency, "Hz",
         "passive roll cycles per second down " + short_number(base.ramp_slope) + " rad");
  report("step_length", before.step_length, after.step_length, targets.step_length, "m",
         "forward distance per footfall");
  report("section_roll_rate", before.section_roll_rate, after.section_roll_rate,
         targets.section_roll_rate, "rad/s", "x_d, θ̇_roll at the section");
  report("psi", base.tipping_roll(), fitted.tipping_roll(), targets.psi, "rad",
         "ψ, the centre of mass above the outer edge");
  m.add("starts_walked", static_cast<double>(after.walked)).note =
      "of " + std::to_string(after.starts) + " starts, the fitted robot walking at the end";
  m.add("starts_walked_default", static_cast<double>(before.walked));
  m.add("stage2_evaluations", static_cast<double>(r2.evaluations)).note =
      "CMA-ES evaluations, each " + std::to_string(loss.trials) + " passive and " +
      std::to_string(loss.trials) + " feedback trials of " + short_number(loss.duration) +
      " s (the same seeds every time), two releases at rest and the gait";
  m.add("stage2_initial_cost", initial_cost2).note = "stage 1's robot";
  m.add("stage2_final_cost", r2.best_cost);
  m.add("stage2_replayed", static_cast<double>(r2.replayed));
  const auto stage2_report = [&](const std::string& key, double was, double now,
                                 std::optional<double> thesis, std::optional<double> tolerance,
                                 const std::string& what) {
    m.add(key + "_stage1", was).note = what + ", stage 1's robot";
    auto& fit = m.add(key, now);
    fit.thesis = thesis;
    fit.tolerance = tolerance;
    fit.note = what + ", the fitted robot";
  };
  stage2_report("passive_largest_eigenvalue", losses_before.passive_eigenvalue,
                losses_after.passive_eigenvalue, loss_targets.passive_eigenvalue.value,
                loss_targets.passive_eigenvalue.tolerance,
                "the thesis's pipeline (filtered sensors, equilibrium per trial), " +
                    std::to_string(loss.trials) + " passive trials down " +
                    short_number(loss.passive_slope) + " rad");
  stage2_report("feedback_trials_failed", losses_before.feedback_failed,
                losses_after.feedback_failed, std::nullopt, std::nullopt,
                "of " + std::to_string(loss.trials) +
                    " trials of the feedback controller (thesis gains) on flat ground, those "
                    "that fell or came to a stand; thesis: stable");
  stage2_report("stands_from_rest", losses_before.stands, losses_after.stands, 1.0, 0.0,
                "1 if released at rest at " + short_number(loss_targets.stand_roll) +
                    " rad (below 1.25φ) down the ramp it comes to a stand");
  stage2_report("walks_from_rest", losses_before.walks, losses_after.walks, 1.0, 0.0,
                "1 if released at rest at " + short_number(loss_targets.walk_roll) +
                    " rad (2φ) down the ramp it walks");
  m.add("mpi_ranks", parallel::mpi_size());

  // Stage 2's profile (stage2_profile): per loss, how far the cost rises over its range, the
  // values within one of the fit's cost, and the cheapest value.
  if (!profile.empty()) {
    io::CsvTable prof{
        {"parameter", "value", "fitted", "cost", "passive_eigenvalue", "feedback_failed", "stands",
         "walks", "step_frequency", "step_length", "section_roll_rate"},
        {}};
    int cheaper = 0, fewest_failed = losses_after.feedback_failed;
    for (std::size_t i = 0; i < stage2_free.size(); ++i) {
      constexpr double inf = std::numeric_limits<double>::infinity();
      double rise = 0, low = inf, high = -inf, best = 0, best_cost = inf;
      for (const ProfilePoint& q : profile) {
        if (q.parameter != i) continue;
        const LossMeasures& lm = q.measures;
        prof.add_row({double(i), q.value, double(q.fitted), q.cost, lm.passive_eigenvalue,
                      double(lm.feedback_failed), double(lm.stands), double(lm.walks),
                      lm.gait.frequency, lm.gait.step_length, lm.gait.section_roll_rate});
        rise = std::max(rise, q.cost - fit_cost);
        if (q.cost <= fit_cost + 1) low = std::min(low, q.value), high = std::max(high, q.value);
        if (q.cost < best_cost) best_cost = q.cost, best = q.value;
        cheaper += q.cost < fit_cost ? 1 : 0;
        fewest_failed = std::min(fewest_failed, lm.feedback_failed);
      }
      const std::string key = std::string("stage2_profile_") + stage2_free[i].name;
      m.add(key + "_rise", rise).note =
          "the most stage 2's cost rises over this loss's range, the other losses at the fit "
          "(near 0: its targets leave it free)";
      m.add(key + "_low", low, stage2_free[i].unit).note =
          "the smallest value on the profile (" + std::to_string(loss.profile_points) +
          " across the range, and the fit) whose cost is within 1 of the fit's";
      m.add(key + "_high", high, stage2_free[i].unit).note = "the largest such value";
      m.add(key + "_best", best, stage2_free[i].unit).note = "the cheapest value on the profile";
    }
    m.add("stage2_profile_cheaper_points", cheaper).note =
        "profile points cheaper than the fit (0: the fit is the least along every loss)";
    m.add("stage2_profile_fewest_feedback_failed", fewest_failed).note =
        "the fewest failed feedback trials at any profile point (of " +
        std::to_string(loss.trials) + "; the target allows " +
        short_number(loss_targets.feedback_falls * loss.trials) + ")";
    ctx.writer->write_csv("profile.csv", prof);
  }

  // The fitted values, and a [walker] table that any Toddler experiment reads.
  io::CsvTable params{{"index", "default", "fitted", "low", "high"}, {}};
  std::string toml = "# toddler-calibrate (geometry and masses, then losses), " +
                     std::string(kGitDescribe) + ", seed " + std::to_string(ctx.seed) +
                     ", final costs " + short_number(r.best_cost) + " and " +
                     short_number(r2.best_cost) + "\n[walker]\n";
  std::vector<FreeParameter> all(stage1_free.begin(), stage1_free.end());
  all.insert(all.end(), stage2_free.begin(), stage2_free.end());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const FreeParameter& f = all[i];
    const double v = f.get(fitted, base);
    params.add_row({double(i), f.get(base, base), v, f.lo, f.hi});
    m.add(std::string("fitted_") + f.name, v, f.unit).note =
        std::string("range [") + short_number(f.lo) + ", " + short_number(f.hi) + "], default " +
        short_number(f.get(base, base));
  }
  m.add("fitted_leg_inertia_of_bound", fitted.leg_inertia_roll / fitted.leg_roll_inertia_bound())
      .note =
      "the legs' roll inertia as a share of the most their mass and centre of mass allow on "
      "their frame (all the mass at its two ends; Params::leg_roll_inertia_bound)";
  // Stage 1's identifiability: what its four targets determine of its seven parameters.
  io::CsvTable jac{{"parameter", "frequency", "step_length", "section_roll_rate", "psi",
                    "resolution", "conditional_sigma"},
                   {}};
  for (std::size_t i = 0; i < stage1_free.size(); ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    jac.add_row({double(i), id.jacobian(0, c), id.jacobian(1, c), id.jacobian(2, c),
                 id.jacobian(3, c), id.resolution[i], id.conditional_sigma[i]});
    const std::string name = std::string("fitted_") + stage1_free[i].name;
    m.add(name + "_resolution", id.resolution[i]).note =
        "diagonal of the resolution matrix of stage 1's targets: 1 determined, 0 not";
    m.add(name + "_conditional_sigma", id.conditional_sigma[i], stage1_free[i].unit).note =
        "the change of this parameter alone (the others held) that raises stage 1's cost by one";
  }
  ctx.writer->write_csv("jacobian.csv", jac);
  m.add("stage1_identified_combinations", id.rank).note =
      "singular values of the residuals' Jacobian above 1e-3 of the largest (of 4 targets, 7 "
      "parameters): the parameter combinations the targets determine";
  for (Eigen::Index k = 0; k < id.singular_values.size(); ++k) {
    m.add("stage1_singular_value_" + std::to_string(k), id.singular_values(k));
  }

  // Every [walker] key the fitted parameters set (the mass split sets two, the inertia three).
  const std::pair<const char*, double w3::Params::*> keys[] = {
      {"frontal_radius", &w3::Params::frontal_radius},
      {"sagittal_radius", &w3::Params::sagittal_radius},
      {"foot_outer_lateral", &w3::Params::foot_outer_lateral},
      {"leg_mass", &w3::Params::leg_mass},
      {"computer_mass", &w3::Params::computer_mass},
      {"leg_com_below_hip", &w3::Params::leg_com_below_hip},
      {"computer_com_below_hip", &w3::Params::computer_com_below_hip},
      {"leg_inertia_roll", &w3::Params::leg_inertia_roll},
      {"leg_inertia_pitch", &w3::Params::leg_inertia_pitch},
      {"leg_inertia_yaw", &w3::Params::leg_inertia_yaw},
      {"servo_kd", &w3::Params::servo_kd},
      {"rolling_friction", &w3::Params::rolling_friction},
      {"hip_damping", &w3::Params::hip_damping},
      {"sole_time_constant", &w3::Params::sole_time_constant}};
  for (const auto& [key, field] : keys)
    toml += std::string(key) + " = " + short_number(fitted.*field) + "\n";
  toml += "contact_condim = " + std::to_string(fitted.contact_condim) + "\n";
  ctx.writer->write_csv("parameters.csv", params);
  ctx.writer->write_text("calibrated_walker.toml", toml);
  io::CsvTable curve{{"stage", "evaluation", "cost", "best_cost"}, {}};
  for (std::size_t k = 0; k < r.costs.size(); ++k) {
    curve.add_row({1, double(k + 1), r.costs[k], r.best_so_far[k]});
  }
  for (std::size_t k = 0; k < r2.costs.size(); ++k) {
    curve.add_row({2, double(k + 1), r2.costs[k], r2.best_so_far[k]});
  }
  ctx.writer->write_csv("convergence.csv", curve);
  std::error_code ignored;
  std::filesystem::remove_all(checkpoints, ignored);
}

}  // namespace gaitlab::experiments
