#include "gaitlab/experiments/toddler_learning.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/experiments/walker3d.h"
#include "gaitlab/io/progress.h"
#include "gaitlab/models/toddler/controllers.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/util/random.h"
#include "gaitlab/version.h"

namespace gaitlab::experiments {

namespace w3 = models::walker3d;
using control::ToddlerActorCritic;
using control::ToddlerActorCriticParams;
using control::ToddlerLearner;
using control::ToddlerLearnerParams;

namespace {

constexpr std::uint64_t kLoopStream = 0x100b000000ULL;  // + trial: the loop's noise and timing
constexpr std::uint64_t kEvalStream = 0xe7a1000000ULL;  // + evaluation index

/// The control loop the learner sees (thesis 5.2): an interval uniform in mean ± spread and
/// Gaussian noise on the estimated roll and roll rate. Drawn here from counter-based streams
/// (not by the environment), so a run restarted at a trial boundary continues bit-identically.
struct LoopParams {
  double interval = 0.01;      // mean control interval [s]
  double spread = 0.004;       // [s], < interval
  double angle_noise = 0.002;  // [rad]
  double rate_noise = 0.02;    // [rad/s]
};

/// An environment whose own loop calls the controller at every physics step without noise; the
/// controllers below decimate and add noise themselves (LoopParams).
w3::EnvironmentOptions plain_options(const w3::Params& robot) {
  w3::EnvironmentOptions o;
  o.timing.kind = w3::ControlTiming::Kind::kFixed;
  o.timing.mean = robot.timestep;
  o.timing.spread = 0;
  o.angle_noise = 0;
  o.rate_noise = 0;
  o.disturbance_torque = 0;
  return o;
}

/// Feeds a ToddlerLearner from the environment through the noisy irregular loop; records the
/// learner's updates and its reset requests.
class LearnerLoop : public w3::Controller {
 public:
  LearnerLoop(ToddlerLearner& learner, const LoopParams& loop, std::uint64_t seed)
      : learner_(learner), loop_(loop), seed_(seed), rng_(seed, kLoopStream) {}

  /// A new trial's streams (call before the environment's reset); returns the noisy estimate of
  /// the initial roll rate the learner starts from.
  double begin_trial(std::uint64_t trial, double rate) {
    rng_ = Rng(seed_, kLoopStream + trial);
    next_ = 0;
    held_ = {};
    reset_rate_.reset();
    return rate + rng_.normal(0, loop_.rate_noise);
  }

  w3::AnkleCommand command(const w3::Estimate& x, double t) override {
    if (t + 1e-9 < next_) return held_;
    next_ = t + rng_.uniform(loop_.interval - loop_.spread, loop_.interval + loop_.spread);
    const double roll = x.roll + rng_.normal(0, loop_.angle_noise);
    const double rate = x.roll_rate + rng_.normal(0, loop_.rate_noise);
    const auto tick = learner_.tick(t, roll, rate);
    if (tick.update) updates_.push_back(*tick.update);
    if (tick.crossing) crossings_.push_back(*tick.crossing);
    if (tick.reset_rate) reset_rate_ = tick.reset_rate;
    // The learner's outputs are the thesis's u_ra, u_la (5.3.2): u_la = π_w(−θ, −θ̇) with
    // mirror_sign = 1; ankle_roll_command maps them onto the ankle joints.
    held_ = control::ankle_roll_command(tick.command.right, tick.command.left);
    return held_;
  }

  std::vector<control::ToddlerUpdate>& updates() { return updates_; }
  /// Every crossing the learner detected from the estimate (kept until cleared).
  std::vector<control::Crossing>& crossings() { return crossings_; }
  std::optional<double>& reset_rate() { return reset_rate_; }

