#include "gaitlab/experiments/walker3d.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/experiments/toddler_learning.h"
#include "gaitlab/io/progress.h"
#include "gaitlab/models/toddler/controllers.h"
#include "gaitlab/mujoco/animation.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/util/random.h"

namespace gaitlab::experiments {

namespace {

using models::walker3d::Controller;
using models::walker3d::Coordinates;
using models::walker3d::Environment;
using models::walker3d::EnvironmentOptions;
using models::walker3d::Params;

// ---- configuration -------------------------------------------------------------------------

// The [walker] keys over a base parameter set; parameter errors become ConfigErrors.
Params read_walker(io::Config& t, Params p) {
  p.ramp_slope = t.number("ramp_slope", p.ramp_slope, io::Range::open(-0.2, 0.2));
  p.frontal_radius = t.number("frontal_radius", p.frontal_radius, io::Range::open(0, 10));
  p.sagittal_radius = t.number("sagittal_radius", p.sagittal_radius, io::Range::open(0, 10));
  p.sole_friction = t.number("sole_friction", p.sole_friction, io::Range::open(0, 10));
  p.timestep = t.number("timestep", p.timestep, io::Range::closed(1e-4, 5e-3));
  p.servo_kp = t.number("servo_kp", p.servo_kp, io::Range::open(0, 1e5));
  p.servo_kd = t.number("servo_kd", p.servo_kd, io::Range::closed(0, 1e3));
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(t.source() + ": [walker] " + e.what());
  }
  return p;
}

// The [environment] keys: sensor noise, D(t), the irregular control loop.
EnvironmentOptions read_environment(io::Config& t, double timestep) {
  EnvironmentOptions o;
  o.angle_noise = t.number("angle_noise", o.angle_noise, io::Range::closed(0, 0.1));
  o.rate_noise = t.number("rate_noise", o.rate_noise, io::Range::closed(0, 1));
  o.disturbance_torque =
      t.number("disturbance_torque", o.disturbance_torque, io::Range::closed(0, 1));
  o.disturbance_interval =
      t.number("disturbance_interval", o.disturbance_interval, io::Range::open(0, 10));
  o.timing.mean = t.number("control_interval", o.timing.mean, io::Range::closed(timestep, 1));
  o.timing.spread =
      t.number("control_interval_spread", o.timing.spread, io::Range::half_open(0, o.timing.mean));
  return o;
}

// Trials of the experimental stability analysis (4.5): initial roll of random side uniform in
// [roll_min, roll_max], roll rate uniform in ±roll_rate_max, run for `duration`.
struct TrialSpec {
  int trials = 60;
  double roll_min = 0.08, roll_max = 0.2;  // [rad]
  double roll_rate_max = 0.2;              // [rad/s]
  double duration = 25;                    // [s]
  int skip = 3;                            // first crossings left out of the fit
  int resamples = 200;                     // bootstrap resamples
};

TrialSpec read_trials(io::Config& t, TrialSpec s) {
  s.trials = static_cast<int>(t.integer("trials", s.trials, 3, 100000));
  s.roll_min = t.number("roll_min", s.roll_min, io::Range::closed(0, 0.6));
  s.roll_max = t.number("roll_max", s.roll_max, io::Range::closed(s.roll_min, 0.6));
  s.roll_rate_max = t.number("roll_rate_max", s.roll_rate_max, io::Range::closed(0, 5));
  s.duration = t.number("duration", s.duration, io::Range::open(0, 1e4));
  s.skip = static_cast<int>(t.integer("skip", s.skip, 0, 1000));
  s.resamples = static_cast<int>(t.integer("resamples", s.resamples, 10, 100000));
  return s;
}

control::FeedForwardController::Params read_feed_forward(io::Config& t) {
  control::FeedForwardController::Params p;
  p.alpha = t.number("alpha", p.alpha, io::Range::closed(0, 0.5));
  p.omega = t.number("omega", p.omega, io::Range::open(0, 10));
  return p;
}

control::FeedbackController::Params read_feedback(io::Config& t) {
  control::FeedbackController::Params p;
  p.alpha = t.number("alpha", p.alpha, io::Range::closed(0, 0.5));
  p.theta1 = t.number("theta1", p.theta1, io::Range::closed(0, 1));
  p.omega1 = t.number("omega1", p.omega1, io::Range::closed(0, 10));
  return p;
}

// ---- trials --------------------------------------------------------------------------------

using ControllerFactory = std::function<std::unique_ptr<Controller>()>;

struct TrialResult {
  analysis::Trial crossings;  // section states, in order
  bool fell = false;
  int footfalls = 0;
  double distance = 0;  // forward, along +x [m]
};

std::vector<TrialResult> run_trials(const Params& p, const EnvironmentOptions& o,
                                    const TrialSpec& s, const ControllerFactory& make,
                                    std::uint64_t seed, std::uint64_t stream, int threads,
                                    const std::string& label) {
  io::Progress progress(label, static_cast<std::size_t>(s.trials));
  return parallel::parallel_map(static_cast<std::size_t>(s.trials), threads, [&](std::size_t i) {
    Rng r(seed, stream + 2 * i);
    const double side = r.uniform() < 0.5 ? -1.0 : 1.0;
    const double roll = side * r.uniform(s.roll_min, s.roll_max);
    const double rate = r.uniform(-s.roll_rate_max, s.roll_rate_max);
    Environment env(p, o, seed, stream + 2 * i + 1);
    env.reset(roll, rate);
    auto controller = make();
    TrialResult t;
    t.fell = !env.run(s.duration, controller.get());
    for (const auto& c : env.crossings()) t.crossings.push_back(c.state);
    t.footfalls = env.footfalls();
    t.distance = env.coordinates().forward;
    progress.advance();
    return t;
  });
}

// Fits the return map of `results` with bootstrap intervals; writes eigenvalues_<key>.csv
// and the metrics <key>_*. `thesis` are the thesis's eigenvalue moduli (largest first).
void report_eigenvalues(RunContext& ctx, const std::string& key, const std::string& what,
                        const std::vector<TrialResult>& results, const TrialSpec& s,
                        const std::vector<double>& thesis, std::uint64_t stream) {
  std::vector<analysis::Trial> trials;
  int fell = 0, crossings = 0;
  for (const auto& r : results) {
    fell += r.fell ? 1 : 0;
    crossings += static_cast<int>(r.crossings.size());
    if (static_cast<int>(r.crossings.size()) >= s.skip + 3) trials.push_back(r.crossings);
  }
  io::Metrics& m = *ctx.metrics;
  m.add(key + "_trials", static_cast<double>(results.size())).note = what;
  m.add(key + "_trials_fell", static_cast<double>(fell));
  m.add(key + "_crossings", static_cast<double>(crossings)).note =
      "return-map crossings θ_roll = 0, θ̇_roll > 0, over all trials";
  analysis::ReturnMapFitOptions options;
  options.skip = s.skip;
  io::CsvTable csv{{"rank", "real", "imag", "modulus", "modulus_low", "modulus_high"}, {}};
  try {
    const auto boot = analysis::bootstrap_eigenvalues(trials, options, s.resamples, 0.95,
                                                      splitmix64(ctx.seed ^ stream), ctx.threads);
    for (std::size_t k = 0; k < boot.intervals.size(); ++k) {
      const auto& iv = boot.intervals[k];
      csv.add_row({double(k), iv.estimate.real(), iv.estimate.imag(), std::abs(iv.estimate),
                   iv.modulus_low, iv.modulus_high});
    }
    const auto& top = boot.intervals.front();
    auto& largest = m.add(key + "_largest_eigenvalue", std::abs(top.estimate));
    if (!thesis.empty()) largest.thesis = thesis.front();
    largest.note = "modulus; 95% bootstrap interval [" + std::to_string(top.modulus_low) + ", " +
                   std::to_string(top.modulus_high) + "] from " + std::to_string(boot.resamples) +
                   " resamples of whole trials";
    m.add(key + "_largest_eigenvalue_low", top.modulus_low);
    m.add(key + "_largest_eigenvalue_high", top.modulus_high);
    m.add(key + "_trials_used", static_cast<double>(boot.fit.trials_used));
    m.add(key + "_fit_residual_rms", boot.fit.residual_rms);
  } catch (const std::invalid_argument& e) {
    m.add(key + "_largest_eigenvalue", std::nan("")).note = std::string("not fitted: ") + e.what();
  }
  ctx.writer->write_csv("eigenvalues_" + key + ".csv", csv);
}

// ---- trajectories --------------------------------------------------------------------------

// Zero-phase 4th-order Butterworth low-pass (two RBJ biquads with the Butterworth Q's, run
// forward and backward), as the thesis filters Fig. 4-10 (8 Hz at 100 Hz). Written here: a
// dozen lines, where Debian's DSP libraries would add a dependency for one filter.
std::vector<double> butterworth_filtfilt(std::vector<double> x, double cutoff, double rate) {
  const double w0 = 2 * std::numbers::pi * cutoff / rate;
  for (double q :
       {1 / (2 * std::cos(std::numbers::pi / 8)), 1 / (2 * std::cos(3 * std::numbers::pi / 8))}) {
    const double alpha = std::sin(w0) / (2 * q), c = std::cos(w0), a0 = 1 + alpha;
    const double b0 = (1 - c) / 2 / a0, b1 = (1 - c) / a0, b2 = b0;
    const double a1 = -2 * c / a0, a2 = (1 - alpha) / a0;
    for (int pass = 0; pass < 2; ++pass) {
      // Start at rest on the first sample (no start-up transient).
      double x1 = x.empty() ? 0 : x.front(), x2 = x1, y1 = x1, y2 = x1;
      for (double& v : x) {
        const double y = b0 * v + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
        x2 = x1;
        x1 = v;
        y2 = y1;
        y1 = y;
        v = y;
      }
      std::reverse(x.begin(), x.end());
    }
  }
  return x;
}

struct Recording {
  io::CsvTable table{{"t", "roll", "roll_rate", "yaw", "left_pitch", "right_pitch", "body_pitch",
                      "left_ankle_roll", "right_ankle_roll", "forward"},
                     {}};
  std::vector<double> frame_times;
  std::vector<std::vector<double>> frames;  // qpos
  bool fell = false;
  int footfalls = 0;
  std::vector<models::walker3d::SectionCrossing> crossings;
};

Recording record(const Params& p, const EnvironmentOptions& o, Controller* controller, double roll,
                 double roll_rate, double duration, std::uint64_t seed, std::uint64_t stream) {
  Environment env(p, o, seed, stream);
  env.reset(roll, roll_rate);
  Recording rec;
  const double sample = 0.01, frame = 0.04;  // 100 Hz (the thesis's rate); 25 frames/s
  double next_sample = 0, next_frame = 0;
  const mjModel* m = env.walker().model().get();
  const mjData* d = env.walker().data().get();
  rec.fell = !env.run(duration, controller, [&](const Coordinates& c) {
    if (c.time + 1e-9 >= next_sample) {
      rec.table.add_row({c.time, c.roll, c.roll_rate, c.yaw, c.left_pitch, c.right_pitch,
                         c.body_pitch, c.ankle[0], c.ankle[1], c.forward});
      next_sample += sample;
    }
    if (c.time + 1e-9 >= next_frame) {
      rec.frame_times.push_back(c.time);
      rec.frames.emplace_back(d->qpos, d->qpos + m->nq);
      next_frame += frame;
    }
  });
  rec.footfalls = env.footfalls();
  rec.crossings = env.crossings();
  return rec;
}

void write_recording(RunContext& ctx, const Params& p, const Recording& rec,
                     const std::string& title, const std::string& prefix) {
  ctx.writer->write_csv(prefix + "trajectory.csv", rec.table);
  // Filtered roll and roll rate (4th-order Butterworth, 8 Hz, zero phase), as in 4.5.
  std::vector<double> t, roll, rate;
  for (const auto& row : rec.table.rows) {
    t.push_back(row[0]);
    roll.push_back(row[1]);
    rate.push_back(row[2]);
  }
  const auto froll = butterworth_filtfilt(roll, 8, 100), frate = butterworth_filtfilt(rate, 8, 100);
  io::CsvTable filtered{{"t", "roll", "roll_rate"}, {}};
  for (std::size_t k = 0; k < t.size(); ++k) filtered.add_row({t[k], froll[k], frate[k]});
  ctx.writer->write_csv(prefix + "roll_filtered.csv", filtered);

  models::walker3d::Walker w(p);
  mujoco::Data scratch(w.model());
  io::Animation a = mujoco::make_animation(w.model().get(), scratch.get(), rec.frame_times,
                                           rec.frames, title, p.ramp_slope);
  // Traces at the frame times, from the 100 Hz table (every 4th sample).
  io::Animation::Trace roll_trace{"roll (rad)", {}}, pitch_trace{"left leg pitch (rad)", {}};
  for (double ft : rec.frame_times) {
    const auto it = std::lower_bound(t.begin(), t.end(), ft - 1e-9);
    const std::size_t k = std::min<std::size_t>(it - t.begin(), t.size() - 1);
    roll_trace.values.push_back(roll[k]);
    pitch_trace.values.push_back(rec.table.rows[k][4]);
  }
  a.traces = {roll_trace, pitch_trace};
  ctx.writer->write_text(prefix + "animation.json", a.to_json().dump());
}

// Steady-state summary of a recording over its last `window` seconds.
void report_cycle(RunContext& ctx, const std::string& key, const Recording& rec, double window) {
  io::Metrics& m = *ctx.metrics;
  const double end = rec.table.rows.empty() ? 0 : rec.table.rows.back()[0];
  double peak = 0;
  for (const auto& row : rec.table.rows) {
    if (row[0] >= end - window) peak = std::max(peak, std::abs(row[1]));
  }
  int n = 0;
  double first = 0, last = 0, rate_sum = 0;
  for (const auto& c : rec.crossings) {
    if (c.at.time < end - window) continue;
    if (n == 0) first = c.at.time;
    last = c.at.time;
    rate_sum += c.at.roll_rate;
    ++n;
  }
  m.add(key + "_fell", rec.fell ? 1.0 : 0.0).note = "1 if the robot fell during the trajectory";
  m.add(key + "_roll_amplitude", peak, "rad").note = "peak |roll| over the last window";
  m.add(key + "_step_frequency", n >= 2 ? (n - 1) / (last - first) : 0.0, "Hz").note =
      "return-map crossings per second over the last window (one per roll cycle)";
  m.add(key + "_section_roll_rate", n ? rate_sum / n : std::nan(""), "rad/s").note =
      "mean θ̇_roll at the crossings θ_roll = 0 over the last window";
  m.add(key + "_footfalls", static_cast<double>(rec.footfalls));
}

}  // namespace

