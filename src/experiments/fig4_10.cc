#include "gaitlab/experiments/fig4_10.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/experiments/walker_reports.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/parallel/distributed_map.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/util/median.h"
#include "gaitlab/util/short_number.h"

namespace gaitlab::experiments {

namespace w3 = models::walker3d;

namespace {

// The trials' streams on the two slopes.
constexpr std::uint64_t kShallowStream = 1000000, kSteepStream = 2000000;
// The basin's starts and the bisections of its two boundaries.
constexpr std::uint64_t kBasinStream = 3000000, kStandBoundaryStream = 4000000,
                        kFallBoundaryStream = 5000000;
// The basin's further releases from each sampled roll: repeat r in kOutcomeStream + 100000 r.
constexpr std::uint64_t kOutcomeStream = 7000000;

using Outcome = w3::RestingStart::Outcome;

// ψ on the thesis's robot (4.5): the passive walker walks from rolls up to it [rad].
constexpr double kThesisPsi = 0.49;
// The largest eigenvalue of the thesis's passive return map on both slopes (4.5).
constexpr double kThesisLargestEigenvalue = 0.88;

/// The outcome's first change from `from` to `to` along the sampled starts, located between
/// the two samples by `boundary_repeats` bisections, each in its own stream (under D(t) the
/// outcome near a boundary is random); all -1 when there is no such change.
std::vector<double> bisect_boundary(const RunContext& ctx,
                                    const std::vector<w3::RestingStart>& starts,
                                    const w3::Params& p, const w3::EnvironmentOptions& env,
                                    const w3::DomainOfAttractionSpec& spec, Outcome from,
                                    Outcome to, std::uint64_t stream) {
  const int i = w3::first_change(starts, from, to);
  std::vector<double> b(static_cast<std::size_t>(spec.boundary_repeats), -1.0);
  if (i < 0) return b;
  const auto rows = parallel::distributed_map(
      b.size(), ctx.threads,
      [&](std::size_t r) -> parallel::Row {
        return {w3::outcome_boundary(p, env, spec, starts[i - 1].initial_roll,
                                     starts[i].initial_roll, from, ctx.seed, stream + 1000 * r)};
      },
      [](std::size_t) {}, parallel::MpiWorld{});
  for (std::size_t r = 0; r < b.size(); ++r) b[r] = rows[r].front();
  return b;
}

/// The basin's sampled starts of `p` (the rolls of `spec`, in kBasinStream): every walker's
/// basin on the same releases.
std::vector<w3::RestingStart> basin_starts(const RunContext& ctx, const w3::Params& p,
                                           const w3::EnvironmentOptions& env,
                                           const w3::DomainOfAttractionSpec& spec) {
  return w3::domain_of_attraction(p, env, spec, ctx.seed, kBasinStream, ctx.threads,
                                  parallel::MpiWorld{});
}

/// The releases from each of the basin's sampled rolls: `starts` (the basin's own) and
/// spec.outcome_repeats - 1 further sweeps of the sampled rolls, sweep r in kOutcomeStream +
/// 100000 r: every walker's shares on the same releases.
std::vector<std::vector<w3::RestingStart>> outcome_repeats(
    const RunContext& ctx, const std::vector<w3::RestingStart>& starts, const w3::Params& p,
    const w3::EnvironmentOptions& env, const w3::DomainOfAttractionSpec& spec) {
  std::vector<std::vector<w3::RestingStart>> repeats = {starts};
  for (int r = 1; r < spec.outcome_repeats; ++r) {
    repeats.push_back(w3::domain_of_attraction(
        p, env, spec, ctx.seed, kOutcomeStream + 100000 * static_cast<std::uint64_t>(r),
        ctx.threads, parallel::MpiWorld{}));
  }
  return repeats;
}

/// The share of `repeats`' releases from sampled roll i whose outcome is `o`.
double outcome_share(const std::vector<std::vector<w3::RestingStart>>& repeats, std::size_t i,
                     Outcome o) {
  double n = 0;
  for (const auto& starts : repeats) n += starts[i].outcome == o ? 1 : 0;
  return n / static_cast<double>(repeats.size());
}

/// The roll at which the share of `repeats`' releases that fell first reaches one half,
/// linearly interpolated from the sampled roll before (-1: it never does): basin_fall_roll.
double fall_roll(const std::vector<std::vector<w3::RestingStart>>& repeats) {
  double previous_roll = 0, previous_share = 0;
  for (std::size_t i = 0; i < repeats.front().size(); ++i) {
    const double roll = repeats.front()[i].initial_roll;
    const double share = outcome_share(repeats, i, Outcome::kFalls);
    if (share >= 0.5) {
      return i == 0 ? roll
                    : previous_roll + (0.5 - previous_share) / (share - previous_share) *
                                          (roll - previous_roll);
    }
    previous_roll = roll;
    previous_share = share;
  }
  return -1;
}

/// The bisections of the first change from standing to walking along `starts` (in
/// kStandBoundaryStream): basin_stand_boundary is their median.
std::vector<double> stand_bisections(const RunContext& ctx,
                                     const std::vector<w3::RestingStart>& starts,
                                     const w3::Params& p, const w3::EnvironmentOptions& env,
                                     const w3::DomainOfAttractionSpec& spec) {
  return bisect_boundary(ctx, starts, p, env, spec, Outcome::kStands, Outcome::kWalks,
                         kStandBoundaryStream);
}

// basin.csv and the basin_* metrics: where the robot started at rest stands, walks and falls,
// and the bisected boundaries (bisect_boundary) from standing to walking and walking to falling.
void report_domain_of_attraction(RunContext& ctx, const std::vector<w3::RestingStart>& starts,
                                 const w3::Params& p, const w3::DomainOfAttractionSpec& spec,
                                 const std::vector<double>& stand_boundary,
                                 const std::vector<double>& fall_boundary) {
  const double phi = p.inner_edge_angle;
  io::CsvTable csv{{"initial_roll", "outcome", "footfalls", "clear_steps", "distance"}, {}};
  double stand_max = -1, walk_min = -1, walk_max = -1, fall_min = -1;
  for (const auto& s : starts) {
    csv.add_row({s.initial_roll, static_cast<double>(s.outcome), static_cast<double>(s.footfalls),
                 static_cast<double>(s.clear_steps), s.distance});
    const double r = s.initial_roll;
    if (s.outcome == Outcome::kStands && walk_min < 0) stand_max = r;
    if (s.outcome == Outcome::kWalks) {
      if (walk_min < 0) walk_min = r;
      walk_max = r;
    }
    if (s.outcome == Outcome::kFalls && fall_min < 0) fall_min = r;
  }
  ctx.writer->write_csv("basin.csv", csv);
  io::Metrics& m = *ctx.metrics;
  auto& sm = m.add("basin_stands_below", stand_max, "rad");
  sm.thesis = 1.25 * phi;
  sm.note = "largest sampled initial roll that came to rest (thesis: below about 1.25φ)";
  auto& wmin = m.add("basin_walks_from", walk_min, "rad");
  wmin.thesis = 2 * phi;
  wmin.note = "smallest sampled initial roll that walked (thesis: from 2φ)";
  auto& wmax = m.add("basin_walks_to", walk_max, "rad");
  wmax.thesis = kThesisPsi;
  wmax.note = "largest sampled initial roll that walked (thesis: up to ψ = 0.49 rad)";
  m.add("basin_falls_from", fall_min, "rad").note =
      "smallest sampled initial roll that fell (-1: none fell)";
  // Each bisected boundary: the median of the bisections, with their range.
  const std::string bisected = "the median of " + std::to_string(spec.boundary_repeats) +
                               " bisections to " + std::to_string(spec.boundary_tolerance) +
                               " rad (_low, _high: their range)";
  const auto add_boundary = [&](const std::string& name, const std::vector<double>& b,
                                double thesis, bool judged, const std::string& what) {
    auto& mid = m.add(name, median(b), "rad");
    mid.thesis = thesis;
    if (judged) mid.tolerance = 0.01;  // issue 13's agreement for the stand threshold
    mid.note = what + ", " + bisected;
    const auto [low, high] = std::minmax_element(b.begin(), b.end());
    m.add(name + "_low", *low, "rad");
    m.add(name + "_high", *high, "rad");
  };
  add_boundary("basin_stand_boundary", stand_boundary, 1.25 * phi, true,
               "the first sampled change from standing to walking (thesis: stands below about "
               "1.25φ, walks from 2φ; -1: no such change)");
  add_boundary("basin_fall_boundary", fall_boundary, kThesisPsi, false,
               "the first sampled change from walking to falling (thesis: walks up to ψ = 0.49 "
               "rad; -1: no such change); from one release per sampled roll it moves with the "
               "seed, and basin_fall_roll is judged instead");
  m.add("phi", phi, "rad").note = "inner-edge angle φ of the feet";
  auto& psi = m.add("psi", p.tipping_roll(), "rad");
  psi.thesis = kThesisPsi;
  psi.tolerance = 0.02;  // issue 13's agreement for ψ
  psi.note = "ψ: the roll with the centre of mass above the feet's outer edge (geometry)";
  m.add("outer_edge_roll", p.outer_edge_roll(), "rad").note =
      "the roll at which the contact reaches the outer edge, rolling on the Rf arc";
}

/// [noise_sweep]: the factors, each in [0, 10], at most 20 (none: no sweep), by which both
/// slopes' trials are sensed again with all their sensor noise scaled: the white noise on the
/// angles and rates ([environment] angle_noise, rate_noise) and the leg's vibration
/// ([stability] vibration_rms). 1 is the reported trials. The thesis gives no noise level.
std::vector<double> read_noise_sweep(io::Config& t) {
  return t.numbers("noise_scale", {0.0, 0.25, 0.5}, io::Range::closed(0, 10), 0, 20);
}

/// One slope's reported trials, for the noise sweep.
struct SlopeTrials {
  std::string key;
  const w3::Params* walker;
  std::uint64_t stream;
  const std::vector<w3::TrialResult>* results;
};

/// noise_sweep.csv and the noise_sweep_* metrics: the thesis's pipeline (least squares, one
/// equilibrium per trial) on each slope's trials with their sensor noise scaled by each factor
/// of `scales` and by 1 (the reported trials). The trials are run again from the same streams;
/// the servos are at zero, so the sensors act on nothing and the robot's trials are the reported
/// ones exactly (noise_sweep_true_state_unchanged).
void noise_sweep(RunContext& ctx, const std::vector<double>& scales,
                 const std::vector<SlopeTrials>& slopes, const w3::EnvironmentOptions& env,
                 const w3::TrialSpec& spec, double thesis) {
  if (scales.empty()) return;
  io::CsvTable csv{{"noise_scale", "slope", "largest_eigenvalue", "sensed_spread_ratio_max"}, {}};
  std::vector<double> all = scales;
  all.push_back(1.0);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  bool unchanged = true;
  std::vector<double> quietest(slopes.size(), std::nan("")), within(slopes.size(), -1.0);
  for (const double scale : all) {
    for (std::size_t k = 0; k < slopes.size(); ++k) {
      const SlopeTrials& slope = slopes[k];
      std::vector<w3::TrialResult> rerun;
      if (scale != 1.0) {
        w3::EnvironmentOptions quieter = env;
        quieter.angle_noise *= scale;
        quieter.rate_noise *= scale;
        w3::TrialSpec at = spec;
        at.sensor.vibration_rms *= scale;
        rerun =
            w3::run_trials(*slope.walker, quieter, at, w3::servos_at_zero, ctx.seed, slope.stream,
                           ctx.threads, "fig4-10 noise sweep", parallel::MpiWorld{});
        unchanged = unchanged && rerun.size() == slope.results->size();
        for (std::size_t i = 0; unchanged && i < rerun.size(); ++i) {
          unchanged = rerun[i].crossings == (*slope.results)[i].crossings;
        }
      }
      const auto& results = rerun.empty() ? *slope.results : rerun;
      const auto sensed = w3::fittable_trials(results, spec.skip, &w3::TrialResult::sensed);
      // NaN with too few crossings to fit: NaN in the table, and not within the thesis.
      const double largest = largest_eigenvalue_modulus(sensed, w3::thesis_fit_options(spec.skip));
      const auto spread = section_spread(
          sensed, w3::fittable_trials(results, spec.skip, &w3::TrialResult::crossings), spec.skip);
      csv.add_row({scale, slope.walker->ramp_slope, largest, spread.ratio_max});
      if (std::abs(largest - thesis) <= 0.05) within[k] = scale;
      if (scale == all.front()) quietest[k] = largest;
    }
  }
  ctx.writer->write_csv("noise_sweep.csv", csv);
  io::Metrics& m = *ctx.metrics;
  m.add("noise_sweep_true_state_unchanged", unchanged ? 1.0 : 0.0).note =
      "1 if the trials at every noise scale crossed the section exactly as the reported trials "
      "did (the sensors act on nothing)";
  for (std::size_t k = 0; k < slopes.size(); ++k) {
    m.add("noise_sweep_" + slopes[k].key + "_quietest_largest_eigenvalue", quietest[k]).note =
        "the thesis's pipeline with the sensor noise scaled by the sweep's smallest factor (" +
        short_number(all.front()) + ")";
    m.add("noise_sweep_" + slopes[k].key + "_scale_within_thesis", within[k]).note =
        "the largest noise scale (of the sweep's and 1, the reported trials) at which the "
        "thesis's pipeline gives a largest eigenvalue within 0.05 of the thesis's " +
        short_number(thesis) + " (-1: none)";
  }
}

/// basin_outcomes.csv, basin_fall_roll and basin_walked_in_thesis_range: the share of releases
/// at rest from each sampled roll that stood, walked and fell, over `repeats` (each a full sweep
/// of the sampled rolls in its own streams); the roll at which the share that fell first reaches
/// one half, linearly interpolated from the sampled roll before (-1: it never does); and the
/// share of the releases from the sampled rolls in the thesis's walking range [2φ, ψ] that
/// walked. Under D(t) the outcome near the top of the walking range is random, and a single
/// release per roll (the bisected basin_fall_boundary) found its first fall at 0.39 to 0.49 rad
/// with the seed on the 10 mm feet. Returns basin_fall_roll.
double report_outcome_shares(RunContext& ctx,
                             const std::vector<std::vector<w3::RestingStart>>& repeats,
                             const w3::Params& p) {
  io::CsvTable csv{{"initial_roll", "releases", "stood", "walked", "fell"}, {}};
  const double n = static_cast<double>(repeats.size());
  const double walk_from = 2 * p.inner_edge_angle, walk_to = p.tipping_roll();
  double in_range = 0, walked_in_range = 0;
  for (std::size_t i = 0; i < repeats.front().size(); ++i) {
    const double roll = repeats.front()[i].initial_roll;
    const double walked = outcome_share(repeats, i, Outcome::kWalks);
    csv.add_row({roll, n, outcome_share(repeats, i, Outcome::kStands), walked,
                 outcome_share(repeats, i, Outcome::kFalls)});
    if (roll >= walk_from && roll <= walk_to) {
      in_range += 1;
      walked_in_range += walked;
    }
  }
  ctx.writer->write_csv("basin_outcomes.csv", csv);
  io::Metrics& m = *ctx.metrics;
  const std::string releases = std::to_string(repeats.size());
  const double falls_from = fall_roll(repeats);
  auto& f = m.add("basin_fall_roll", falls_from, "rad");
  f.thesis = kThesisPsi;
  f.tolerance = 0.01;  // issue 13's agreement for the walking range
  f.note =
      "the initial roll at rest from which half the releases fall, interpolated between "
      "the sampled rolls, each released " +
      releases +
      " times (basin_outcomes.csv; thesis: walks up to ψ = 0.49 rad; -1: never "
      "half)";
  m.add("basin_walked_in_thesis_range", in_range > 0 ? walked_in_range / in_range : -1).note =
      "the share of the releases from the sampled rolls in [2φ, ψ] (" + short_number(walk_from) +
      " to " + short_number(walk_to) + " rad), each released " + releases +
      " times, that walked (thesis: walks from rolls in that range; -1: no roll sampled there)";
  return falls_from;
}

/// [feet_tradeoff] (issue 13): walkers that differ from [walker] only in the feet's torsional
/// friction, the soles' impedance and (optionally) the soles' damping ratio and the hip's
/// damping, variant i taking element i of each list (equal lengths, at most 16; none: no
/// trade-off; an optional list left out: [walker]'s value for every variant). Each is measured
/// as the reported walker is, on the same trials, releases and basin starts (common random
/// numbers), and released at rest from [trajectory]'s initial roll for `release_duration` to
/// see whether its gait lasts.
struct FeetTradeoff {
  std::vector<double> torsional_friction;  // [m], each in [0, 1]
  std::vector<double> sole_impedance;      // MuJoCo solimp d of the soles, each in (0, 1)
  std::vector<double> sole_damping_ratio;  // MuJoCo solref damping ratio, each in (0, 10]
  std::vector<double> hip_damping;         // [N m s/rad], each in [0, 1]
  double release_duration = 60;            // [s], > 5 (the outcome looks at the last 5 s)
  int releases = 2;                        // per slope, each in its own stream, in [1, 20]
};

FeetTradeoff read_feet_tradeoff(io::Config& t) {
  FeetTradeoff f;
  constexpr std::size_t kMost = 16;
  f.torsional_friction = t.numbers("torsional_friction", {}, io::Range::closed(0, 1), 0, kMost);
  f.sole_impedance = t.numbers("sole_impedance", {}, io::Range::open(0, 1), 0, kMost);
  f.sole_damping_ratio =
      t.numbers("sole_damping_ratio", {}, io::Range{0, 10, false, true}, 0, kMost);
  f.hip_damping = t.numbers("hip_damping", {}, io::Range::closed(0, 1), 0, kMost);
  t.require(f.torsional_friction.size() == f.sole_impedance.size(),
            "one sole impedance for each torsional friction",
            {"torsional_friction", "sole_impedance"});
  t.require(
      f.sole_damping_ratio.empty() || f.sole_damping_ratio.size() == f.torsional_friction.size(),
      "no sole damping ratios, or one for each torsional friction",
      {"torsional_friction", "sole_damping_ratio"});
  t.require(f.hip_damping.empty() || f.hip_damping.size() == f.torsional_friction.size(),
            "no hip dampings, or one for each torsional friction",
            {"torsional_friction", "hip_damping"});
  f.release_duration = t.number("release_duration", f.release_duration, io::Range::greater_than(5));
  f.releases = static_cast<int>(t.integer("releases", f.releases, 1, 20));
  return f;
}

/// The reported walker's basin measurements, which its rows of the trade-off reuse.
struct ReportedBasin {
  double stand_boundary;  // basin_stand_boundary [rad]
  double fall_roll;       // basin_fall_roll [rad]
};

/// feet_tradeoff.csv and the feet_tradeoff_* metrics: for the reported walker (its trials and
/// basin reused) and each variant of `f`, on both slopes, the thesis's pipeline's and the true
/// state's largest eigenvalue, the trials that fell and how many of `f.releases` releases at
/// rest still walk at the end (RestingStart's walks: >= 4 clear steps in the last 5 s); and down
/// the first slope (the basin's) the stand threshold and the roll from which half the releases
/// fall, each measured as the basin's is. The thesis's 0.88 through the pipeline from a gait
/// that is slowly coming to a stand is not the thesis's result: this shows whether any variant
/// has it with a gait that lasts and the thesis's walking range.
void feet_tradeoff(RunContext& ctx, const FeetTradeoff& f, const std::vector<SlopeTrials>& slopes,
                   const w3::EnvironmentOptions& env, const w3::TrialSpec& spec,
                   const w3::DomainOfAttractionSpec& basin, const ReportedBasin& reported_basin,
                   double initial_roll, double thesis) {
  if (f.torsional_friction.empty()) return;
  io::CsvTable csv{{"torsional_friction", "sole_impedance", "sole_damping_ratio", "hip_damping",
                    "reported", "slope", "largest_eigenvalue", "true_state_largest_eigenvalue",
                    "trials_fell", "releases", "releases_walking", "stand_boundary", "fall_roll"},
                   {}};
  const double stand_thesis = 1.25 * slopes.front().walker->inner_edge_angle;
  int agreeing = 0, walking_on = 0, both = 0, ranging = 0, all = 0;
  double closest_walking_on = -1;  // the least, over variants that walk on, of the worst slope's
  std::string closest_name;        // |largest - thesis|
  const std::size_t variants = f.torsional_friction.size() + 1;  // the reported walker first
  for (std::size_t v = 0; v < variants; ++v) {
    const bool reported = v == 0;
    bool agrees = true, walks_on = true, none_fell = true, in_range = true;
    double worst = 0;
    for (std::size_t k = 0; k < slopes.size(); ++k) {
      w3::Params p = *slopes[k].walker;
      if (!reported) {
        p.torsional_friction = f.torsional_friction[v - 1];
        p.sole_impedance = f.sole_impedance[v - 1];
        if (!f.sole_damping_ratio.empty()) p.sole_damping_ratio = f.sole_damping_ratio[v - 1];
        if (!f.hip_damping.empty()) p.hip_damping = f.hip_damping[v - 1];
      }
      const std::string label = "fig4-10 feet trade-off " + std::to_string(v) + "/" +
                                std::to_string(variants - 1) + ", " + slopes[k].key;
      std::vector<w3::TrialResult> rerun;
      if (!reported) {
        rerun = w3::run_trials(p, env, spec, w3::servos_at_zero, ctx.seed, slopes[k].stream,
                               ctx.threads, label, parallel::MpiWorld{});
      }
      const TrialsSummary trials =
          summarize_trials(reported ? *slopes[k].results : rerun, spec.skip);
      // The same release streams for every variant.
      const std::uint64_t stream = 6000000 + 100000 * k;
      const auto rows = parallel::distributed_map(
          static_cast<std::size_t>(f.releases), ctx.threads,
          [&](std::size_t r) -> parallel::Row {
            const auto start =
                w3::release_at_rest(p, env, initial_roll, f.release_duration, ctx.seed, stream + r);
            return {start.outcome == Outcome::kWalks ? 1.0 : 0.0};
          },
          [](std::size_t) {}, parallel::MpiWorld{});
      int walking = 0;
      for (const auto& row : rows) walking += row.front() == 1.0 ? 1 : 0;
      // The basin's measurements down the first slope only, as the basin is measured: on the
      // basin's starts, bisection streams and further releases.
      double stand = std::numeric_limits<double>::quiet_NaN(), falls_from = stand;
      if (k == 0) {
        if (reported) {
          stand = reported_basin.stand_boundary;
          falls_from = reported_basin.fall_roll;
        } else {
          const auto starts = basin_starts(ctx, p, env, basin);
          stand = median(stand_bisections(ctx, starts, p, env, basin));
          falls_from = fall_roll(outcome_repeats(ctx, starts, p, env, basin));
        }
        // issue 13's tolerance for the stand threshold and the walking range
        in_range =
            std::abs(stand - stand_thesis) <= 0.01 && std::abs(falls_from - kThesisPsi) <= 0.01;
      }
      csv.add_row({p.torsional_friction, p.sole_impedance, p.sole_damping_ratio, p.hip_damping,
                   reported ? 1.0 : 0.0, p.ramp_slope, trials.largest_eigenvalue,
                   trials.true_state_largest_eigenvalue, static_cast<double>(trials.fell),
                   static_cast<double>(f.releases), static_cast<double>(walking), stand,
                   falls_from});
      const double miss = std::abs(trials.largest_eigenvalue - thesis);
      agrees = agrees && miss <= 0.05;  // false on NaN
      walks_on = walks_on && walking == f.releases;
      none_fell = none_fell && trials.fell == 0;
      worst = std::isnan(miss) ? std::numeric_limits<double>::infinity() : std::max(worst, miss);
    }
    if (reported) continue;  // the variants are counted; the reported walker is fig4-10's own
    agreeing += agrees ? 1 : 0;
    walking_on += walks_on ? 1 : 0;
    both += agrees && walks_on ? 1 : 0;
    ranging += in_range ? 1 : 0;
    all += agrees && walks_on && none_fell && in_range ? 1 : 0;
    if (walks_on && (closest_walking_on < 0 || worst < closest_walking_on)) {
      closest_walking_on = worst;
      closest_name = short_number(f.torsional_friction[v - 1]) + " m, impedance " +
                     short_number(f.sole_impedance[v - 1]);
      if (!f.sole_damping_ratio.empty()) {
        closest_name += ", damping ratio " + short_number(f.sole_damping_ratio[v - 1]);
      }
      if (!f.hip_damping.empty()) {
        closest_name += ", hip damping " + short_number(f.hip_damping[v - 1]) + " N m s/rad";
      }
    }
  }
  ctx.writer->write_csv("feet_tradeoff.csv", csv);
  io::Metrics& m = *ctx.metrics;
  const std::string n = std::to_string(variants - 1);
  m.add("feet_tradeoff_variants", static_cast<double>(variants - 1)).note =
      "walkers differing from [walker] in torsional friction, sole impedance, sole damping "
      "ratio and hip damping only (feet_tradeoff.csv, the reported walker its first rows)";
  m.add("feet_tradeoff_agreeing", agreeing).note =
      "of the " + n +
      ", those whose pipeline gives a largest eigenvalue within 0.05 of the "
      "thesis's " +
      short_number(thesis) + " on both slopes";
  m.add("feet_tradeoff_walking_on", walking_on).note =
      "of the " + n + ", those that still walk " + short_number(f.release_duration) +
      " s after each of " + std::to_string(f.releases) + " releases at rest from " +
      short_number(initial_roll) + " rad on both slopes";
  m.add("feet_tradeoff_agreeing_and_walking_on", both).note =
      "of the " + n + ", those that do both (the thesis's robot does)";
  m.add("feet_tradeoff_in_walking_range", ranging).note =
      "of the " + n +
      ", those whose stand threshold and fall roll (down the first slope) are both within 0.01 "
      "rad of the thesis's 1.25φ and ψ = 0.49";
  m.add("feet_tradeoff_meeting_all", all).note =
      "of the " + n +
      ", those that do both with no trial fallen on either slope, a stand threshold "
      "(stand_boundary, down the first slope) within 0.01 rad of the thesis's 1.25φ and a fall "
      "roll (fall_roll, as basin_fall_roll) within 0.01 rad of its ψ = 0.49";
  m.add("feet_tradeoff_closest_walking_on", closest_walking_on).note =
      "of the variants that walk on, the least over them of the larger |largest eigenvalue − " +
      short_number(thesis) + "| of the two slopes (" +
      (closest_name.empty() ? std::string("-1: none walks on") : closest_name) + ")";
}

}  // namespace

void run_fig4_10(io::Config& config, RunContext& ctx) {
  const w3::Params walker = w3::read_walker(config.table("walker"), w3::passive_walker());
  const auto env = w3::read_environment(config.table("environment"), walker.timestep);
  const auto trajectory = w3::read_recording(config.table("trajectory"), {});
  io::Config& stability = config.table("stability");
  const w3::TrialSpec spec = w3::read_trials(stability, {});
  w3::Params steep_walker = walker;
  steep_walker.ramp_slope = stability.number("second_slope", io::Range::open(-0.2, 0.2));
  const auto basin = w3::read_domain_of_attraction(config.table("basin"));
  const auto noise_scales = read_noise_sweep(config.table("noise_sweep"));
  const auto feet = read_feet_tradeoff(config.table("feet_tradeoff"));
  ctx.parameters_read();

  // The traces and the roll limit cycle.
  const w3::Recording rec =
      w3::record(walker, env, nullptr, trajectory.initial_roll, trajectory.initial_roll_rate,
                 trajectory.duration, ctx.seed, 1);
  write_recording(ctx, walker, rec,
                  "Passive walker down " + std::to_string(walker.ramp_slope) + " rad (Fig. 4-10)",
                  "");
  report_cycle(ctx, "trajectory", rec, std::min(10.0, trajectory.duration / 2));

  // The experimental eigenvalues on the two slopes.
  const auto shallow =
      w3::run_trials(walker, env, spec, w3::servos_at_zero, ctx.seed, kShallowStream, ctx.threads,
                     "fig4-10 trials, ramp", parallel::MpiWorld{});
  report_eigenvalues(ctx, "slope_0_027", "noisy trials down the first slope", shallow, spec,
                     {kThesisLargestEigenvalue, 0.87, 0.75, 0.70, 0.34}, 11);
  const auto steep =
      w3::run_trials(steep_walker, env, spec, w3::servos_at_zero, ctx.seed, kSteepStream,
                     ctx.threads, "fig4-10 trials, steeper ramp", parallel::MpiWorld{});
  report_eigenvalues(ctx, "slope_0_035", "noisy trials down the second slope", steep, spec,
                     {kThesisLargestEigenvalue, 0.70, 0.43, 0.36, 0.21}, 12);
  const std::vector<SlopeTrials> slopes = {{"slope_0_027", &walker, kShallowStream, &shallow},
                                           {"slope_0_035", &steep_walker, kSteepStream, &steep}};
  noise_sweep(ctx, noise_scales, slopes, env, spec, kThesisLargestEigenvalue);

  // The domain of attraction in initial roll: at rest, every other coordinate zero.
  const auto starts = basin_starts(ctx, walker, env, basin);
  const auto stand = stand_bisections(ctx, starts, walker, env, basin);
  const auto fall = bisect_boundary(ctx, starts, walker, env, basin, Outcome::kWalks,
                                    Outcome::kFalls, kFallBoundaryStream);
  report_domain_of_attraction(ctx, starts, walker, basin, stand, fall);
  const double falls_from =
      report_outcome_shares(ctx, outcome_repeats(ctx, starts, walker, env, basin), walker);

  feet_tradeoff(ctx, feet, slopes, env, spec, basin, ReportedBasin{median(stand), falls_from},
                trajectory.initial_roll, kThesisLargestEigenvalue);
}

}  // namespace gaitlab::experiments