 private:
  ToddlerLearner& learner_;
  LoopParams loop_;
  std::uint64_t seed_;
  Rng rng_;
  double next_ = 0;
  w3::AnkleCommand held_{};
  std::vector<control::ToddlerUpdate> updates_;
  std::vector<control::Crossing> crossings_;
  std::optional<double> reset_rate_;
};

/// Everything fig5-4 and toddler-adaptation read from their files.
struct LearningParams {
  w3::Params robot;  // Toddler on flat ground unless the file sets a slope
  ToddlerLearnerParams learner;
  LoopParams loop;
  bool measure_desired = true;  // x_d from the passive gait on passive_slope
  double passive_slope = 0.03;  // [rad]
  int seeds = 10;
  int max_steps = 1500;     // learning steps (return-map updates) allowed per seed
  int figure_steps = 1000;  // steps the figure seed learns (Fig. 5-7 "after 1000 steps")
  int check_every = 25;     // steps between evaluations of the deterministic policy
  double eval_time = 15;    // [s] of each evaluation
  std::vector<double> eval_fractions{0.5, 1.5};  // its initial roll rates, in units of x_d
  double tolerance = 0.1;           // converged: fixed point within this fraction of x_d
  int confirm_checks = 3;           // consecutive passing evaluations that make convergence
  int map_trials = 24;              // return-map trials before and after (Fig. 5-7)
  double map_time = 8;              // [s] each
  int table_trials = 42;            // trials of the learned row of table 5.7
  double table_time = 12;           // [s] each
  int bootstrap = 200;              // resamples for the eigenvalue intervals
  double table_disturbance = 0.02;  // std of D(t) on the robot in those trials [N m]
  double standing_time = 15;        // [s] of Fig. 5-5
  double checkpoint_interval = 60;  // simulated seconds between checkpoints [s]
  bool resume = false;              // continue from the checkpoints of an interrupted run
  // The sagittal plane under 5.3.3's velocity controller (thesis 5.6 learns with it on).
  std::optional<control::VelocityController::Params> sagittal;
  int interrupt_after_trials = 0;  // > 0: stop (throw) after this many trials (tests resume)
};

w3::Params read_robot(io::Config& c) {
  w3::Params r = w3::toddler();
  r.ramp_slope = c.number("slope", 0.0, io::Range::open(-0.2, 0.2));
  r.sole_friction = c.number("sole_friction", r.sole_friction, io::Range::greater_than(0));
  r.timestep = c.number("timestep", r.timestep, io::Range::closed(1e-4, 5e-3));
  return r;
}

LearningParams read_learning(io::Config& c) {
  LearningParams p;
  p.robot = read_robot(c.table("robot"));
  io::Config& l = c.table("learner");
  auto& a = p.learner.learner;
  a.discount = l.number("discount", 0.1, io::Range::half_open(0, 1));
  a.policy_rate = l.number("policy_rate", 1.0, io::Range::at_least(0));
  a.value_rate = l.number("value_rate", 0.2, io::Range::at_least(0));
  a.noise = l.number("noise", 0.02, io::Range::at_least(0));
  a.desired_rate = l.number("desired_rate", 1.0, io::Range::open(0, 10));
  a.max_command = l.number("max_command", 0.15, io::Range::open(0, 0.5));
  a.mirror_sign = l.number("mirror_sign", 1.0, io::Range::closed(-1, 1));
  if (a.mirror_sign != 1.0 && a.mirror_sign != -1.0) {
    throw io::ConfigError(c.source() + ": key 'learner.mirror_sign' must be 1 or -1");
  }
  a.roll_limit = l.number("roll_limit", 0.2, io::Range::open(0, 1));
  a.rate_limit = l.number("rate_limit", 1.5, io::Range::open(0, 10));
  a.roll_tiles = static_cast<int>(l.integer("roll_tiles", 5, 2, 100));
  a.rate_tiles = static_cast<int>(l.integer("rate_tiles", 7, 2, 100));
  a.value_rate_max = l.number("value_rate_max", 2.0, io::Range::open(0, 10));
  a.value_tiles = static_cast<int>(l.integer("value_tiles", 11, 2, 100));
  a.tile_overlap = l.number("tile_overlap", 0.75, io::Range{0.5, 1.0, false, true});
  p.measure_desired = l.boolean("measure_desired", true);
  p.passive_slope = l.number("passive_slope", 0.03, io::Range::open(0, 0.2));
  io::Config& e = c.table("exploration");
  p.learner.reset_period = e.number("reset_period", 10.0, io::Range::greater_than(0));
  p.learner.fall_cost = e.number("fall_cost", 2.0, io::Range::at_least(0));
  p.learner.visit_bins = static_cast<int>(e.integer("visit_bins", 10, 1, 1000));
  p.learner.min_reset_rate = e.number("min_reset_rate", 0.2, io::Range::half_open(0, 10));
  p.learner.detector.still_time = e.number("still_time", 1.0, io::Range::greater_than(0));
  p.learner.detector.max_step_time = e.number("max_step_time", 4.0, io::Range::greater_than(0));
  io::Config& loop = c.table("loop");
  p.loop.interval = loop.number("interval", 0.01, io::Range::open(0, 1));
  p.loop.spread = loop.number("spread", 0.004, io::Range::half_open(0, 1));
  if (p.loop.spread >= p.loop.interval) {
    throw io::ConfigError(c.source() + ": key 'loop.spread' must be < loop.interval");
  }
  p.loop.angle_noise = loop.number("angle_noise", 0.002, io::Range::at_least(0));
  p.loop.rate_noise = loop.number("rate_noise", 0.02, io::Range::at_least(0));
  io::Config& r = c.table("run");
  p.seeds = static_cast<int>(r.integer("seeds", 10, 1, 1000));
  p.max_steps = static_cast<int>(r.integer("max_steps", 1500, 1, 10000000));
  p.figure_steps = static_cast<int>(r.integer("figure_steps", 1000, 1, 10000000));
  p.check_every = static_cast<int>(r.integer("check_every", 25, 1, 100000));
  p.eval_time = r.number("eval_time", 15.0, io::Range::greater_than(0));
  p.eval_fractions = r.numbers("eval_fractions", {0.5, 1.5}, io::Range::closed(0, 5), 1, 10);
  p.tolerance = r.number("tolerance", 0.1, io::Range::open(0, 1));
  p.confirm_checks = static_cast<int>(r.integer("confirm_checks", 3, 1, 1000));
  p.map_trials = static_cast<int>(r.integer("map_trials", 24, 1, 100000));
  p.map_time = r.number("map_time", 8.0, io::Range::greater_than(0));
  p.table_trials = static_cast<int>(r.integer("table_trials", 42, 0, 100000));
  p.table_time = r.number("table_time", 12.0, io::Range::greater_than(0));
  p.bootstrap = static_cast<int>(r.integer("bootstrap", 200, 0, 100000));
  p.table_disturbance = r.number("table_disturbance", 0.02, io::Range::at_least(0));
  p.standing_time = r.number("standing_time", 15.0, io::Range::greater_than(0));
  p.checkpoint_interval = r.number("checkpoint_interval", 60.0, io::Range::greater_than(0));
  p.resume = r.boolean("resume", false);
  p.interrupt_after_trials = static_cast<int>(r.integer("interrupt_after_trials", 0, 0, 100000000));
  io::Config& sg = c.table("sagittal");
  control::VelocityController::Params v;
  const bool enabled = sg.boolean("enabled", false);
  v.speed = sg.number("speed", 0.0, io::Range::closed(-0.5, 0.5));
  v.gain = sg.number("gain", v.gain, io::Range::at_least(0));
  v.feedback = sg.number("feedback", v.feedback, io::Range::at_least(0));
  if (enabled) p.sagittal = v;
  p.learner.validate();
  return p;
}

/// The deterministic policy w under the noisy loop (no learning, no exploration noise; the
/// learner's resets are ignored: after a halt it holds zero, the passive walker standing).
std::unique_ptr<ToddlerLearner> frozen_learner(const LearningParams& p, std::span<const double> w) {
  ToddlerLearnerParams q = p.learner;
  q.learn = false;
  q.reset_period = std::numeric_limits<double>::max();
  q.detector.max_step_time = std::numeric_limits<double>::max();
  q.detector.still_time = std::numeric_limits<double>::max();
  auto l = std::make_unique<ToddlerLearner>(q);
  l->core().set_w(w);
  return l;
}

/// Runs the frozen policy w from (θ = 0, θ̇ = rate) for `duration` s; returns the true
/// crossings and whether the robot stayed up. `observer` sees every physics step.
struct PolicyRun {
  std::vector<w3::SectionCrossing> crossings;
  bool fell = false;
};

PolicyRun run_policy(w3::Environment& env, const LearningParams& p, std::span<const double> w,
                     double rate, double duration, std::uint64_t seed, std::uint64_t index,
                     const std::function<void(const w3::Coordinates&)>& observer = {}) {
  auto learner = frozen_learner(p, w);
  LearnerLoop loop(*learner, p.loop, seed);
  const double estimate = loop.begin_trial(kEvalStream + index, rate);
  env.reset(0, rate);
  learner->start_trial(0, estimate);
  PolicyRun out;
  std::optional<control::VelocityController> sagittal;
  if (p.sagittal) sagittal.emplace(*p.sagittal, loop);
  w3::Controller* controller = sagittal ? static_cast<w3::Controller*>(&*sagittal) : &loop;
  out.fell = !env.run(duration, controller, observer);
  out.crossings = env.crossings();
  return out;
}

/// Whether the frozen policy converges, from each evaluation push, to a walking gait whose
/// return-map fixed point (the mean of the last crossings) is within tolerance of x_d; the
/// worst fixed point (farthest from x_d) is reported.
struct Evaluation {
  bool converged = false;
  double fixed_point = std::numeric_limits<double>::quiet_NaN();  // [rad/s], NaN: not walking
};

Evaluation evaluate(w3::Environment& env, const LearningParams& p, std::span<const double> w,
                    std::uint64_t seed, std::uint64_t index) {
  const double xd = p.learner.learner.desired_rate;
  Evaluation e;
  e.converged = true;
  double worst = -1;
  for (std::size_t k = 0; k < p.eval_fractions.size(); ++k) {
    const PolicyRun r =
        run_policy(env, p, w, p.eval_fractions[k] * xd, p.eval_time, seed, index * 16 + k);
    const int n = static_cast<int>(r.crossings.size());
    const int tail = 5;
    // Walking to the end: no fall, enough crossings, the last within 3 s of the end.
    if (r.fell || n < tail + 3 || p.eval_time - r.crossings.back().at.time > 3.0) {
      e.converged = false;
      e.fixed_point = std::numeric_limits<double>::quiet_NaN();
      return e;
    }
    double fp = 0;
    for (int j = n - tail; j < n; ++j) fp += r.crossings[j].at.roll_rate / tail;
    if (std::abs(fp - xd) > worst) {
      worst = std::abs(fp - xd);
      e.fixed_point = fp;
    }
    if (std::abs(fp - xd) > p.tolerance * xd) e.converged = false;
  }
  return e;
}

/// The measured x_d: the mean roll rate at the section of the passive gait down the slope.
double passive_desired_rate(const LearningParams& p, std::uint64_t seed) {
  w3::Params robot = p.robot;
  robot.ramp_slope = p.passive_slope;
  w3::Environment env(robot, plain_options(robot), seed, 0);
  env.reset(0, 0.8);
  const bool up = env.run(40.0, nullptr);
  const auto& c = env.crossings();
  if (!up || c.size() < 20) {
    throw std::runtime_error("the passive Toddler does not walk down " +
                             std::to_string(p.passive_slope) +
                             " rad: set learner.measure_desired = false and learner.desired_rate");
  }
  double mean = 0;
  for (std::size_t k = c.size() - 10; k < c.size(); ++k) mean += c[k].at.roll_rate / 10;
  return mean;
}

/// One learning run (one seed) and what fig5-4 reports of it.
struct SeedRun {
  std::vector<double> cost;                   // g of each update (the fall cost for a fall)
  std::vector<double> sim_time;               // simulated time at each update [s]
  std::vector<std::array<double, 3>> checks;  // (step, fixed point or NaN, converged)
  int converged_at = -1;  // first step of the first run of confirm_checks passing evaluations
  int streak = 0, streak_start = -1;  // the current run of passing evaluations
  int trials = 0, falls = 0;
  double simulated = 0;  // [s]
  std::vector<double> w, v;
  std::vector<std::int64_t> visits;
};

nlohmann::json seed_run_to_json(const SeedRun& r) {
  nlohmann::json j;
  j["cost"] = r.cost;
  j["sim_time"] = r.sim_time;
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& c : r.checks) {
    checks.push_back({c[0], std::isfinite(c[1]) ? nlohmann::json(c[1]) : nlohmann::json(), c[2]});
  }
  j["checks"] = checks;
  j["converged_at"] = r.converged_at;
  j["streak"] = r.streak;
  j["streak_start"] = r.streak_start;
  j["trials"] = r.trials;
  j["falls"] = r.falls;
  j["simulated"] = r.simulated;
  return j;
}

void seed_run_from_json(const nlohmann::json& j, SeedRun& r) {
  r.cost = j.at("cost").get<std::vector<double>>();
  r.sim_time = j.at("sim_time").get<std::vector<double>>();
  r.checks.clear();
  for (const auto& c : j.at("checks")) {
    r.checks.push_back(
        {c[0].get<double>(),
         c[1].is_null() ? std::numeric_limits<double>::quiet_NaN() : c[1].get<double>(),
         c[2].get<double>()});
  }
  r.converged_at = j.at("converged_at").get<int>();
  r.streak = j.at("streak").get<int>();
  r.streak_start = j.at("streak_start").get<int>();
  r.trials = j.at("trials").get<int>();
  r.falls = j.at("falls").get<int>();
  r.simulated = j.at("simulated").get<double>();
}

/// Learns on Toddler from the learner's current state (blank, or with a kept value estimate)
/// for up to `max_steps` updates; stops at convergence when `stop_at_convergence`. Checkpoints
/// the learner and the record at trial boundaries to `checkpoint` (if not empty) and resumes
/// from it when p.resume and it exists.
SeedRun learn_seed(const LearningParams& p, std::uint64_t seed, ToddlerLearner& learner,
                   int max_steps, bool stop_at_convergence, const std::string& checkpoint,
                   io::Progress* progress) {
  w3::Environment env(p.robot, plain_options(p.robot), seed, 0);
  w3::Environment eval_env(p.robot, plain_options(p.robot), seed, 1);
  LearnerLoop loop(learner, p.loop, seed);
  std::optional<control::VelocityController> sagittal;
  if (p.sagittal) sagittal.emplace(*p.sagittal, loop);
  w3::Controller* controller = sagittal ? static_cast<w3::Controller*>(&*sagittal) : &loop;
  SeedRun run;
  double since_checkpoint = 0;
  std::optional<double> first_rate;
  int next_check = p.check_every;  // the step count of the next evaluation
  if (p.resume && !checkpoint.empty() && std::filesystem::exists(checkpoint)) {
    std::ifstream in(checkpoint);
    std::stringstream s;
    s << in.rdbuf();
    const auto j = nlohmann::json::parse(s.str());
    learner.from_json(j.at("learner"));
    seed_run_from_json(j.at("record"), run);
    first_rate = j.at("next_rate").get<double>();
    next_check = j.at("next_check").get<int>();
    if (progress) progress->advance(run.cost.size());
  }
  const auto start_trial = [&](double rate) {
    const double estimate = loop.begin_trial(static_cast<std::uint64_t>(run.trials), rate);
    env.reset(0, rate);
    learner.start_trial(0, estimate);
    ++run.trials;
  };
  // Saved at a trial boundary, with the initial rate of the trial about to start: the robot's
  // state is then the reset itself, so learner + record + that rate are the whole state.
  const auto save = [&](double next_rate) {
    if (checkpoint.empty()) return;
    nlohmann::json j;
    j["next_rate"] = next_rate;
    j["next_check"] = next_check;
    j["learner"] = learner.to_json();
    j["record"] = seed_run_to_json(run);
    io::write_file_atomically(checkpoint, j.dump());
  };
  // A trial begins from the learner's exploration choice; the first from the blank histogram.
  start_trial(first_rate ? *first_rate : learner.choose_reset());
  const double chunk = 0.1;  // [s] of simulation between looks at the learner

  while (static_cast<int>(run.cost.size()) < max_steps) {
    const bool up = env.run(chunk, controller);
    run.simulated += chunk;
    since_checkpoint += chunk;
    if (!up && !learner.waiting_for_reset()) {
      const auto tick = learner.fallen(env.coordinates().time);
      if (tick.update) loop.updates().push_back(*tick.update);
      loop.reset_rate() = tick.reset_rate;
      ++run.falls;
    }
    loop.crossings().clear();
    for (const auto& u : loop.updates()) {
      run.cost.push_back(u.cost);
      run.sim_time.push_back(run.simulated);
      if (progress) progress->advance();
    }
    loop.updates().clear();
    if (static_cast<int>(run.cost.size()) >= next_check) {
      // Once converged, a seed that learns on (the figure seed) is checked 4× less often.
      next_check += run.converged_at < 0 ? p.check_every : 4 * p.check_every;
      const Evaluation e = evaluate(eval_env, p, learner.core().w(), seed, run.checks.size());
      const bool ok = e.converged;
      run.checks.push_back({static_cast<double>(run.cost.size()), e.fixed_point, ok ? 1.0 : 0.0});
      if (!ok) {
        run.streak = 0;
      } else if (run.streak++ == 0) {
        run.streak_start = static_cast<int>(run.cost.size());
      }
      if (run.converged_at < 0 && run.streak >= p.confirm_checks) {
        run.converged_at = run.streak_start;
        if (stop_at_convergence) break;
      }
    }
    if (loop.reset_rate()) {
      const double rate = *loop.reset_rate();
      if (since_checkpoint >= p.checkpoint_interval) {
        save(rate);
        since_checkpoint = 0;
      }
      if (p.interrupt_after_trials > 0 && run.trials >= p.interrupt_after_trials) {
        save(rate);
        throw std::runtime_error(std::string("interrupted after ") + std::to_string(run.trials) +
                                 " trials (run.interrupt_after_trials); resume with run.resume");
      }
      start_trial(rate);
    }
  }
  run.w.assign(learner.core().w().begin(), learner.core().w().end());
  run.v.assign(learner.core().v().begin(), learner.core().v().end());
  run.visits.assign(learner.resets().counts().begin(), learner.resets().counts().end());
  return run;
}

/// Pairs (x_n, x_{n+1}) of the roll rate on the return map from trials of the frozen policy w
/// started across [0.2, value_rate_max] (the reset itself is x_0, on the section).
io::CsvTable return_map_pairs(w3::Environment& env, const LearningParams& p,
                              std::span<const double> w, std::uint64_t seed, std::uint64_t stream) {
  io::CsvTable t{{"trial", "x_n", "x_next"}, {}};
  const double hi = p.learner.learner.value_rate_max;
  for (int k = 0; k < p.map_trials; ++k) {
    const double rate = 0.2 + (hi - 0.2) * (p.map_trials > 1 ? k / (p.map_trials - 1.0) : 0.5);
    const PolicyRun r = run_policy(env, p, w, rate, p.map_time, seed, stream + k);
    double prev = rate;
    for (const auto& c : r.crossings) {
      t.add_row({static_cast<double>(k), prev, c.at.roll_rate});
      prev = c.at.roll_rate;
    }
    // Coming to rest is the standing fixed point x = 0 (thesis Fig. 5-7, before learning).
    if (!r.fell && (r.crossings.empty() || p.map_time - r.crossings.back().at.time > 3.0)) {
      t.add_row({static_cast<double>(k), prev, 0.0});
    }
  }
  return t;
}

/// The fixed point of a one-dimensional return map by a least-squares line through the pairs
/// with x_n > 0.2 (x_{n+1} = a x_n + b; x* = b/(1 − a)).
std::pair<double, double> fitted_fixed_point(const io::CsvTable& t) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const auto& r : t.rows) {
    if (r[1] <= 0.2 || r[2] <= 0.2) continue;
    sx += r[1];
    sy += r[2];
    sxx += r[1] * r[1];
    sxy += r[1] * r[2];
    ++n;
  }
  if (n < 3) return {std::numeric_limits<double>::quiet_NaN(), 0};
  const double a = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double b = (sy - a * sx) / n;
  return {b / (1 - a), a};
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string checkpoint_path(const RunContext& ctx, const std::string& name) {
  const auto base = ctx.writer->destination();
  return (base.parent_path() / (base.filename().string() + ".checkpoints") / name).string();
}