// ---- Fig. 4-10 -----------------------------------------------------------------------------

void run_fig4_10(io::Config& config, RunContext& ctx) {
  const Params walker = read_walker(config.table("walker"), models::walker3d::passive_walker());
  const EnvironmentOptions env = read_environment(config.table("environment"), walker.timestep);
  io::Config& traj = config.table("trajectory");
  const double initial_roll = traj.number("initial_roll", 0.15, io::Range::closed(0, 0.6));
  const double duration = traj.number("duration", 20, io::Range::open(0, 1e4));
  const TrialSpec spec = read_trials(config.table("stability"), TrialSpec{});
  const double steep =
      config.table("stability").number("second_slope", 0.035, io::Range::open(-0.2, 0.2));
  io::Config& basin = config.table("basin");
  const double basin_max = basin.number("roll_max", 0.6, io::Range::open(0, 1.2));
  const int basin_points = static_cast<int>(basin.integer("points", 25, 2, 10000));
  const double basin_duration = basin.number("duration", 20, io::Range::open(5, 1e4));
  ctx.parameters_read();

  const Recording rec = record(walker, env, nullptr, initial_roll, 0, duration, ctx.seed, 1);
  write_recording(ctx, walker, rec,
                  "Passive walker down " + std::to_string(walker.ramp_slope) + " rad (Fig. 4-10)",
                  "");
  report_cycle(ctx, "trajectory", rec, std::min(10.0, duration / 2));

  const ControllerFactory none = [] { return std::unique_ptr<Controller>(); };
  const auto shallow =
      run_trials(walker, env, spec, none, ctx.seed, 1000000, ctx.threads, "fig4-10 trials, ramp");
  report_eigenvalues(ctx, "slope_0_027", "noisy trials down the first slope", shallow, spec,
                     {0.88, 0.87, 0.75, 0.70, 0.34}, 11);
  Params steep_walker = walker;
  steep_walker.ramp_slope = steep;
  const auto steep_results = run_trials(steep_walker, env, spec, none, ctx.seed, 2000000,
                                        ctx.threads, "fig4-10 trials, steeper ramp");
  report_eigenvalues(ctx, "slope_0_035", "noisy trials down the second slope", steep_results, spec,
                     {0.88, 0.70, 0.43, 0.36, 0.21}, 12);

  // Domain of attraction in initial roll: at rest, every other coordinate zero.
  io::Progress progress("fig4-10 domain of attraction", static_cast<std::size_t>(basin_points));
  const auto outcomes = parallel::parallel_map(
      static_cast<std::size_t>(basin_points), ctx.threads, [&](std::size_t i) {
        const double roll = basin_max * static_cast<double>(i) / (basin_points - 1);
        Environment e(walker, env, ctx.seed, 3000000 + i);
        e.reset(roll, 0);
        int late_footfalls = 0, at_window = -1;
        const bool ok = e.run(basin_duration, nullptr, [&](const Coordinates& c) {
          if (at_window < 0 && c.time >= basin_duration - 5) at_window = e.footfalls();
        });
        if (at_window >= 0) late_footfalls = e.footfalls() - at_window;
        progress.advance();
        // 0 stands (no steps in the last 5 s), 1 walks, 2 falls.
        const double outcome = !ok ? 2 : (late_footfalls >= 4 ? 1 : 0);
        return std::vector<double>{roll, outcome, double(e.footfalls()), e.coordinates().forward};
      });
  io::CsvTable basin_csv{{"initial_roll", "outcome", "footfalls", "distance"}, {}};
  double stand_max = -1, walk_min = -1, walk_max = -1, fall_min = -1;
  for (const auto& row : outcomes) {
    basin_csv.add_row(row);
    const double r = row[0];
    if (row[1] == 0 && walk_min < 0) stand_max = r;
    if (row[1] == 1) {
      if (walk_min < 0) walk_min = r;
      walk_max = r;
    }
    if (row[1] == 2 && fall_min < 0) fall_min = r;
  }
  ctx.writer->write_csv("basin.csv", basin_csv);
  io::Metrics& m = *ctx.metrics;
  const double phi = walker.inner_edge_angle;
  auto& sm = m.add("basin_stands_below", stand_max, "rad");
  sm.thesis = 1.25 * phi;
  sm.note = "largest sampled initial roll that came to rest (thesis: below about 1.25φ)";
  auto& wmin = m.add("basin_walks_from", walk_min, "rad");
  wmin.thesis = 2 * phi;
  wmin.note = "smallest sampled initial roll that walked (thesis: from 2φ)";
  auto& wmax = m.add("basin_walks_to", walk_max, "rad");
  wmax.thesis = 0.49;
  wmax.note = "largest sampled initial roll that walked (thesis: up to ψ = 0.49 rad)";
  m.add("basin_falls_from", fall_min, "rad").note =
      "smallest sampled initial roll that fell (-1: none fell)";
  m.add("phi", phi, "rad").note = "inner-edge angle φ of the feet";
}

