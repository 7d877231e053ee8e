#include "gaitlab/experiments/walker_reports.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/mujoco/animation.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/util/butterworth.h"
#include "gaitlab/util/random.h"
#include "gaitlab/util/short_number.h"

namespace gaitlab::experiments {

using models::walker3d::Params;
using models::walker3d::Recording;
using models::walker3d::TrialResult;
using models::walker3d::TrialSpec;

namespace {

// The same trials without yaw and yaw rate (components 0 and 3 of the section state).
std::vector<analysis::Trial> without_yaw(const std::vector<analysis::Trial>& trials) {
  std::vector<analysis::Trial> out;
  for (const auto& t : trials) {
    analysis::Trial u;
    for (const auto& x : t) {
      Eigen::VectorXd y(x.size() - 2);
      y << x.segment(1, 2), x.segment(4, x.size() - 4);
      u.push_back(y);
    }
    out.push_back(std::move(u));
  }
  return out;
}

// section_spread_<key>.csv and <key>_sensed_spread_ratio_max (section_spread).
void report_spread(RunContext& ctx, const std::string& key,
                   const std::vector<analysis::Trial>& sensed,
                   const std::vector<analysis::Trial>& truth, int skip) {
  const SectionSpread spread = section_spread(sensed, truth, skip);
  io::CsvTable csv{{"component", "sensed_spread", "true_spread", "ratio"}, {}};
  for (Eigen::Index i = 0; i < spread.sensed.size(); ++i) {
    csv.add_row({double(i), spread.sensed[i], spread.truth[i], spread.ratio[i]});
  }
  ctx.writer->write_csv("section_spread_" + key + ".csv", csv);
  auto& m = ctx.metrics->add(key + "_sensed_spread_ratio_max", spread.ratio_max);
  m.note = spread.worst < 0
               ? "no component varies"
               : std::string("the largest sensed-to-true spread of a section component (") +
                     models::walker3d::Environment::section_component_name(spread.worst) +
                     ") about its trial's mean: the sensor noise against the gait's deviations, "
                     "which least squares takes for signal (section_spread_" +
                     key + ".csv has every component)";
}

// One fit with bootstrap intervals: eigenvalues_<name>.csv and the metrics
// <name>_largest_eigenvalue{,_low,_high}, <name>_trials_used, <name>_fit_residual_rms.
// `thesis` (NaN: none) is compared within 0.05. Returns the fit on all trials, or nothing (a
// NaN metric saying why) if it cannot be fitted.
std::optional<analysis::ReturnMapFit> fit_and_report(RunContext& ctx, const std::string& name,
                                                     const std::vector<analysis::Trial>& trials,
                                                     const analysis::ReturnMapFitOptions& options,
                                                     const TrialSpec& s, std::uint64_t seed,
                                                     const std::string& how, double thesis) {
  io::Metrics& m = *ctx.metrics;
  io::CsvTable csv{{"rank", "real", "imag", "modulus", "modulus_low", "modulus_high"}, {}};
  std::optional<analysis::ReturnMapFit> fit;
  try {
    const auto boot = analysis::bootstrap_eigenvalues(trials, options, s.resamples, 0.95, seed,
                                                      ctx.threads, parallel::MpiWorld{});
    for (std::size_t k = 0; k < boot.intervals.size(); ++k) {
      const auto& iv = boot.intervals[k];
      csv.add_row({double(k), iv.estimate.real(), iv.estimate.imag(), std::abs(iv.estimate),
                   iv.modulus_low, iv.modulus_high});
    }
    const auto& top = boot.intervals.front();
    auto& largest = m.add(name + "_largest_eigenvalue", std::abs(top.estimate));
    if (std::isfinite(thesis)) {
      largest.thesis = thesis;
      largest.tolerance = 0.05;  // issue 13's agreement for the largest eigenvalue
    }
    largest.note = "modulus; " + how + "; 95% bootstrap interval [" +
                   std::to_string(top.modulus_low) + ", " + std::to_string(top.modulus_high) +
                   "] from " + std::to_string(boot.resamples) + " resamples of whole trials";
    m.add(name + "_largest_eigenvalue_low", top.modulus_low);
    m.add(name + "_largest_eigenvalue_high", top.modulus_high);
    m.add(name + "_trials_used", static_cast<double>(boot.fit.trials_used));
    m.add(name + "_fit_residual_rms", boot.fit.residual_rms);
    fit = boot.fit;
  } catch (const std::invalid_argument& e) {
    m.add(name + "_largest_eigenvalue", std::nan("")).note = std::string("not fitted: ") + e.what();
  }
  ctx.writer->write_csv("eigenvalues_" + name + ".csv", csv);
  return fit;
}

// The mode of `modes` with the largest share (its index; 0 if `modes` is empty).
std::size_t largest_share(const std::vector<analysis::ModeShare>& modes) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < modes.size(); ++k) {
    if (modes[k].share > modes[best].share) best = k;
  }
  return best;
}

}  // namespace