ToddlerPolicyFile policy_file(const LearningParams& p, const SeedRun& r, std::uint64_t seed) {
  ToddlerPolicyFile f;
  f.params = p.learner.learner;
  f.w = r.w;
  f.provenance = {{"experiment", "fig5-4"},
                  {"seed", seed},
                  {"steps", r.cost.size()},
                  {"simulated_s", r.simulated},
                  {"desired_rate", p.learner.learner.desired_rate},
                  {"version", std::string(kVersion) + " " + kGitDescribe}};
  return f;
}

}  // namespace

nlohmann::json ToddlerPolicyFile::to_json() const {
  nlohmann::json j;
  j["format"] = "gaitlab-toddler-policy-1";
  j["roll_limit"] = params.roll_limit;
  j["rate_limit"] = params.rate_limit;
  j["roll_tiles"] = params.roll_tiles;
  j["rate_tiles"] = params.rate_tiles;
  j["tile_overlap"] = params.tile_overlap;
  j["mirror_sign"] = params.mirror_sign;
  j["max_command"] = params.max_command;
  j["w"] = w;
  j["provenance"] = provenance;
  return j;
}

ToddlerPolicyFile ToddlerPolicyFile::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read policy file " + path);
  std::stringstream s;
  s << in.rdbuf();
  ToddlerPolicyFile f;
  try {
    const auto j = nlohmann::json::parse(s.str());
    if (j.value("format", std::string()) != "gaitlab-toddler-policy-1") {
      throw std::runtime_error("not a gaitlab-toddler-policy-1 file");
    }
    f.params.roll_limit = j.at("roll_limit").get<double>();
    f.params.rate_limit = j.at("rate_limit").get<double>();
    f.params.roll_tiles = j.at("roll_tiles").get<int>();
    f.params.rate_tiles = j.at("rate_tiles").get<int>();
    f.params.tile_overlap = j.at("tile_overlap").get<double>();
    f.params.mirror_sign = j.at("mirror_sign").get<double>();
    f.params.max_command = j.at("max_command").get<double>();
    f.w = j.at("w").get<std::vector<double>>();
    f.provenance = j.value("provenance", nlohmann::json::object());
    f.params.validate();
    if (f.w.size() != static_cast<std::size_t>(f.params.roll_tiles * f.params.rate_tiles)) {
      throw std::runtime_error("'w' must have roll_tiles × rate_tiles entries");
    }
  } catch (const std::exception& e) {
    throw std::runtime_error("policy file " + path + ": " + e.what());
  }
  return f;
}

