#include "gaitlab/experiments/walker_reports.h"

#include <algorithm>
#include <cmath>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/mujoco/animation.h"
#include "gaitlab/util/butterworth.h"
#include "gaitlab/util/random.h"

namespace gaitlab::experiments {

using models::walker3d::Params;
using models::walker3d::Recording;
using models::walker3d::TrialResult;
using models::walker3d::TrialSpec;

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

void record_limit_cycle(io::Config& config, RunContext& ctx,
                        models::walker3d::Controller& controller, const std::string& title) {
  const Params walker = models::walker3d::read_walker(config.table("walker"),
                                                      models::walker3d::toddler_on_flat_ground());
  const auto env = models::walker3d::read_environment(config.table("environment"), walker.timestep);
  const auto run = models::walker3d::read_recording(config.table("trajectory"), {});
  ctx.parameters_read();
  const Recording rec = models::walker3d::record(walker, env, &controller, run.initial_roll,
                                                 run.initial_roll_rate, run.duration, ctx.seed, 1);
  write_recording(ctx, walker, rec, title, "");
  report_cycle(ctx, "cycle", rec, std::min(10.0, run.duration / 2));
}

}  // namespace gaitlab::experiments