SectionSpread section_spread(const std::vector<analysis::Trial>& sensed,
                             const std::vector<analysis::Trial>& truth, int skip) {
  SectionSpread out;
  out.sensed = analysis::trial_deviation_spread(sensed, skip);
  out.truth = analysis::trial_deviation_spread(truth, skip);
  if (out.sensed.size() != out.truth.size()) return {};
  out.ratio = Eigen::VectorXd::Constant(out.sensed.size(), std::nan(""));
  for (Eigen::Index i = 0; i < out.sensed.size(); ++i) {
    if (!(out.truth[i] > 0)) continue;
    out.ratio[i] = out.sensed[i] / out.truth[i];
    if (out.worst < 0 || out.ratio[i] > out.ratio_max) {
      out.worst = static_cast<int>(i);
      out.ratio_max = out.ratio[i];
    }
  }
  return out;
}

double largest_eigenvalue_modulus(const std::vector<analysis::Trial>& trials,
                                  const analysis::ReturnMapFitOptions& options) {
  try {
    return std::abs(analysis::fit_linear_return_map(trials, options).eigenvalues[0]);
  } catch (const std::invalid_argument&) {
    return std::nan("");
  }
}

TrialsSummary summarize_trials(const std::vector<TrialResult>& results, int skip) {
  TrialsSummary out;
  for (const auto& r : results) {
    out.fell += r.fell ? 1 : 0;
    out.crossings += static_cast<int>(r.crossings.size());
  }
  out.largest_eigenvalue = largest_eigenvalue_modulus(
      models::walker3d::fittable_trials(results, skip, &TrialResult::sensed),
      models::walker3d::thesis_fit_options(skip));
  out.true_state_largest_eigenvalue = largest_eigenvalue_modulus(
      models::walker3d::fittable_trials(results, skip, &TrialResult::crossings),
      models::walker3d::true_state_fit_options(skip));
  return out;
}

std::optional<PipelineFit> report_eigenvalues(RunContext& ctx, const std::string& key,
                                              const std::string& what,
                                              const std::vector<TrialResult>& results,
                                              const TrialSpec& s, const std::vector<double>& thesis,
                                              std::uint64_t stream) {
  int fell = 0, crossings = 0, sensed = 0;
  for (const auto& r : results) {
    fell += r.fell ? 1 : 0;
    crossings += static_cast<int>(r.crossings.size());
    sensed += static_cast<int>(r.sensed.size());
  }
  io::Metrics& m = *ctx.metrics;
  m.add(key + "_trials", static_cast<double>(results.size())).note = what;
  m.add(key + "_trials_fell", static_cast<double>(fell));
  m.add(key + "_crossings", static_cast<double>(crossings)).note =
      "return-map crossings θ_roll = 0, θ̇_roll > 0 of the true state, over all trials";
  m.add(key + "_sensed_crossings", static_cast<double>(sensed)).note =
      "the crossings found in the filtered sensor log (those within 2/cutoff of a log's ends "
      "left out)";
  const double thesis_largest = thesis.empty() ? std::nan("") : thesis.front();
  const std::uint64_t seed = splitmix64(ctx.seed ^ stream);

  // The thesis's pipeline (4.5), the reported one: sensed states, one equilibrium per trial.
  const analysis::ReturnMapFitOptions thesis_way = models::walker3d::thesis_fit_options(s.skip);
  const auto sensed_trials =
      models::walker3d::fittable_trials(results, s.skip, &TrialResult::sensed);
  const std::string filter = "sensor log at " + short_number(s.sensor.sample_rate) + " Hz with " +
                             short_number(s.sensor.vibration_frequency) + " Hz vibration of " +
                             short_number(s.sensor.vibration_rms) +
                             " rad RMS, 4th-order Butterworth at " + short_number(s.sensor.cutoff) +
                             " Hz, equilibrium per trial";
  const auto fit = fit_and_report(ctx, key, sensed_trials, thesis_way, s, seed,
                                  "the thesis's pipeline: " + filter, thesis_largest);

  // Beside it: the true simulated state, fixed effects (unbiased for converging trials).
  const analysis::ReturnMapFitOptions fixed_effects =
      models::walker3d::true_state_fit_options(s.skip);
  const auto true_trials =
      models::walker3d::fittable_trials(results, s.skip, &TrialResult::crossings);
  fit_and_report(ctx, key + "_true_state", true_trials, fixed_effects, s, seed,
                 "true simulated state, fixed-effects fit", thesis_largest);

  report_spread(ctx, key, sensed_trials, true_trials, s.skip);

  // The spectrum without yaw, and the yaw mode: the mode whose eigenvector (in units of each
  // component's spread) has the largest share in yaw and yaw rate.
  fit_and_report(ctx, key + "_no_yaw", without_yaw(sensed_trials), thesis_way, s, seed,
                 "the thesis's pipeline without yaw and yaw rate", std::nan(""));
  if (!fit) return std::nullopt;
  PipelineFit pipeline{*fit, analysis::component_spread(sensed_trials)};
  const auto modes = analysis::mode_shares(pipeline.fit.a, pipeline.scale, {0, 3});
  const std::size_t yaw = largest_share(modes);
  auto& ym = m.add(key + "_yaw_mode_eigenvalue", std::abs(modes[yaw].eigenvalue));
  ym.note = "the yaw mode: rank " + std::to_string(yaw + 1) + " of " +
            std::to_string(modes.size()) + " by modulus; yaw and yaw rate hold " +
            std::to_string(static_cast<int>(std::lround(100 * modes[yaw].share))) +
            "% of its eigenvector (each component in units of its spread)";
  m.add(key + "_yaw_mode_share", modes[yaw].share);
  m.add(key + "_yaw_mode_rank", static_cast<double>(yaw + 1));
  return pipeline;
}