ToddlerPolicyController::ToddlerPolicyController(const ToddlerPolicyFile& policy)
    : policy_(policy.params) {
  policy_.set_w(policy.w);
}

w3::AnkleCommand ToddlerPolicyController::command(const w3::Estimate& x, double /*t*/) {
  const auto u = policy_.act(x.roll, x.roll_rate);
  return control::ankle_roll_command(u.right, u.left);
}

void run_fig5_4(io::Config& config, RunContext& ctx) {
  LearningParams p = read_learning(config);
  ctx.parameters_read();
  io::Metrics& m = *ctx.metrics;

  if (p.measure_desired) {
    p.learner.learner.desired_rate = passive_desired_rate(p, ctx.seed);
  }
  const double xd = p.learner.learner.desired_rate;
  m.add("desired_rate", xd, "rad/s").note =
      p.measure_desired ? "x_d: mean roll rate at the section, passive gait down passive_slope"
                        : "x_d from the config";

  // Learning from a blank slate, one seed per index, in parallel (one MuJoCo data per thread
  // and environment); seed 0 is the figure seed and learns figure_steps steps in full.
  std::vector<SeedRun> runs(p.seeds);
  std::vector<std::unique_ptr<ToddlerLearner>> learners(p.seeds);
  {
    io::Progress progress("fig5-4 learning steps",
                          static_cast<std::size_t>(p.seeds - 1) * p.max_steps + p.figure_steps);
    parallel::parallel_for(static_cast<std::size_t>(p.seeds), ctx.threads, [&](std::size_t i) {
      ToddlerLearnerParams q = p.learner;
      q.learner.seed = ctx.seed * 1000 + i;
      learners[i] = std::make_unique<ToddlerLearner>(q);
      const bool figure = i == 0;
      runs[i] = learn_seed(
          p, q.learner.seed, *learners[i], figure ? p.figure_steps : p.max_steps, !figure,
          checkpoint_path(ctx, std::string("seed-") + std::to_string(i) + ".json"), &progress);
    });
  }

  // Steps to converge for every seed.
  io::CsvTable steps{
      {"seed_index", "seed", "steps_to_converge", "steps_run", "trials", "falls", "simulated_s"},
      {}};
  std::vector<double> converged;
  int all = 0;
  for (int i = 0; i < p.seeds; ++i) {
    const auto& r = runs[i];
    steps.add_row({static_cast<double>(i), static_cast<double>(ctx.seed * 1000 + i),
                   r.converged_at < 0 ? std::numeric_limits<double>::quiet_NaN()
                                      : static_cast<double>(r.converged_at),
                   static_cast<double>(r.cost.size()), static_cast<double>(r.trials),
                   static_cast<double>(r.falls), r.simulated});
    converged.push_back(r.converged_at < 0 ? std::numeric_limits<double>::infinity()
                                           : r.converged_at);
    all += r.converged_at >= 0;
    m.add(std::string("steps_to_converge_seed_") + std::to_string(i),
          r.converged_at < 0 ? std::numeric_limits<double>::quiet_NaN() : r.converged_at, "steps");
  }
  ctx.writer->write_csv("steps_to_converge.csv", steps);
  auto& med = m.add("median_steps_to_converge", median(converged), "steps");
  med.thesis = 960;
  med.note =
      "first evaluation (every check_every steps) whose fixed point is within tolerance of "
      "x_d and still walking; target <= 1000";
  m.add("seeds_converged", all).reference = p.seeds;
  m.add("seeds", p.seeds);

  // Fig. 5-4: the learning curve of the figure seed, and the average error per step of all.
  io::CsvTable curve{{"seed_index", "step", "cost", "average_cost", "sim_time"}, {}};
  for (int i = 0; i < p.seeds; ++i) {
    const auto& r = runs[i];
    double sum = 0;
    for (std::size_t n = 0; n < r.cost.size(); ++n) {
      sum += r.cost[n];
      curve.add_row({static_cast<double>(i), static_cast<double>(n + 1), r.cost[n],
                     sum / static_cast<double>(n + 1), r.sim_time[n]});
    }
  }
  ctx.writer->write_csv("learning_curve.csv", curve);
  io::CsvTable checks{{"seed_index", "step", "fixed_point", "converged"}, {}};
  for (int i = 0; i < p.seeds; ++i) {
    for (const auto& c : runs[i].checks) checks.add_row({static_cast<double>(i), c[0], c[1], c[2]});
  }
  ctx.writer->write_csv("evaluations.csv", checks);

  const SeedRun& fig = runs[0];
  w3::Environment env(p.robot, plain_options(p.robot), ctx.seed, 7);

  // Fig. 5-5: roll from standing still under the learned policy.
  io::CsvTable roll{{"time", "roll", "roll_rate"}, {}};
  double next_sample = 0;
  const PolicyRun standing = run_policy(env, p, fig.w, 0.0, p.standing_time, ctx.seed, 900000,
                                        [&](const w3::Coordinates& c) {
                                          if (c.time + 1e-9 < next_sample) return;
                                          next_sample += 0.01;
                                          roll.add_row({c.time, c.roll, c.roll_rate});
                                        });
  ctx.writer->write_csv("roll_from_standing.csv", roll);
  m.add("standing_start_crossings", static_cast<double>(standing.crossings.size())).note =
      "return-map crossings in standing_time from θ = θ̇ = 0 (sensor noise breaks the symmetry)";

  // Fig. 5-6: the learned policy surface.
  io::CsvTable surface{{"roll", "roll_rate", "u"}, {}};
  ToddlerActorCritic view(p.learner.learner);
  view.set_w(fig.w);
  for (int a = 0; a <= 40; ++a) {
    for (int b = 0; b <= 40; ++b) {
      const double th = -p.learner.learner.roll_limit + 2 * p.learner.learner.roll_limit * a / 40;
      const double thd = -p.learner.learner.rate_limit + 2 * p.learner.learner.rate_limit * b / 40;
      surface.add_row({th, thd, view.policy(th, thd)});
    }
  }
  ctx.writer->write_csv("policy.csv", surface);

  // Fig. 5-7: return maps before (w = 0) and after learning.
  const std::vector<double> zero(fig.w.size(), 0.0);
  const io::CsvTable before = return_map_pairs(env, p, zero, ctx.seed, 910000);
  const io::CsvTable after = return_map_pairs(env, p, fig.w, ctx.seed, 920000);
  ctx.writer->write_csv("return_map_before.csv", before);
  ctx.writer->write_csv("return_map_after.csv", after);
  const auto [fp_after, slope_after] = fitted_fixed_point(after);
  auto& fpm = m.add("fixed_point_after", fp_after, "rad/s");
  fpm.note =
      "least-squares line through the after-learning return map (thesis: 1.0 rad/s, its "
      "robot's x_d; ours is x_d of our passive gait)";
  fpm.reference = xd;
  fpm.reference_source = "x_d";
  fpm.tolerance = p.tolerance * xd;
  m.add("return_map_slope_after", slope_after).thesis = 0.5;

  // Table 5.7, learned row: the least-squares return map of the section state from noisy trials.
  // Random disturbance torques D(t) (eq. 5.1) excite every direction of the section, as the
  // robot's own imperfections do (the noise-free simulation keeps yaw exactly symmetric).
  if (p.table_trials > 0) {
    w3::EnvironmentOptions disturbed = plain_options(p.robot);
    disturbed.disturbance_torque = p.table_disturbance;
    w3::Environment noisy(p.robot, disturbed, ctx.seed, 8);
    std::vector<analysis::Trial> trials;
    Rng pick(ctx.seed, 930000);
    for (int k = 0; k < p.table_trials; ++k) {
      const double rate = pick.uniform(0.5 * xd, 1.5 * xd);
      const PolicyRun r = run_policy(noisy, p, fig.w, rate, p.table_time, ctx.seed, 940000 + k);
      analysis::Trial t;
      for (const auto& c : r.crossings) t.push_back(c.state);
      if (!r.fell && t.size() >= 4) trials.push_back(std::move(t));
    }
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
      lam.note = std::string("95% bootstrap interval [") +
                 std::to_string(b.intervals[0].modulus_low) + ", " +
                 std::to_string(b.intervals[0].modulus_high) + "]";
    } catch (const std::invalid_argument& e) {
      m.add("learned_largest_eigenvalue_modulus", std::numeric_limits<double>::quiet_NaN()).note =
          std::string("fit failed: ") + e.what();
    }
  }

  ctx.writer->write_json("learned_policy.json", policy_file(p, fig, ctx.seed * 1000).to_json());
  nlohmann::ordered_json value;
  value["v"] = fig.v;
  value["value_rate_max"] = p.learner.learner.value_rate_max;
  value["visits"] = fig.visits;
  ctx.writer->write_json("learned_value.json", value);

  // The checkpoints of a completed run are no longer needed.
  std::error_code ignored;
  std::filesystem::remove_all(std::filesystem::path(checkpoint_path(ctx, "x")).parent_path(),
                              ignored);
}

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
  to.walker().data().forward();
}

