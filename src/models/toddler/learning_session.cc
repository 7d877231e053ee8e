#include "gaitlab/models/toddler/learning_session.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "gaitlab/io/json_numbers.h"
#include "gaitlab/util/fnv1a.h"
#include "gaitlab/util/interrupt.h"

namespace gaitlab::models::walker3d {

using control::ToddlerLearner;
using control::ToddlerLearnerParams;

/// The format of learn_seed's checkpoints (a file of another is refused on resume).
constexpr const char* kLearningCheckpointFormat = "gaitlab-toddler-learning-5";

EnvironmentOptions plain_options(const Params& robot) {
  EnvironmentOptions o;
  o.timing.kind = ControlTiming::Kind::kFixed;
  o.timing.mean = robot.timestep;
  o.timing.spread = 0;
  o.angle_noise = 0;
  o.rate_noise = 0;
  o.disturbance_torque = 0;
  return o;
}

double LearnerLoop::begin_trial(std::uint64_t trial, double rate) {
  rng_ = Rng(seed_, kLoopStream + trial);
  next_ = 0;
  held_ = {};
  reset_rate_.reset();
  return rate + rng_.normal(0, loop_.rate_noise);
}

void LearnerLoop::begin_placing(std::uint64_t trial, double t, double target) {
  rng_ = Rng(seed_, kLoopStream + trial);
  next_ = t;
  held_ = {};
  reset_rate_.reset();
  placing_.begin(t, target);
  placing_active_ = true;
  placing_began_ = t;
}

std::optional<double> LearnerLoop::take_placed() {
  std::optional<double> out;
  out.swap(placed_for_);
  return out;
}

AnkleCommand LearnerLoop::command(const Estimate& x, double t) {
  if (t + 1e-9 < next_) return held_;
  next_ = t + rng_.uniform(loop_.interval - loop_.spread, loop_.interval + loop_.spread);
  const double roll = x.roll + rng_.normal(0, loop_.angle_noise);
  const double rate = x.roll_rate + rng_.normal(0, loop_.rate_noise);
  if (placing_active_) {
    held_ = placing_.command(t, roll, rate);
    if (!placing_.placed()) return held_;
    // Handed over at this crossing: the learner's trial starts here, on this tick.
    placing_active_ = false;
    placed_for_ = t - placing_began_;
    learner_.start_trial(t, placing_.placed()->rate);
  }
  double other_cost = 0;
  if (loop_.section_cost) {
    const double sa = loop_.angle_noise, sr = loop_.rate_noise;
    for (double a : {x.left_pitch, x.right_pitch, x.body_pitch}) {
      const double e = a + rng_.normal(0, sa);
      other_cost += 0.5 * e * e;
    }
    for (double r : {x.yaw_rate, x.left_pitch_rate, x.right_pitch_rate, x.body_pitch_rate}) {
      const double e = r + rng_.normal(0, sr);
      other_cost += 0.5 * e * e;
    }
  }
  const auto tick = learner_.tick(t, roll, rate, other_cost);
  if (tick.update) updates_.push_back(*tick.update);
  if (tick.crossing) crossings_.push_back(*tick.crossing);
  if (tick.reset_rate) reset_rate_ = tick.reset_rate;
  // The learner's outputs are the thesis's u_ra, u_la (5.3.2): u_la = π_w(−θ, −θ̇) with
  // mirror_sign = 1; ankle_roll_command maps them onto the ankle joints.
  held_ = control::ankle_roll_command(tick.command.right, tick.command.left);
  return held_;
}

Controller* with_sagittal(const LearningParams& p, Controller& roll,
                          std::optional<control::VelocityController>& sagittal) {
  if (!p.sagittal) return &roll;
  sagittal.emplace(*p.sagittal, roll);
  return &*sagittal;
}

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

PolicyRun run_policy(Environment& env, const LearningParams& p, std::span<const double> w,
                     double rate, double duration, std::uint64_t seed, std::uint64_t index,
                     const std::function<void(const Coordinates&)>& observer) {
  auto learner = frozen_learner(p, w);
  LearnerLoop loop(*learner, p.loop, seed);
  const double estimate = loop.begin_trial(kEvalStream + index, rate);
  env.reset(0, rate);
  learner->start_trial(0, estimate);
  PolicyRun out;
  std::optional<control::VelocityController> sagittal;
  Controller* controller = with_sagittal(p, loop, sagittal);
  out.fell = !env.run(duration, controller, observer);
  out.crossings = env.crossings();
  out.duration = env.coordinates().time;
  return out;
}

PolicyRun run_placed_policy(Environment& env, const LearningParams& p, std::span<const double> w,
                            double rate, double duration, std::uint64_t seed, std::uint64_t index) {
  auto learner = frozen_learner(p, w);
  LearnerLoop loop(*learner, p.loop, seed, p.placing, p.learner.detector);
  std::optional<control::VelocityController> sagittal;
  Controller* controller = with_sagittal(p, loop, sagittal);
  PolicyRun out;
  constexpr double kChunk = 0.1;  // [s] of simulation between looks at the placing
  for (int attempt = 1;; ++attempt) {
    env.reset(0, 0);
    env.reset_controller_next_run();
    loop.begin_placing(kEvalStream + index, env.coordinates().time, rate);
    // Past its timeout the placing hands over at the next crossing; a robot that makes none
    // within as long again is not placed.
    const double give_up = loop.placing_began() + 2 * p.placing.timeout;
    bool up = true;
    while (up && loop.placing() && env.coordinates().time < give_up) {
      up = env.run(kChunk, controller);
    }
    if (!loop.placing()) break;  // handed over (the policy may have walked part of a chunk)
    out.placing += env.coordinates().time - loop.placing_began();
    if (up) {  // standing, never placed
      out.fell = true;
      return out;
    }
    out.placing += p.placing.pickup_time;
    if (attempt == kPlacingAttempts) {
      out.fell = true;
      return out;
    }
  }
  const double placed_for = *loop.take_placed();
  out.placing += placed_for;
  const double handed_over = loop.placing_began() + placed_for;
  out.start = handed_over;
  const double end = handed_over + duration;
  out.fell = env.coordinates().time < end && !env.run(end - env.coordinates().time, controller);
  for (const SectionCrossing& c : env.crossings()) {
    if (c.at.time >= handed_over) out.crossings.push_back(c);
  }
  out.duration = env.coordinates().time - handed_over;
  return out;
}

Evaluation evaluate(Environment& env, const LearningParams& p, std::span<const double> w,
                    std::uint64_t seed, std::uint64_t index) {
  const double xd = p.learner.learner.desired_rate;
  Evaluation e;
  e.converged = true;
  double worst = -1;
  for (std::size_t k = 0; k < p.eval_fractions.size(); ++k) {
    const PolicyRun r =
        run_placed_policy(env, p, w, p.eval_fractions[k] * xd, p.eval_time, seed, index * 16 + k);
    e.walked += r.placing + r.duration;
    e.placing += r.placing;
    const int n = static_cast<int>(r.crossings.size());
    const int tail = 5;
    // Walking to the end: no fall, enough crossings, the last within 3 s of the end.
    if (r.fell || n < tail + 3 || r.start + p.eval_time - r.crossings.back().at.time > 3.0) {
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

double passive_desired_rate(const LearningParams& p, std::uint64_t seed) {
  Params robot = p.robot;
  robot.ramp_slope = p.passive_slope;
  Environment env(robot, plain_options(robot), seed, 0);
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

nlohmann::json seed_run_to_json(const SeedRun& r) {
  nlohmann::json j;
  j["cost"] = r.cost;
  j["sim_time"] = r.sim_time;
  j["robot_time"] = r.robot_time;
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
  j["placing_falls"] = r.placing_falls;
  j["placing"] = r.placing;
  j["simulated"] = r.simulated;
  j["robot_clock"] = r.robot_clock;
  j["evaluating"] = r.evaluating;
  j["evaluation_placing"] = r.evaluation_placing;
  return j;
}

void seed_run_from_json(const nlohmann::json& j, SeedRun& r) {
  r.cost = j.at("cost").get<std::vector<double>>();
  r.sim_time = j.at("sim_time").get<std::vector<double>>();
  r.robot_time = j.at("robot_time").get<std::vector<double>>();
  r.checks.clear();
  for (const auto& c : j.at("checks")) {
    if (!c.is_array() || c.size() != 3) {
      throw std::runtime_error("'checks' must hold [step, fixed point or null, converged] triples");
    }
    r.checks.push_back(
        {c[0].get<double>(),
         c[1].is_null() ? std::numeric_limits<double>::quiet_NaN() : c[1].get<double>(),
         c[2].get<double>()});
  }
  r.converged_at = io::json_integer<int>(j.at("converged_at"), "converged_at");
  r.streak = io::json_integer<int>(j.at("streak"), "streak");
  r.streak_start = io::json_integer<int>(j.at("streak_start"), "streak_start");
  r.trials = io::json_integer<int>(j.at("trials"), "trials");
  r.falls = io::json_integer<int>(j.at("falls"), "falls");
  r.placing_falls = io::json_integer<int>(j.at("placing_falls"), "placing_falls");
  r.placing = j.at("placing").get<double>();
  r.simulated = j.at("simulated").get<double>();
  r.robot_clock = j.at("robot_clock").get<double>();
  r.evaluating = j.at("evaluating").get<double>();
  r.evaluation_placing = j.at("evaluation_placing").get<double>();
  if (r.robot_time.size() != r.cost.size() || r.sim_time.size() != r.cost.size()) {
    throw std::runtime_error("'cost', 'sim_time' and 'robot_time' must have one entry per step");
  }
}

LearningResume read_learning_checkpoint(std::string_view text, const LearningCheckpoint& checkpoint,
                                        ToddlerLearner& learner, SeedRun& run) {
  const auto refuse = [&](const std::string& why) {
    return io::InputError("cannot resume from " + checkpoint.path + ": " + why +
                          "; remove it to start afresh");
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw refuse("not a complete JSON file (truncated or corrupt)");
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != kLearningCheckpointFormat) {
    throw refuse(std::string("not a learning checkpoint of format ") + kLearningCheckpointFormat);
  }
  const std::string digest = std::to_string(util::fnv1a(checkpoint.settings));
  if (!j.contains("settings_digest") || j["settings_digest"] != digest) {
    throw refuse("it was written under other settings (the configuration changed since)");
  }
  LearningResume r;
  try {
    learner.from_json(j.at("learner"));
    seed_run_from_json(j.at("record"), run);
    r.next_rate = j.at("next_rate").get<double>();
    r.next_check = io::json_integer<int>(j.at("next_check"), "next_check");
    r.robot = j.at("robot");
  } catch (const std::exception& e) {
    throw refuse(std::string("its contents are damaged (") + e.what() + ")");
  }
  return r;
}

SeedRun learn_seed(const LearningParams& p, std::uint64_t seed, ToddlerLearner& learner,
                   int max_steps, bool stop_at_convergence, const LearningCheckpoint& checkpoint,
                   io::Progress* progress) {
  EnvironmentOptions learning = plain_options(p.robot);
  learning.disturbance_torque = p.learning_disturbance;
  Environment env(p.robot, learning, seed, 0);
  Environment eval_env(p.robot, plain_options(p.robot), seed, 1);
  LearnerLoop loop(learner, p.loop, seed, p.placing, p.learner.detector);
  std::optional<control::VelocityController> sagittal;
  Controller* controller = with_sagittal(p, loop, sagittal);
  SeedRun run;
  double since_checkpoint = 0;
  std::optional<double> first_rate;
  int next_check = p.check_every;  // the step count of the next evaluation
  const std::string digest = std::to_string(util::fnv1a(checkpoint.settings));
  if (p.resume && !checkpoint.path.empty() && std::filesystem::exists(checkpoint.path)) {
    std::ifstream in(checkpoint.path);
    std::stringstream s;
    s << in.rdbuf();
    const LearningResume resume = read_learning_checkpoint(s.str(), checkpoint, learner, run);
    first_rate = resume.next_rate;
    next_check = resume.next_check;
    try {
      env.state_from_json(resume.robot);
    } catch (const std::exception& e) {
      throw io::InputError("cannot resume from " + checkpoint.path +
                           ": its robot state is damaged (" + e.what() + ")");
    }
    if (progress) progress->advance(run.cost.size());
  }
  // A trial begins with the placing controller taking the robot (from where it is; a fallen
  // robot is first stood up at rest by a person, charged pickup_time) towards the learner's
  // chosen rate. D(t) and the loop's noise restart on the trial's own streams.
  double placing_target = 0;  // [rad/s]
  const auto pick_up = [&] {
    env.reset(0, 0);
    run.robot_clock += p.placing.pickup_time;
  };
  const auto place = [&](std::uint64_t trial, double target) {
    env.reset_controller_next_run();
    loop.begin_placing(trial, env.coordinates().time, target);
    placing_target = std::min(target, p.placing.max_rate);
  };
  const auto start_trial = [&](double rate) {
    const auto trial = static_cast<std::uint64_t>(run.trials);
    env.reseed(seed, kDisturbanceStream + trial);
    if (env.fallen()) pick_up();
    place(trial, rate);
    ++run.trials;
  };
  // Saved at a trial boundary, with the initial rate of the trial about to start: learner +
  // record + the robot's state + that rate are the whole state (the trial's streams restart).
  const auto save = [&](double next_rate) {
    if (checkpoint.path.empty()) return;
    nlohmann::json j;
    j["format"] = kLearningCheckpointFormat;
    j["settings_digest"] = digest;
    j["next_rate"] = next_rate;
    j["next_check"] = next_check;
    j["robot"] = env.state_to_json();
    j["learner"] = learner.to_json();
    j["record"] = seed_run_to_json(run);
    io::write_file_atomically(checkpoint.path, j.dump());
  };
  // A trial begins from the learner's exploration choice; the first from the blank histogram.
  start_trial(first_rate ? *first_rate : learner.choose_reset());
  const double chunk = 0.1;  // [s] of simulation between looks at the learner

  while (static_cast<int>(run.cost.size()) < max_steps) {
    const double before = env.coordinates().time;
    const bool up = env.run(chunk, controller);
    const double ran = env.coordinates().time - before;  // < chunk after a fall
    run.simulated += ran;
    run.robot_clock += ran;
    since_checkpoint += ran;
    if (const auto placed = loop.take_placed()) run.placing += *placed;
    if (!up && loop.placing()) {
      // The placing controller fell: stood up again, and placing starts over, aiming 20% lower
      // than it did (every fall lowers the target, so placing ends).
      ++run.placing_falls;
      run.placing += env.coordinates().time - loop.placing_began();
      pick_up();
      place(static_cast<std::uint64_t>(run.trials - 1), 0.8 * placing_target);
      continue;
    }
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
      run.robot_time.push_back(run.robot_clock);
      if (progress) progress->advance();
    }
    loop.updates().clear();
    if (static_cast<int>(run.cost.size()) >= next_check) {
      // Once converged, a seed that learns on (the figure seed) is checked 4× less often.
      next_check += run.converged_at < 0 ? p.check_every : 4 * p.check_every;
      const Evaluation e = evaluate(eval_env, p, learner.core().w(), seed, run.checks.size());
      run.robot_clock += e.walked;
      run.evaluating += e.walked;
      run.evaluation_placing += e.placing;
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
      if (util::interrupt_requested()) {
        save(rate);
        throw util::Interrupted("learning interrupted after " + std::to_string(run.trials) +
                                " trials, checkpoint kept; continue with --resume");
      }
      if (p.interrupt_after_trials > 0 && run.trials >= p.interrupt_after_trials) {
        save(rate);
        throw std::runtime_error(std::string("interrupted after ") + std::to_string(run.trials) +
                                 " trials (run.interrupt_after_trials); continue with --resume");
      }
      start_trial(rate);
    }
  }
  run.w.assign(learner.core().w().begin(), learner.core().w().end());
  run.v.assign(learner.core().v().begin(), learner.core().v().end());
  run.visits.assign(learner.resets().counts().begin(), learner.resets().counts().end());
  return run;
}

io::CsvTable return_map_pairs(Environment& env, const LearningParams& p, std::span<const double> w,
                              std::uint64_t seed, std::uint64_t stream) {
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

}  // namespace gaitlab::models::walker3d