// ---- Figs. 5-2 and 5-3 ---------------------------------------------------------------------

namespace {

void run_limit_cycle(io::Config& config, RunContext& ctx, bool feedback) {
  Params walker = models::walker3d::toddler();
  walker.ramp_slope = 0;  // flat ground
  walker = read_walker(config.table("walker"), walker);
  const EnvironmentOptions env = read_environment(config.table("environment"), walker.timestep);
  io::Config& traj = config.table("trajectory");
  const double initial_roll = traj.number("initial_roll", 0.15, io::Range::closed(0, 0.6));
  const double initial_rate = traj.number("initial_roll_rate", 0, io::Range::closed(-5, 5));
  const double duration = traj.number("duration", 30, io::Range::open(0, 1e4));
  std::unique_ptr<Controller> c;
  if (feedback) {
    c = std::make_unique<control::FeedbackController>(read_feedback(config.table("controller")));
  } else {
    c = std::make_unique<control::FeedForwardController>(
        read_feed_forward(config.table("controller")));
  }
  ctx.parameters_read();
  const Recording rec =
      record(walker, env, c.get(), initial_roll, initial_rate, duration, ctx.seed, 1);
  write_recording(ctx, walker, rec,
                  feedback ? "Toddler, feedback controller (Fig. 5-3)"
                           : "Toddler, feed-forward controller (Fig. 5-2)",
                  "");
  report_cycle(ctx, "cycle", rec, std::min(10.0, duration / 2));
}

}  // namespace