/// One walk of a learned policy through a change of the world at t_change.
struct ChangeWalk {
  std::vector<std::array<double, 2>> crossings;  // (time, true roll rate) at each crossing
  bool fell = false;
  int crossings_before = 0;  // crossings before the change
  bool walking_at_end = false;
};

ChangeWalk walk_through_change(const LearningParams& p, const w3::Params& changed,
                               std::span<const double> w, std::span<const double> v, bool learn,
                               double t_change, double t_end, std::uint64_t seed,
                               std::uint64_t stream) {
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
  LearnerLoop loop(learner, p.loop, seed);
  w3::Environment before(p.robot, plain_options(p.robot), seed, 2);
  w3::Environment after(changed, plain_options(changed), seed, 3);
  const double xd = p.learner.learner.desired_rate;
  const double estimate = loop.begin_trial(kEvalStream + 500000 + stream, xd);
  before.reset(0, xd);
  learner.start_trial(0, estimate);
  ChangeWalk out;
  std::optional<control::VelocityController> sagittal;
  if (p.sagittal) sagittal.emplace(*p.sagittal, loop);
  w3::Controller* robot_controller = sagittal ? static_cast<w3::Controller*>(&*sagittal) : &loop;
  out.fell = !before.run(t_change, robot_controller);
  for (const auto& c : before.crossings()) out.crossings.push_back({c.at.time, c.at.roll_rate});
  out.crossings_before = static_cast<int>(out.crossings.size());
  if (!out.fell) {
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

}  // namespace

void run_toddler_adaptation(io::Config& config, RunContext& ctx) {
  LearningParams p = read_learning(config);
  io::Config& a = config.table("adaptation");
  const std::vector<double> slopes =
      a.numbers("slopes", {0.02, -0.02}, io::Range::open(-0.2, 0.2), 0, 10);
  const std::vector<double> frictions =
      a.numbers("frictions", {0.3}, io::Range::greater_than(0), 0, 10);
  const double t_change = a.number("change_time", 20.0, io::Range::greater_than(0));
  const double t_end = a.number("end_time", 60.0, io::Range::greater_than(0));
  if (t_end <= t_change) {
    throw io::ConfigError(config.source() + ": key 'adaptation.end_time' must be > change_time");
  }
  const int warm_seeds = static_cast<int>(a.integer("warm_seeds", 3, 1, 100));
  ctx.parameters_read();
  io::Metrics& m = *ctx.metrics;
  if (p.measure_desired) p.learner.learner.desired_rate = passive_desired_rate(p, ctx.seed);
  const double xd = p.learner.learner.desired_rate;
  m.add("desired_rate", xd, "rad/s");

  // A policy and value learned from a blank slate, then `warm_seeds` runs from w = 0 with that
  // value estimate kept (thesis 5.8), and as many from a blank slate, all to convergence.
  const std::uint64_t base = ctx.seed * 1000 + 500;
  ToddlerLearnerParams q0 = p.learner;
  q0.learner.seed = base;
  ToddlerLearner first(q0);
  io::Progress progress("toddler-adaptation learning steps",
                        static_cast<std::size_t>(1 + 2 * warm_seeds) * p.max_steps);
  const SeedRun learned = learn_seed(p, base, first, p.max_steps, /*stop_at_convergence=*/true,
                                     checkpoint_path(ctx, "learned.json"), &progress);
  m.add("policy_steps_to_converge",
        learned.converged_at < 0 ? std::numeric_limits<double>::quiet_NaN() : learned.converged_at,
        "steps")
      .note = "the policy adapted below (NaN: not converged in run.max_steps; used as learned)";
  std::vector<SeedRun> warm(warm_seeds), blank(warm_seeds);
  parallel::parallel_for(static_cast<std::size_t>(2 * warm_seeds), ctx.threads, [&](std::size_t i) {
    const bool is_warm = i < static_cast<std::size_t>(warm_seeds);
    const std::size_t k = is_warm ? i : i - warm_seeds;
    ToddlerLearnerParams q = p.learner;
    q.learner.seed = base + 1 + k;
    ToddlerLearner l(q);
    if (is_warm) l.core().set_v(learned.v);
    const std::string name =
        std::string(is_warm ? "warm-" : "blank-") + std::to_string(k) + ".json";
    (is_warm ? warm : blank)[k] =
        learn_seed(p, q.learner.seed, l, p.max_steps, true, checkpoint_path(ctx, name), &progress);
  });
  io::CsvTable starts{{"seed", "value_kept", "steps_to_converge"}, {}};
  std::vector<double> warm_steps, blank_steps;
  for (int k = 0; k < warm_seeds; ++k) {
    for (int kept = 0; kept < 2; ++kept) {
      const SeedRun& r = kept ? warm[k] : blank[k];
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

  // The learned policy walking on flat ground when the slope or the sole friction changes.
  struct Scenario {
    std::string name;
    w3::Params robot;
  };
  std::vector<Scenario> scenarios;
  for (double s : slopes) {
    Scenario sc{std::string("slope ") + std::to_string(s), p.robot};
    sc.robot.ramp_slope = s;
    scenarios.push_back(sc);
  }
  for (double f : frictions) {
    Scenario sc{std::string("friction ") + std::to_string(f), p.robot};
    sc.robot.sole_friction = f;
    scenarios.push_back(sc);
  }
  std::vector<ChangeWalk> walks(2 * scenarios.size());
  parallel::parallel_for(walks.size(), ctx.threads, [&](std::size_t i) {
    const bool learn = i % 2 == 1;
    walks[i] = walk_through_change(p, scenarios[i / 2].robot, learned.w, learned.v, learn, t_change,
                                   t_end, ctx.seed, i);
  });
  io::CsvTable trace{{"scenario", "learning", "time", "rate"}, {}};
  io::CsvTable summary{{"scenario", "learning", "slope", "friction", "fell", "walking_at_end",
                        "rate_before", "rate_after", "steps_to_reconverge"},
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
    summary.add_row({sc, learn, robot.ramp_slope, robot.sole_friction, wk.fell ? 1.0 : 0.0,
                     wk.walking_at_end ? 1.0 : 0.0, rate_before(wk), after, steps});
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
  std::error_code ignored;
  std::filesystem::remove_all(std::filesystem::path(checkpoint_path(ctx, "x")).parent_path(),
                              ignored);
}

}  // namespace gaitlab::experiments
