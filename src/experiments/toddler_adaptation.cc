#include "gaitlab/experiments/toddler_adaptation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "gaitlab/models/toddler/config.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/util/median.h"
#include "gaitlab/util/short_number.h"

namespace gaitlab::experiments {

namespace w3 = models::walker3d;
using control::ToddlerLearner;
using control::ToddlerLearnerParams;

namespace {

/// Moves the mechanical state (and clock) of `from` into `to`, a walker of the same structure
/// with other parameters (slope, friction): the world changes under the walking robot.
void transfer_state(w3::Environment& from, w3::Environment& to) {
  to.reset(0, 0);
  const mjModel* m = from.walker().model().get();
  const mjData* a = from.walker().data().get();
  mjData* b = to.walker().data().get();
  std::copy(a->qpos, a->qpos + m->nq, b->qpos);
  std::copy(a->qvel, a->qvel + m->nv, b->qvel);
  std::copy(a->qacc_warmstart, a->qacc_warmstart + m->nv, b->qacc_warmstart);
  std::copy(a->act, a->act + m->na, b->act);
  std::copy(a->ctrl, a->ctrl + m->nu, b->ctrl);
  b->time = a->time;
  to.walker().copy_servo_states(from.walker());
  to.walker().data().forward();
}

/// One walk of a learned policy through a change of the world at t_change.
struct ChangeWalk {
  std::vector<std::array<double, 2>> crossings;  // (time, true roll rate) at each crossing
  bool fell = false;
  int crossings_before = 0;  // crossings before the change
  bool walking_at_end = false;
};

// The change is abrupt (ramp_time 0: the robot's state moves into a walker of the changed world)
// or, for a slope, slow: the ground tilts linearly from the robot's slope to changed.ramp_slope
// over ramp_time from t_change (Walker::set_ramp_slope every 50 ms).
ChangeWalk walk_through_change(const w3::LearningParams& p, const w3::Params& changed,
                               double ramp_time, std::span<const double> w,
                               std::span<const double> v, bool learn, double t_change, double t_end,
                               std::uint64_t seed, std::uint64_t stream) {
  ToddlerLearnerParams q = p.learner;
  q.learn = learn;
  q.learner.seed = seed * 7919 + stream;
  // Walking on, never reset: the learner only updates at its crossings.
  q.reset_period = std::numeric_limits<double>::max();
  q.detector.max_step_time = std::numeric_limits<double>::max();
  q.detector.still_time = std::numeric_limits<double>::max();
  ToddlerLearner learner(q);
  learner.core().set_w(w);
  learner.core().set_v(v);
  w3::LearnerLoop loop(learner, p.loop, seed);
  w3::Environment before(p.robot, w3::plain_options(p.robot), seed, 2);
  w3::Environment after(changed, w3::plain_options(changed), seed, 3);
  const double xd = p.learner.learner.desired_rate;
  const double estimate = loop.begin_trial(w3::kEvalStream + 500000 + stream, xd);
  before.reset(0, xd);
  learner.start_trial(0, estimate);
  ChangeWalk out;
  std::optional<control::VelocityController> sagittal;
  w3::Controller* robot_controller = w3::with_sagittal(p, loop, sagittal);
  out.fell = !before.run(t_change, robot_controller);
  out.crossings_before = static_cast<int>(before.crossings().size());
  if (ramp_time > 0) {
    const double from = p.robot.ramp_slope, to = changed.ramp_slope, dt = 0.05;
    for (double t = 0; !out.fell && t < ramp_time - 1e-9; t += dt) {
      before.walker().set_ramp_slope(from + (to - from) * std::min(1.0, (t + dt) / ramp_time));
      out.fell = !before.run(dt, robot_controller);
    }
    if (!out.fell) out.fell = !before.run(t_end - t_change - ramp_time, robot_controller);
  }
  for (const auto& c : before.crossings()) out.crossings.push_back({c.at.time, c.at.roll_rate});
  if (!out.fell && ramp_time == 0) {
    transfer_state(before, after);
    out.fell = !after.run(t_end - t_change, robot_controller);
    for (const auto& c : after.crossings()) out.crossings.push_back({c.at.time, c.at.roll_rate});
  }
  out.walking_at_end = !out.fell && !out.crossings.empty() && t_end - out.crossings.back()[0] < 3.0;
  return out;
}

/// The gait before the change: the mean roll rate of the last five crossings before it.
double rate_before(const ChangeWalk& walk) {
  const int k0 = std::max(0, walk.crossings_before - 5);
  if (walk.crossings_before - k0 < 1) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0;
  for (int k = k0; k < walk.crossings_before; ++k) {
    mean += walk.crossings[k][1] / (walk.crossings_before - k0);
  }
  return mean;
}

/// Crossings after the change until the mean of three consecutive crossings is back within
/// `tolerance` of the gait before the change, and stays so to the end (NaN if never).
double steps_to_reconverge(const ChangeWalk& walk, double tolerance) {
  const double ref = rate_before(walk);
  const int n = static_cast<int>(walk.crossings.size());
  if (!walk.walking_at_end || !std::isfinite(ref)) return std::numeric_limits<double>::quiet_NaN();
  auto ok = [&](int k) {
    const double mean =
        (walk.crossings[k][1] + walk.crossings[k + 1][1] + walk.crossings[k + 2][1]) / 3;
    return std::abs(mean - ref) <= tolerance * ref;
  };
  int first = -1;
  for (int k = walk.crossings_before; k + 3 <= n; ++k) {
    if (!ok(k)) {
      first = -1;
    } else if (first < 0) {
      first = k;
    }
  }
  return first < 0 ? std::numeric_limits<double>::quiet_NaN() : first - walk.crossings_before;
}

/// The [adaptation] table: the worlds switched to mid-walk and the warm-start comparison.
struct AdaptationParams {
  std::vector<double> slopes{0.02, -0.02};       // ramp slopes switched to [rad], in (-0.2, 0.2)
  std::vector<double> frictions{0.3};            // sole friction coefficients switched to, > 0
  std::vector<double> slow_slopes{0.02, -0.02};  // slopes tilted to over ramp_time [rad]
  double ramp_time = 20;                         // [s] of a slow change, > 0
  double change_time = 20;                       // [s], > 0
  double end_time = 60;                          // [s], > change_time + ramp_time
  int warm_seeds = 3;                            // seeds with the value kept, and as many blank
};

AdaptationParams read_adaptation(io::Config& config) {
  io::Config& t = config.table("adaptation");
  AdaptationParams a;
  a.slopes = t.numbers("slopes", a.slopes, io::Range::open(-0.2, 0.2), 0, 10);
  a.frictions = t.numbers("frictions", a.frictions, io::Range::greater_than(0), 0, 10);
  a.change_time = t.number("change_time", a.change_time, io::Range::greater_than(0));
  a.end_time = t.number("end_time", a.end_time, io::Range::greater_than(0));
  a.slow_slopes = t.numbers("slow_slopes", a.slow_slopes, io::Range::open(-0.2, 0.2), 0, 10);
  a.ramp_time = t.number("ramp_time", a.ramp_time, io::Range::greater_than(0));
  t.require(a.end_time > a.change_time + a.ramp_time, "end_time > change_time + ramp_time",
            {"change_time", "ramp_time", "end_time"});
  a.warm_seeds = static_cast<int>(t.integer("warm_seeds", a.warm_seeds, 1, 100));
  return a;
}

// Thesis 5.8: `a.warm_seeds` runs from w = 0 with the value estimate of `learned` kept, and as
// many from a blank slate, all to convergence; warm_start.csv and the median steps of each.
void compare_warm_start(RunContext& ctx, const w3::LearningParams& p, const AdaptationParams& a,
                        const w3::SeedRun& learned, std::uint64_t base, io::Progress& progress) {
  io::Metrics& m = *ctx.metrics;
  std::vector<w3::SeedRun> warm(a.warm_seeds), blank(a.warm_seeds);
  const std::string settings = ctx.settings_text({"run.interrupt_after_trials"});
  parallel::parallel_for(
      static_cast<std::size_t>(2 * a.warm_seeds), ctx.threads, [&](std::size_t i) {
        const bool is_warm = i < static_cast<std::size_t>(a.warm_seeds);
        const std::size_t k = is_warm ? i : i - a.warm_seeds;
        ToddlerLearnerParams q = p.learner;
        q.learner.seed = base + 1 + k;
        ToddlerLearner l(q);
        if (is_warm) l.core().set_v(learned.v);
        const std::string name =
            std::string(is_warm ? "warm-" : "blank-") + std::to_string(k) + ".json";
        (is_warm ? warm : blank)[k] =
            w3::learn_seed(p, q.learner.seed, l, p.max_steps, true,
                           {ctx.checkpoint_path(name), settings}, &progress);
      });
  io::CsvTable starts{{"seed", "value_kept", "steps_to_converge"}, {}};
  std::vector<double> warm_steps, blank_steps;
  for (int k = 0; k < a.warm_seeds; ++k) {
    for (int kept = 0; kept < 2; ++kept) {
      const w3::SeedRun& r = kept ? warm[k] : blank[k];
      const double s =
          r.converged_at < 0 ? std::numeric_limits<double>::infinity() : r.converged_at;
      (kept ? warm_steps : blank_steps).push_back(s);
      starts.add_row({static_cast<double>(base + 1 + k), static_cast<double>(kept),
                      std::isfinite(s) ? s : std::numeric_limits<double>::quiet_NaN()});
    }
  }
  ctx.writer->write_csv("warm_start.csv", starts);
  m.add("median_steps_blank", median(blank_steps), "steps").note =
      "from w = 0 with the value initialised to g/(1 - γ)";
  m.add("median_steps_value_kept", median(warm_steps), "steps").note =
      "from w = 0 with the value estimate of a previous run (thesis 5.8: 'a few steps')";
  m.add("warm_over_blank", median(warm_steps) / median(blank_steps));
}

// The learned policy walking on flat ground when the slope or the sole friction changes under
// it, frozen and learning: adaptation_trace.csv, adaptation.csv and the scenario_* metrics.
void report_changes(RunContext& ctx, const w3::LearningParams& p, const AdaptationParams& a,
                    const w3::SeedRun& learned) {
  io::Metrics& m = *ctx.metrics;
  struct Scenario {
    std::string name;
    w3::Params robot;
    double ramp_time = 0;  // 0: abrupt
  };
  std::vector<Scenario> scenarios;
  for (double s : a.slopes) {
    Scenario sc{std::string("slope ") + short_number(s), p.robot};
    sc.robot.ramp_slope = s;
    scenarios.push_back(sc);
  }
  for (double f : a.frictions) {
    Scenario sc{std::string("friction ") + short_number(f), p.robot};
    sc.robot.sole_friction = f;
    scenarios.push_back(sc);
  }
  for (double s : a.slow_slopes) {
    Scenario sc{
        std::string("slope ") + short_number(s) + " over " + short_number(a.ramp_time) + " s",
        p.robot, a.ramp_time};
    sc.robot.ramp_slope = s;
    scenarios.push_back(sc);
  }
  std::vector<ChangeWalk> walks(2 * scenarios.size());
  parallel::parallel_for(walks.size(), ctx.threads, [&](std::size_t i) {
    const bool learn = i % 2 == 1;
    walks[i] = walk_through_change(p, scenarios[i / 2].robot, scenarios[i / 2].ramp_time, learned.w,
                                   learned.v, learn, a.change_time, a.end_time, ctx.seed, i);
  });
  io::CsvTable trace{{"scenario", "learning", "time", "rate"}, {}};
  io::CsvTable summary{{"scenario", "learning", "slope", "friction", "ramp_time", "fell",
                        "walking_at_end", "rate_before", "rate_after", "steps_to_reconverge"},
                       {}};
  for (std::size_t i = 0; i < walks.size(); ++i) {
    const auto& wk = walks[i];
    const double sc = static_cast<double>(i / 2), learn = static_cast<double>(i % 2);
    for (const auto& c : wk.crossings) trace.add_row({sc, learn, c[0], c[1]});
    double after = std::numeric_limits<double>::quiet_NaN();
    const int n = static_cast<int>(wk.crossings.size());
    if (n - wk.crossings_before >= 5) {
      after = 0;
      for (int k = n - 5; k < n; ++k) after += wk.crossings[k][1] / 5;
    }
    const double steps = steps_to_reconverge(wk, p.tolerance);
    const auto& robot = scenarios[i / 2].robot;
    summary.add_row({sc, learn, robot.ramp_slope, robot.sole_friction, scenarios[i / 2].ramp_time,
                     wk.fell ? 1.0 : 0.0, wk.walking_at_end ? 1.0 : 0.0, rate_before(wk), after,
                     steps});
    const std::string key =
        std::string("scenario_") + std::to_string(i / 2) + (i % 2 ? "_learning" : "_frozen");
    m.add(key + "_walking_at_end", wk.walking_at_end ? 1.0 : 0.0).note =
        scenarios[i / 2].name + (wk.fell ? ": fell" : "");
    m.add(key + "_steps_to_reconverge", steps, "steps").note =
        "crossings after the change until the 3-crossing mean is back within tolerance of the "
        "gait before it";
    m.add(key + "_rate_after", after, "rad/s").reference = rate_before(wk);
  }
  ctx.writer->write_csv("adaptation_trace.csv", trace);
  ctx.writer->write_csv("adaptation.csv", summary);
}

}  // namespace

void run_toddler_adaptation(io::Config& config, RunContext& ctx) {
  w3::LearningParams p = w3::read_learning(config);
  p.resume = ctx.resume;  // `gaitlab run --resume`
  const AdaptationParams a = read_adaptation(config);
  ctx.parameters_read();
  io::Metrics& m = *ctx.metrics;
  if (p.measure_desired) p.learner.learner.desired_rate = w3::passive_desired_rate(p, ctx.seed);
  const double xd = p.learner.learner.desired_rate;
  m.add("desired_rate", xd, "rad/s");

  // A policy and value learned from a blank slate, to convergence.
  const std::uint64_t base = ctx.seed * 1000 + 500;
  ToddlerLearnerParams q0 = p.learner;
  q0.learner.seed = base;
  ToddlerLearner first(q0);
  io::Progress progress("toddler-adaptation learning steps",
                        static_cast<std::size_t>(1 + 2 * a.warm_seeds) * p.max_steps);
  const w3::SeedRun learned = w3::learn_seed(
      p, base, first, p.max_steps, /*stop_at_convergence=*/true,
      {ctx.checkpoint_path("learned.json"), ctx.settings_text({"run.interrupt_after_trials"})},
      &progress);
  m.add("policy_steps_to_converge",
        learned.converged_at < 0 ? std::numeric_limits<double>::quiet_NaN() : learned.converged_at,
        "steps")
      .note = "the policy adapted below (NaN: not converged in run.max_steps; used as learned)";
  compare_warm_start(ctx, p, a, learned, base, progress);
  report_changes(ctx, p, a, learned);
  ctx.remove_checkpoints();
}

}  // namespace gaitlab::experiments