void report_modes(RunContext& ctx, const std::string& key,
                  const std::optional<PipelineFit>& pipeline, double thesis_angle) {
  if (!pipeline) return;
  const analysis::ReturnMapFit& fit = pipeline->fit;
  const Eigen::VectorXd& scale = pipeline->scale;
  const bool toddler = scale.size() == 9;  // the 9-D section has the computer's pitch (7, 8)
  struct Group {
    const char* name;
    std::vector<int> components;  // Environment::section_state's order
  };
  std::vector<Group> groups = {{"yaw", {0, 3}}, {"leg_pitch", {1, 2, 4, 5}}, {"roll_rate", {6}}};
  if (toddler) groups.push_back({"body_pitch", {7, 8}});
  io::Metrics& m = *ctx.metrics;
  for (const auto& g : groups) {
    const auto modes = analysis::mode_shares(fit.a, scale, g.components);
    m.add(key + "_largest_mode_" + g.name + "_share", modes.front().share).note =
        std::string("the share of ") + g.name +
        " in the largest mode's eigenvector (the thesis's pipeline; each component in units of "
        "its spread)";
  }
  if (!toddler) m.add(key + "_largest_mode_body_pitch_share", 0.0).note = "no body pitch (7-D)";
  const std::complex<double> top = fit.eigenvalues[0];
  auto& angle = m.add(key + "_largest_mode_angle", std::abs(std::arg(top)), "rad");
  angle.note =
      "|arg| of the largest eigenvalue: 0 for a real mode, the rotation per step of an "
      "oscillating one";
  if (std::isfinite(thesis_angle)) angle.thesis = thesis_angle;
  const auto mode_of = [&](const std::string& name, const std::vector<int>& components,
                           const std::string& what) {
    const auto modes = analysis::mode_shares(fit.a, scale, components);
    const std::size_t k = largest_share(modes);
    m.add(key + "_" + name + "_mode_eigenvalue", std::abs(modes[k].eigenvalue)).note =
        "modulus of the mode with the largest share of " + what + " (" +
        std::to_string(static_cast<int>(std::lround(100 * modes[k].share))) + "%), rank " +
        std::to_string(k + 1) + " of " + std::to_string(modes.size());
  };
  mode_of("roll_rate", {6}, "the roll rate, the gait's energy");
  if (toddler) mode_of("body_pitch", {7, 8}, "the computer's pitch and its rate");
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

LimitCycleSetup read_limit_cycle_setup(io::Config& config) {
  LimitCycleSetup s;
  s.walker = models::walker3d::read_walker(config.table("walker"),
                                           models::walker3d::toddler_on_flat_ground());
  s.environment =
      models::walker3d::read_environment(config.table("environment"), s.walker.timestep);
  s.run = models::walker3d::read_recording(config.table("trajectory"), {});
  return s;
}

void record_limit_cycle(RunContext& ctx, const LimitCycleSetup& s,
                        models::walker3d::Controller& controller, const std::string& title) {
  const Recording rec =
      models::walker3d::record(s.walker, s.environment, &controller, s.run.initial_roll,
                               s.run.initial_roll_rate, s.run.duration, ctx.seed, 1);
  write_recording(ctx, s.walker, rec, title, "");
  report_cycle(ctx, "cycle", rec, std::min(10.0, s.run.duration / 2));
}

void record_limit_cycle(io::Config& config, RunContext& ctx,
                        models::walker3d::Controller& controller, const std::string& title) {
  const LimitCycleSetup setup = read_limit_cycle_setup(config);
  ctx.parameters_read();
  record_limit_cycle(ctx, setup, controller, title);
}

}  // namespace gaitlab::experiments
