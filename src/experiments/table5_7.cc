#include "gaitlab/experiments/table5_7.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/experiments/walker_reports.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/models/toddler/policy.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/util/random.h"
#include "gaitlab/util/short_number.h"

namespace gaitlab::experiments {

namespace w3 = models::walker3d;

namespace {

// The policy file named by learned.policy ("" for none), read before the trials so that a bad
// file fails fast.
std::optional<w3::ToddlerPolicyFile> read_learned_policy(io::Config& table, std::string& path) {
  path = table.required_string("policy");
  if (path.empty()) return std::nullopt;
  const std::filesystem::path found = input_path(path);
  if (!std::filesystem::exists(found)) {
    throw io::ConfigError("learned.policy: no such file '" + path +
                          "' (a policy file written by fig5-4, or \"\" to omit the row)");
  }
  path = found.string();
  try {
    return w3::ToddlerPolicyFile::load(path);
  } catch (const std::exception& e) {
    throw io::ConfigError(std::string("learned.policy: ") + e.what());
  }
}

// A factory of fresh controllers of type C with parameters p, for run_trials.
template <class C, class P>
w3::ControllerFactory make(const P& p) {
  return [p] { return std::unique_ptr<w3::Controller>(new C(p)); };
}

// For a sweep: the factory of controllers C with parameters p but `field` set to the value.
template <class C, class P>
std::function<w3::ControllerFactory(double)> varying(const P& p, double P::*field) {
  return [p, field](double value) {
    P at = p;
    at.*field = value;
    return make<C>(at);
  };
}

/// A sweep of one of a hand-designed controller's parameters ([omega_sweep] and [alpha_sweep]
/// of the feed-forward oscillator, [feedback_sweep] of the state machine): the controller at
/// each of `values` (none: no sweep), in `replicates` independent sets of `trials` trials of
/// [trials]' kind; within a set every value runs on the same starts and disturbances (common
/// random numbers).
struct ControllerSweep {
  std::vector<double> values;  // each in the key's range, at most 20
  int trials = 60;             // per value and set, in [2, 1000]
  int replicates = 3;          // sets, in [1, 10]
};

ControllerSweep read_sweep(io::Config& t, const char* key, io::Range range) {
  ControllerSweep s;
  s.values = t.numbers(key, {}, range, 0, 20);
  s.trials = static_cast<int>(t.integer("trials", s.trials, 2, 1000));
  s.replicates = static_cast<int>(t.integer("replicates", s.replicates, 1, 10));
  return s;
}

/// The index of the smallest finite `value[i]` with `allowed[i]`, or -1.
int smallest_allowed(const std::vector<double>& value, const std::vector<bool>& allowed) {
  int best = -1;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (allowed[i] && std::isfinite(value[i]) && (best < 0 || value[i] < value[best])) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

/// What a sweep measured at each value: the largest eigenvalue through the thesis's pipeline
/// and of the true state (fixed effects), each the mean over the sets (NaN if a set could not
/// be fitted), the trials that fell over all sets, and each set's own value of the smallest
/// true-state eigenvalue among its values without falls (-1: none).
struct SweepResult {
  std::vector<double> sensed, truth;
  std::vector<int> fell;
  std::vector<int> set_best;
  /// Per value, whether no trial of any set fell.
  std::vector<bool> without_falls() const {
    std::vector<bool> out;
    for (const int f : fell) out.push_back(f == 0);
    return out;
  }
};

/// The smallest and largest finite value of `v` (NaN, NaN if none is finite).
std::pair<double, double> finite_range(const std::vector<double>& v) {
  double low = std::nan(""), high = std::nan("");
  for (const double x : v) {
    if (!std::isfinite(x)) continue;
    low = std::isnan(low) ? x : std::min(low, x);
    high = std::isnan(high) ? x : std::max(high, x);
  }
  return {low, high};
}

/// Runs `sweep` under `name` (its CSV and progress label) with the controller
/// `controller_at(value)` for each value of the parameter `key` [`unit`], on trial streams from
/// `stream`; writes <name>.csv (per set and value: the trials, those that fell, the crossings
/// and both eigenvalues).
SweepResult run_sweep(RunContext& ctx, const ControllerSweep& sweep, const std::string& name,
                      const std::string& key, const std::string& unit, std::uint64_t stream,
                      const std::function<w3::ControllerFactory(double)>& controller_at,
                      const w3::Params& flat, const w3::EnvironmentOptions& env,
                      w3::TrialSpec spec) {
  spec.trials = sweep.trials;
  io::CsvTable csv{{key, "replicate", "trials", "trials_fell", "crossings", "largest_eigenvalue",
                    "true_state_largest_eigenvalue"},
                   {}};
  const std::size_t n = sweep.values.size();
  SweepResult out{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<int>(n, 0),
                  std::vector<int>()};
  for (int r = 0; r < sweep.replicates; ++r) {
    std::vector<double> truth(n);
    std::vector<bool> steady(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto results =
          w3::run_trials(flat, env, spec, controller_at(sweep.values[i]), ctx.seed,
                         stream + 100000 * static_cast<std::uint64_t>(r), ctx.threads,
                         "table5-7 " + name + " " + key + " " + short_number(sweep.values[i]) +
                             " " + unit + ", set " + std::to_string(r + 1),
                         parallel::MpiWorld{});
      const TrialsSummary trials = summarize_trials(results, spec.skip);
      truth[i] = trials.true_state_largest_eigenvalue;
      steady[i] = trials.fell == 0;
      out.fell[i] += trials.fell;
      out.truth[i] += truth[i] / sweep.replicates;
      out.sensed[i] += trials.largest_eigenvalue / sweep.replicates;
      csv.add_row({sweep.values[i], static_cast<double>(r), static_cast<double>(results.size()),
                   static_cast<double>(trials.fell), static_cast<double>(trials.crossings),
                   trials.largest_eigenvalue, truth[i]});
    }
    out.set_best.push_back(smallest_allowed(truth, steady));
  }
  ctx.writer->write_csv(name + ".csv", csv);
  return out;
}

/// [omega_sweep] (5.3.1: "the best entrainment occurred when the controller was a little
/// slower than the passive step frequency (ω = 0.55 Hz for our robot stepping at 0.8 Hz)"):
/// omega_sweep.csv and the omega_sweep_* metrics. The best entrainment is taken as the fastest
/// convergence: the frequency of the smallest true-state largest eigenvalue, averaged over the
/// sets, among those at which no trial of any set fell; each set's own best says how well the
/// trials determine it.
void omega_sweep(RunContext& ctx, const ControllerSweep& sweep, const w3::Params& flat,
                 const w3::EnvironmentOptions& env, const w3::TrialSpec& spec,
                 const control::FeedForwardController::Params& ff) {
  if (sweep.values.empty()) return;
  const SweepResult r = run_sweep(
      ctx, sweep, "omega_sweep", "omega", "Hz", 6000000,
      varying<control::FeedForwardController>(ff, &control::FeedForwardController::Params::omega),
      flat, env, spec);
  const std::size_t n = sweep.values.size();
  const std::vector<bool> no_falls = r.without_falls();
  const int best = smallest_allowed(r.truth, no_falls);
  int agreeing = 0;
  double lowest = -1, highest = -1;  // the sets' own bests [Hz]
  for (const int b : r.set_best) {
    agreeing += b >= 0 && b == best ? 1 : 0;
    if (b < 0) continue;
    const double w = sweep.values[static_cast<std::size_t>(b)];
    lowest = lowest < 0 ? w : std::min(lowest, w);
    highest = std::max(highest, w);
  }
  io::Metrics& m = *ctx.metrics;
  const std::string of = "of " + std::to_string(n) + " frequencies";
  const std::string sets =
      std::to_string(sweep.replicates) + " sets of " + std::to_string(sweep.trials) + " trials";
  auto& w = m.add("omega_sweep_best_omega", best < 0 ? -1.0 : sweep.values[best], "Hz");
  w.thesis = 0.55;
  w.note = of +
           ", the one whose trials converge fastest (the smallest true-state largest "
           "eigenvalue, the mean over " +
           sets +
           ") among those at which no trial fell (-1: none); thesis 5.3.1: best near "
           "0.55 Hz, a little slower than its robot's 0.8 Hz";
  m.add("omega_sweep_best_omega_sets_agreeing", static_cast<double>(agreeing)).note =
      "of the " + std::to_string(sweep.replicates) +
      " sets, those whose own fastest frequency without falls is omega_sweep_best_omega";
  m.add("omega_sweep_set_best_omega_low", lowest, "Hz").note =
      "the lowest of the sets' own fastest frequencies (-1: none)";
  m.add("omega_sweep_set_best_omega_high", highest, "Hz").note = "the highest of them";
  auto& e = m.add("omega_sweep_best_largest_eigenvalue", best < 0 ? std::nan("") : r.sensed[best]);
  e.thesis = 0.80;
  e.tolerance = 0.05;  // issue 13's agreement for the largest eigenvalue
  e.note = "the thesis's pipeline at omega_sweep_best_omega, the mean over the sets";
  m.add("omega_sweep_best_true_state_largest_eigenvalue", best < 0 ? std::nan("") : r.truth[best])
      .note = "the true state's fit at omega_sweep_best_omega, the mean over the sets";
  int falling = 0;
  for (const bool steady : no_falls) falling += steady ? 0 : 1;
  m.add("omega_sweep_frequencies_with_falls", static_cast<double>(falling)).note =
      of + ", those at which a trial of some set fell";
}

/// [alpha_sweep]: the thesis gives the oscillator's frequency (0.55 Hz) but not its gain α, so
/// the feed-forward row's 0.80 is matched against every α of the sweep at feed_forward's ω:
/// alpha_sweep.csv and the alpha_sweep_* metrics, among them the α whose pipeline eigenvalue
/// (the mean over the sets) comes closest to the thesis's 0.80 with no trial fallen, and the
/// range of that eigenvalue over the sweep (the trade-off when no α meets it).
void alpha_sweep(RunContext& ctx, const ControllerSweep& sweep, const w3::Params& flat,
                 const w3::EnvironmentOptions& env, const w3::TrialSpec& spec,
                 const control::FeedForwardController::Params& ff) {
  if (sweep.values.empty()) return;
  constexpr double kThesis = 0.80;  // Table 5.7, the feed-forward row's largest eigenvalue
  const SweepResult r = run_sweep(
      ctx, sweep, "alpha_sweep", "alpha", "rad", 7000000,
      varying<control::FeedForwardController>(ff, &control::FeedForwardController::Params::alpha),
      flat, env, spec);
  const std::size_t n = sweep.values.size();
  int closest = -1, falling = 0;
  const auto [low, high] = finite_range(r.sensed);
  for (std::size_t i = 0; i < n; ++i) {
    falling += r.fell[i] == 0 ? 0 : 1;
    if (!std::isfinite(r.sensed[i])) continue;
    if (r.fell[i] == 0 &&
        (closest < 0 || std::abs(r.sensed[i] - kThesis) < std::abs(r.sensed[closest] - kThesis))) {
      closest = static_cast<int>(i);
    }
  }
  io::Metrics& m = *ctx.metrics;
  const std::string of = "of " + std::to_string(n) + " gains";
  const std::string sets =
      std::to_string(sweep.replicates) + " sets of " + std::to_string(sweep.trials) + " trials";
  m.add("alpha_sweep_closest_alpha", closest < 0 ? -1.0 : sweep.values[closest], "rad").note =
      of + " at ω = " + short_number(ff.omega) +
      " Hz (the thesis gives no α for the oscillator), the one whose pipeline largest "
      "eigenvalue, the mean over " +
      sets + ", is closest to the thesis's 0.80, among those at which no trial fell (-1: none)";
  auto& e = m.add("alpha_sweep_closest_largest_eigenvalue",
                  closest < 0 ? std::nan("") : r.sensed[closest]);
  e.thesis = kThesis;
  e.tolerance = 0.05;  // issue 13's agreement for the largest eigenvalue
  e.note = "the thesis's pipeline at alpha_sweep_closest_alpha, the mean over the sets";
  m.add("alpha_sweep_closest_true_state_largest_eigenvalue",
        closest < 0 ? std::nan("") : r.truth[closest])
      .note = "the true state's fit there, the mean over the sets";
  m.add("alpha_sweep_largest_eigenvalue_low", low).note =
      "the smallest of the pipeline's largest eigenvalues over the sweep (the mean over the sets)";
  m.add("alpha_sweep_largest_eigenvalue_high", high).note = "the largest of them";
  m.add("alpha_sweep_gains_with_falls", static_cast<double>(falling)).note =
      of + ", those at which a trial of some set fell";
}

/// [feedback_sweep]: 5.3.2's state machine at each thrust α of the sweep, its θ1 and ω1 as
/// [feedback]'s: feedback_sweep.csv and the feedback_sweep_* metrics. The thesis's claim is a
/// machine that settles at every α ("a stable oscillation with an amplitude that is
/// monotonically related to the energy injected") with a largest eigenvalue of 0.78 at α =
/// 0.08; the sweep shows whether any α keeps every trial up, the fewest falls, and the range of
/// the pipeline's eigenvalue over the sweep.
void feedback_sweep(RunContext& ctx, const ControllerSweep& sweep, const w3::Params& flat,
                    const w3::EnvironmentOptions& env, const w3::TrialSpec& spec,
                    const control::FeedbackController::Params& fb) {
  if (sweep.values.empty()) return;
  const SweepResult r = run_sweep(
      ctx, sweep, "feedback_sweep", "alpha", "rad", 8000000,
      varying<control::FeedbackController>(fb, &control::FeedbackController::Params::alpha), flat,
      env, spec);
  const std::size_t n = sweep.values.size();
  int fewest = -1, steady = 0;
  const auto [low, high] = finite_range(r.sensed);
  for (std::size_t i = 0; i < n; ++i) {
    steady += r.fell[i] == 0 ? 1 : 0;
    if (fewest < 0 || r.fell[i] < r.fell[static_cast<std::size_t>(fewest)]) {
      fewest = static_cast<int>(i);
    }
  }
  const auto f = static_cast<std::size_t>(fewest);
  const double trials = static_cast<double>(sweep.trials) * sweep.replicates;
  io::Metrics& m = *ctx.metrics;
  const std::string of = "of " + std::to_string(n) + " thrusts";
  m.add("feedback_sweep_gains_without_falls", static_cast<double>(steady)).note =
      of + ", those at which no trial of " + std::to_string(sweep.replicates) + " sets of " +
      std::to_string(sweep.trials) + " fell (thesis 5.3.2: every α settles)";
  m.add("feedback_sweep_fewest_falls_alpha", sweep.values[f], "rad").note =
      "the thrust at which the fewest trials fell";
  auto& share = m.add("feedback_sweep_fewest_falls_share", r.fell[f] / trials);
  share.note = "the share of its trials that fell (issue 13: at most 2 of 40)";
  m.add("feedback_sweep_fewest_falls_largest_eigenvalue", r.sensed[f]).note =
      "the thesis's pipeline there, the mean over the sets";
  auto& lo = m.add("feedback_sweep_largest_eigenvalue_low", low);
  lo.note =
      "the smallest of the pipeline's largest eigenvalues over the sweep (thesis: 0.78 "
      "at α = 0.08)";
  m.add("feedback_sweep_largest_eigenvalue_high", high).note = "the largest of them";
}

/// [pivot_sweep]: the computer's pivot damping (Params::computer_pivot_damping [N m s/rad];
/// the calibrated robot's is 0, not a parameter of the fit) at each of `damping`, on the
/// passive, feedback and learned rows' own trials (the same streams: every value has their
/// starts and disturbances).
struct PivotSweep {
  std::vector<double> damping;  // each in [0, 1], at most 20 (none: no sweep)
};

/// One row of the table at one damping: the pipeline's largest eigenvalue with its bootstrap
/// interval, and the share of the computer's pitch in that mode.
struct PivotRow {
  double largest = std::nan(""), low = std::nan(""), high = std::nan("");
  double body_pitch_share = std::nan("");
  int fell = 0;
};

PivotRow pivot_row(RunContext& ctx, const std::vector<w3::TrialResult>& results,
                   const w3::TrialSpec& spec, std::uint64_t stream) {
  PivotRow row;
  for (const auto& r : results) row.fell += r.fell ? 1 : 0;
  const auto trials = w3::fittable_trials(results, spec.skip, &w3::TrialResult::sensed);
  try {
    const auto boot = analysis::bootstrap_eigenvalues(
        trials, w3::thesis_fit_options(spec.skip), spec.resamples, 0.95,
        splitmix64(ctx.seed ^ stream), ctx.threads, parallel::MpiWorld{});
    row.largest = std::abs(boot.intervals.front().estimate);
    row.low = boot.intervals.front().modulus_low;
    row.high = boot.intervals.front().modulus_high;
    const Eigen::VectorXd scale = analysis::component_spread(trials);
    if (scale.size() == 9) {  // Toddler's section, with the computer's pitch (7, 8)
      row.body_pitch_share = analysis::mode_shares(boot.fit.a, scale, {7, 8}).front().share;
    }
  } catch (const std::invalid_argument&) {
  }
  return row;
}

/// Runs [pivot_sweep]: pivot_sweep.csv (per damping and row: the trials, those that fell, the
/// pipeline's largest eigenvalue with its 95% interval and its mode's body-pitch share) and the
/// pivot_sweep_* metrics: the least damping at which the learned row is below the feedback row
/// (Table 5.7's order), the most at which the passive row agrees with the thesis's 0.88, and
/// the dampings at which both hold.
void pivot_sweep(RunContext& ctx, const PivotSweep& sweep, const w3::Params& ramp,
                 const w3::Params& flat, const w3::EnvironmentOptions& env,
                 const w3::TrialSpec& spec, const control::FeedbackController::Params& fb,
                 const std::optional<w3::ToddlerPolicyFile>& policy) {
  if (sweep.damping.empty()) return;
  constexpr double kPassive = 0.88, kTolerance = 0.05;  // Table 5.7; issue 13's agreement
  io::CsvTable csv{{"computer_pivot_damping", "row", "trials", "trials_fell", "largest_eigenvalue",
                    "largest_eigenvalue_low", "largest_eigenvalue_high", "body_pitch_share"},
                   {}};
  double least_below = -1, most_agreeing = -1;
  int both = 0, separated = 0;
  for (const double d : sweep.damping) {
    w3::Params on_ramp = ramp, on_flat = flat;
    on_ramp.computer_pivot_damping = on_flat.computer_pivot_damping = d;
    const std::string at = " at pivot damping " + short_number(d);
    const auto run = [&](const w3::Params& p, const w3::ControllerFactory& make,
                         std::uint64_t stream, const char* row, double code) {
      const auto results =
          w3::run_trials(p, env, spec, make, ctx.seed, stream, ctx.threads,
                         std::string("table5-7 ") + row + at, parallel::MpiWorld{});
      const PivotRow r = pivot_row(ctx, results, spec, stream);
      csv.add_row({d, code, static_cast<double>(results.size()), static_cast<double>(r.fell),
                   r.largest, r.low, r.high, r.body_pitch_share});
      return r;
    };
    // The rows' own streams (run_table5_7), so that every damping has their trials.
    const PivotRow passive = run(on_ramp, w3::servos_at_zero, 1000000, "passive", 0);
    const PivotRow feedback =
        run(on_flat, make<control::FeedbackController>(fb), 3000000, "feedback", 2);
    const bool agrees = std::abs(passive.largest - kPassive) <= kTolerance;
    if (agrees) most_agreeing = std::max(most_agreeing, d);
    if (!policy) continue;
    const PivotRow learned =
        run(on_flat, make<w3::ToddlerPolicyController>(*policy), 4000000, "learned", 3);
    if (learned.largest < feedback.largest) {
      least_below = least_below < 0 ? d : std::min(least_below, d);
      both += agrees ? 1 : 0;
    }
    separated += learned.high < feedback.low ? 1 : 0;
  }
  ctx.writer->write_csv("pivot_sweep.csv", csv);
  io::Metrics& m = *ctx.metrics;
  const std::string of = "of " + std::to_string(sweep.damping.size()) + " pivot dampings";
  m.add("pivot_sweep_passive_agrees_most_damping", most_agreeing, "N m s/rad").note =
      "the most damping at the computer's pivot with the passive row's pipeline eigenvalue "
      "within 0.05 of the thesis's 0.88 (-1: none; pivot_sweep.csv's row 0 passive, 2 "
      "feedback, 3 learned)";
  if (!policy) return;
  m.add("pivot_sweep_learned_below_feedback_least_damping", least_below, "N m s/rad").note =
      "the least damping at which the learned row's pipeline eigenvalue is below the feedback "
      "row's, Table 5.7's order (-1: none)";
  m.add("pivot_sweep_dampings_meeting_both", static_cast<double>(both)).note =
      of +
      ", those with the learned row below the feedback row and the passive row within 0.05 "
      "of 0.88";
  m.add("pivot_sweep_dampings_learned_below_feedback_interval", static_cast<double>(separated))
      .note = of +
              ", those at which the learned row's 95% interval lies wholly below the feedback "
              "row's";
}

}  // namespace

void run_table5_7(io::Config& config, RunContext& ctx) {
  w3::Params ramp = w3::toddler();
  ramp.ramp_slope = 0.027;
  ramp = w3::read_walker(config.table("passive"), ramp);
  const w3::Params flat = w3::read_walker(config.table("flat"), w3::toddler_on_flat_ground());
  const auto env = w3::read_environment(config.table("environment"), flat.timestep);
  const w3::TrialSpec spec = w3::read_trials(config.table("trials"), {});
  const auto ff = w3::read_feed_forward(config.table("feed_forward"));
  const auto fb = w3::read_feedback(config.table("feedback"));
  std::string learned;
  const auto policy = read_learned_policy(config.table("learned"), learned);
  const auto omegas = read_sweep(config.table("omega_sweep"), "omega", io::Range::open(0, 3));
  const auto alphas = read_sweep(config.table("alpha_sweep"), "alpha", io::Range::closed(0, 0.5));
  const auto thrusts =
      read_sweep(config.table("feedback_sweep"), "alpha", io::Range::closed(0, 0.5));
  const PivotSweep pivots{
      config.table("pivot_sweep").numbers("damping", {}, io::Range::closed(0, 1), 0, 20)};
  ctx.parameters_read();

  const auto passive = w3::run_trials(ramp, env, spec, w3::servos_at_zero, ctx.seed, 1000000,
                                      ctx.threads, "table5-7 passive", parallel::MpiWorld{});
  const auto passive_fit =
      report_eigenvalues(ctx, "passive", "Toddler, servos at zero, down the ramp", passive, spec,
                         {0.88, 0.88, 0.75, 0.66, 0.66, 0.54, 0.36, 0.32, 0.32}, 21);
  report_modes(ctx, "passive", passive_fit, std::atan2(0.01, 0.88));  // 0.88 ± 0.01i
  const auto feed_forward =
      w3::run_trials(flat, env, spec, make<control::FeedForwardController>(ff), ctx.seed, 2000000,
                     ctx.threads, "table5-7 feed-forward", parallel::MpiWorld{});
  const auto feed_forward_fit = report_eigenvalues(
      ctx, "feed_forward", "Toddler, feed-forward oscillator, flat ground", feed_forward, spec,
      {0.80, 0.60, 0.49, 0.49, 0.36, 0.25, 0.20, 0.20, 0.01}, 22);
  report_modes(ctx, "feed_forward", feed_forward_fit, 0.0);  // 0.80, real
  omega_sweep(ctx, omegas, flat, env, spec, ff);
  alpha_sweep(ctx, alphas, flat, env, spec, ff);
  const auto feedback =
      w3::run_trials(flat, env, spec, make<control::FeedbackController>(fb), ctx.seed, 3000000,
                     ctx.threads, "table5-7 feedback", parallel::MpiWorld{});
  const auto feedback_fit =
      report_eigenvalues(ctx, "feedback", "Toddler, feedback state machine, flat ground", feedback,
                         spec, {0.78, 0.69, 0.69, 0.36, 0.25, 0.20, 0.20, 0.01}, 23);
  report_modes(ctx, "feedback", feedback_fit, 0.0);  // 0.78, real
  feedback_sweep(ctx, thrusts, flat, env, spec, fb);
  // One passive trajectory down the ramp for animation.json.
  const w3::Recording rec = w3::record(ramp, env, nullptr, 0.15, 0, 10, ctx.seed, 5000000);
  write_recording(ctx, ramp, rec, "Toddler, servos at zero, down the ramp (Table 5.7)", "");
  pivot_sweep(ctx, pivots, ramp, flat, env, spec, fb, policy);
  io::Metrics& m = *ctx.metrics;
  if (!policy) {
    m.add("learned_row", 0).note = "omitted: no learned.policy file configured";
    return;
  }
  const auto results =
      w3::run_trials(flat, env, spec, make<w3::ToddlerPolicyController>(*policy), ctx.seed, 4000000,
                     ctx.threads, "table5-7 learned", parallel::MpiWorld{});
  m.add("learned_row", 1).note = "learned policy from " + learned;
  const auto learned_fit =
      report_eigenvalues(ctx, "learned", "Toddler, learned policy, flat ground", results, spec,
                         {0.74, 0.74, 0.53, 0.53, 0.43, 0.30, 0.30, 0.15, 0.07}, 24);
  report_modes(ctx, "learned", learned_fit, std::atan2(0.05, 0.74));  // 0.74 ± 0.05i
}

}  // namespace gaitlab::experiments