void run_fig5_2(io::Config& config, RunContext& ctx) { run_limit_cycle(config, ctx, false); }

void run_fig5_3(io::Config& config, RunContext& ctx) { run_limit_cycle(config, ctx, true); }

// ---- Table 5.7 -----------------------------------------------------------------------------

void run_table5_7(io::Config& config, RunContext& ctx) {
  Params ramp = models::walker3d::toddler();
  ramp.ramp_slope = 0.027;
  ramp = read_walker(config.table("passive"), ramp);
  Params flat = models::walker3d::toddler();
  flat.ramp_slope = 0;
  flat = read_walker(config.table("flat"), flat);
  const EnvironmentOptions env = read_environment(config.table("environment"), flat.timestep);
  TrialSpec defaults;
  defaults.trials = 40;
  const TrialSpec spec = read_trials(config.table("trials"), defaults);
  const auto ff = read_feed_forward(config.table("feed_forward"));
  const auto fb = read_feedback(config.table("feedback"));
  std::string learned = config.table("learned").string("policy", "");
  std::optional<ToddlerPolicyFile> policy;  // read before the trials, so a bad file fails fast
  if (!learned.empty()) {
    const std::filesystem::path path = input_path(learned);
    if (!std::filesystem::exists(path)) {
      throw io::ConfigError("learned.policy: no such file '" + learned +
                            "' (a policy file written by fig5-4, or \"\" to omit the row)");
    }
    learned = path.string();
    try {
      policy = ToddlerPolicyFile::load(learned);
    } catch (const std::exception& e) {
      throw io::ConfigError(std::string("learned.policy: ") + e.what());
    }
  }
  ctx.parameters_read();

  const auto passive = run_trials(
      ramp, env, spec, [] { return std::unique_ptr<Controller>(); }, ctx.seed, 1000000, ctx.threads,
      "table5-7 passive");
  report_eigenvalues(ctx, "passive", "Toddler, servos at zero, down the ramp", passive, spec,
                     {0.88, 0.88, 0.75, 0.66, 0.66, 0.54, 0.36, 0.32, 0.32}, 21);
  const auto feed_forward = run_trials(
      flat, env, spec,
      [&] { return std::unique_ptr<Controller>(new control::FeedForwardController(ff)); }, ctx.seed,
      2000000, ctx.threads, "table5-7 feed-forward");
  report_eigenvalues(ctx, "feed_forward", "Toddler, feed-forward oscillator, flat ground",
                     feed_forward, spec, {0.80, 0.60, 0.49, 0.49, 0.36, 0.25, 0.20, 0.20, 0.01},
                     22);
  const auto feedback = run_trials(
      flat, env, spec,
      [&] { return std::unique_ptr<Controller>(new control::FeedbackController(fb)); }, ctx.seed,
      3000000, ctx.threads, "table5-7 feedback");
  report_eigenvalues(ctx, "feedback", "Toddler, feedback state machine, flat ground", feedback,
                     spec, {0.78, 0.69, 0.69, 0.36, 0.25, 0.20, 0.20, 0.01}, 23);
  // One passive trajectory down the ramp for animation.json.
  const Recording rec = record(ramp, env, nullptr, 0.15, 0, 10, ctx.seed, 5000000);
  write_recording(ctx, ramp, rec, "Toddler, servos at zero, down the ramp (Table 5.7)", "");
  io::Metrics& m = *ctx.metrics;
  if (!policy) {
    m.add("learned_row", 0).note = "omitted: no learned.policy file configured";
    return;
  }
  const auto results = run_trials(
      flat, env, spec,
      [&]() -> std::unique_ptr<Controller> {
        return std::make_unique<ToddlerPolicyController>(*policy);
      },
      ctx.seed, 4000000, ctx.threads, "table5-7 learned");
  m.add("learned_row", 1).note = "learned policy from " + learned;
  report_eigenvalues(ctx, "learned", "Toddler, learned policy, flat ground", results, spec,
                     {0.74, 0.74, 0.53, 0.53, 0.43, 0.30, 0.30, 0.15, 0.07}, 24);
}

}  // namespace gaitlab::experiments
