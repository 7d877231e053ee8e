#include "gaitlab/experiments/fig5_3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "gaitlab/analysis/sampled_map.h"
#include "gaitlab/experiments/walker_reports.h"
#include "gaitlab/io/results.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/models/toddler/recording.h"
#include "gaitlab/parallel/distributed_map.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/util/short_number.h"

namespace gaitlab::experiments {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// [thrust_sweep]: the thrusts α to run (in increasing order, whatever the config's) and how
/// long each runs.
struct ThrustSweepSpec {
  std::vector<double> alphas{0.02, 0.04, 0.06, 0.08};  // [rad], each in [0, 0.5], 2 to 20
  double duration = 30;                                // [s], in (3, 1e4)
};

ThrustSweepSpec read_thrust_sweep(io::Config& t) {
  ThrustSweepSpec s;
  s.alphas = t.numbers("alphas", s.alphas, io::Range::closed(0, 0.5), 2, 20);
  std::sort(s.alphas.begin(), s.alphas.end());  // run, and numbered, in increasing α
  s.duration = t.number("duration", s.duration, io::Range::open(3, 1e4));
  return s;
}

/// One thrust of the sweep: the feedback machine at α from the trajectory's start.
struct ThrustRun {
  double alpha = 0;  // [rad]
  bool fell = false;
  bool walking = false;   // see thrust_sweep
  double final_rate = 0;  // mean section roll rate of the last 3 crossings [rad/s]
  std::vector<models::walker3d::SectionCrossing> crossings;
};

/// 5.3.2's claim: "if we inject a roughly constant amount of energy into the system during
/// every cycle, then system will settle into a stable oscillation with an amplitude that is
/// monotonically related to the energy injected", and "the desired angle in the non-zero
/// state is monotonically related to the resulting amplitude of oscillation". Runs the
/// feedback machine at each α of [thrust_sweep] alphas from the same start and seed, and
/// reports which settle into a gait and at what section roll rate.
void thrust_sweep(RunContext& ctx, const LimitCycleSetup& setup, const ThrustSweepSpec& spec,
                  const control::FeedbackController::Params& gains) {
  const double duration = spec.duration;
  std::vector<ThrustRun> runs;
  for (const double alpha : spec.alphas) {
    control::FeedbackController::Params p = gains;
    p.alpha = alpha;
    control::FeedbackController controller(p);
    auto rec = models::walker3d::record(setup.walker, setup.environment, &controller,
                                        setup.run.initial_roll, setup.run.initial_roll_rate,
                                        duration, ctx.seed, 1);
    ThrustRun r;
    r.alpha = alpha;
    r.fell = rec.fell;
    r.crossings = std::move(rec.crossings);
    const int n = static_cast<int>(r.crossings.size());
    for (int k = std::max(0, n - 3); k < n; ++k) {
      r.final_rate += r.crossings[k].at.roll_rate / std::min(n, 3);
    }
    // Walking: no fall, a crossing in the last 3 s, and a final section rate above ω1. Below
    // ω1 the machine never thrusts again, so the rocking can only die away.
    r.walking = !rec.fell && n >= 3 && r.crossings.back().at.time > duration - 3 &&
                r.final_rate > gains.omega1;
    runs.push_back(std::move(r));
  }

  io::CsvTable csv{{"alpha", "crossing", "t", "section_roll_rate"}, {}};
  for (const auto& r : runs) {
    for (std::size_t k = 0; k < r.crossings.size(); ++k) {
      csv.rows.push_back(
          {r.alpha, static_cast<double>(k), r.crossings[k].at.time, r.crossings[k].at.roll_rate});
    }
  }
  ctx.writer->write_csv("thrust_sweep.csv", csv);

  io::Metrics& m = *ctx.metrics;
  int walking = 0, fell = 0;
  bool monotone = true;
  double last_rate = -1;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ThrustRun& r = runs[i];
    const std::string key = "thrust_" + std::to_string(i);
    m.add(key + "_alpha", r.alpha, "rad").note = "the thrust set-point α of this run";
    m.add(key + "_fell", r.fell ? 1.0 : 0.0).note = "1 if the robot fell";
    m.add(key + "_walking", r.walking ? 1.0 : 0.0).note =
        "1 if it did not fall, crossed the section in the last 3 s, and its final section roll "
        "rate is above ω1 (below it the machine never thrusts again)";
    m.add(key + "_final_section_roll_rate", r.final_rate, "rad/s").note =
        "mean θ̇_roll of the last 3 section crossings";
    m.add(key + "_crossings", static_cast<double>(r.crossings.size()));
    walking += r.walking;
    fell += r.fell;
    if (r.walking) {
      if (r.final_rate <= last_rate) monotone = false;
      last_rate = r.final_rate;
    }
  }
  auto& steady = m.add("thrust_sweep_walking", static_cast<double>(walking));
  steady.thesis = static_cast<double>(runs.size());
  steady.tolerance = 0;
  steady.note =
      "thrusts α (of thrust_sweep_runs) that settle into a gait; 5.3.2: every thrust gives a "
      "stable oscillation, its amplitude rising with α";
  m.add("thrust_sweep_fell", static_cast<double>(fell)).note =
      "thrusts α after which the robot fell";
  m.add("thrust_sweep_runs", static_cast<double>(runs.size()));
  auto& rising = m.add("thrust_sweep_rate_rises_with_alpha", walking >= 2 && monotone ? 1.0 : 0.0);
  rising.thesis = 1;
  rising.tolerance = 0;
  rising.note =
      "1 if at least two thrusts walk and their final section roll rate rises strictly with α";
}

/// [rate_map]: where the section-rate map of each α starts and how far each start is followed.
struct RateMapSpec {
  double rate_min = 0.3;  // [rad/s], the lowest start on the section, in (0, 5)
  double rate_max = 2.2;  // [rad/s], in (rate_min, 5)
  int starts = 20;        // per α, evenly over [rate_min, rate_max], in [2, 200]
  int crossings = 8;      // followed from each start, in [2, 100]
  int skip = 1;           // first crossings left out (the start's other coordinates are at zero),
                          // in [0, crossings − 2]
  int bins = 12;          // of the sampled map over [0, rate_max], in [2, 1000]
};

RateMapSpec read_rate_map(io::Config& t) {
  RateMapSpec s;
  s.rate_min = t.number("rate_min", s.rate_min, io::Range::open(0, 5));
  s.rate_max = t.number("rate_max", s.rate_max, io::Range::open(s.rate_min, 5));
  s.starts = static_cast<int>(t.integer("starts", s.starts, 2, 200));
  s.crossings = static_cast<int>(t.integer("crossings", s.crossings, 2, 100));
  s.skip = static_cast<int>(t.integer("skip", s.skip, 0, s.crossings - 2));
  s.bins = static_cast<int>(t.integer("bins", s.bins, 2, 1000));
  return s;
}

/// The section-rate return map r_k → r_{k+1} of the feedback machine at each α, the thesis's
/// own picture of a gait's stability (4.5, 5.3): from starts on the section at rates over
/// [rate_min, rate_max], the crossings each makes, and the fixed points of the sampled map
/// (analysis::sampled_map). 5.3.2 claims a stable oscillation for every α: a fixed point where
/// r_{k+1} − r_k falls through zero. The starts are shared between ranks and threads.
void rate_map(RunContext& ctx, const LimitCycleSetup& setup, const ThrustSweepSpec& sweep,
              const RateMapSpec& spec, const control::FeedbackController::Params& gains) {
  namespace w3 = models::walker3d;
  const auto starts = static_cast<std::size_t>(spec.starts);
  const std::size_t n = sweep.alphas.size() * starts;
  const double step = (spec.rate_max - spec.rate_min) / (spec.starts - 1);
  const auto start_rate = [&](std::size_t i) {
    return spec.rate_min + step * static_cast<double>(i % starts);
  };
  // A start's row: the section roll rates of its crossings, until a fall or `crossings` of them.
  const auto rows = parallel::distributed_map(
      n, ctx.threads,
      [&](std::size_t i) -> parallel::Row {
        control::FeedbackController::Params p = gains;
        p.alpha = sweep.alphas[i / starts];
        control::FeedbackController controller(p);
        w3::Environment e(setup.walker, setup.environment, ctx.seed, 2000 + i);
        e.reset(0, start_rate(i));
        const double limit = 3.0 * spec.crossings;  // [s]: a cycle takes about 1.2 s
        bool up = true;
        while (up && static_cast<int>(e.crossings().size()) < spec.crossings &&
               e.coordinates().time < limit) {
          up = e.run(0.5, &controller);
        }
        parallel::Row row;
        for (const auto& c : e.crossings()) {
          if (static_cast<int>(row.size()) == spec.crossings) break;
          row.push_back(c.at.roll_rate);
        }
        return row;
      },
      [](std::size_t) {}, parallel::MpiWorld{});

  io::CsvTable csv{{"alpha", "start_rate", "crossing", "rate", "next_rate"}, {}};
  io::CsvTable steps{{"alpha", "rate", "mean_next_minus_rate", "samples"}, {}};
  io::Metrics& m = *ctx.metrics;
  int with_stable = 0;
  for (std::size_t a = 0; a < sweep.alphas.size(); ++a) {
    const double alpha = sweep.alphas[a];
    std::vector<std::pair<double, double>> pairs;
    for (std::size_t j = 0; j < starts; ++j) {
      const parallel::Row& r = rows[a * starts + j];
      for (std::size_t k = static_cast<std::size_t>(spec.skip); k + 1 < r.size(); ++k) {
        pairs.emplace_back(r[k], r[k + 1]);
        csv.rows.push_back(
            {alpha, start_rate(a * starts + j), static_cast<double>(k), r[k], r[k + 1]});
      }
    }
    const analysis::SampledMap map = analysis::sampled_map(pairs, 0, spec.rate_max, spec.bins);
    for (std::size_t b = 0; b < map.centres.size(); ++b) {
      steps.rows.push_back(
          {alpha, map.centres[b], map.mean_step[b], static_cast<double>(map.samples[b])});
    }
    double stable = kNaN, unstable = kNaN;
    // Only above ω1: below it the machine never thrusts, so no fixed point there is its gait
    // (sampled near zero, a dying rocking's last crossings can fake one).
    for (const auto& f : map.fixed_points) {
      if (f.x <= gains.omega1) continue;
      if (f.stable) stable = f.x;  // the largest: the gait, above any threshold's
      if (!f.stable && std::isnan(unstable)) unstable = f.x;
    }
    with_stable += std::isnan(stable) ? 0 : 1;
    const std::string key = "rate_map_" + std::to_string(a);
    m.add(key + "_stable_rate", stable, "rad/s").note =
        "α = " + short_number(alpha) +
        ": the largest section roll rate above ω1 where the sampled map's mean step "
        "r_{k+1} − r_k falls through zero (NaN: none)";
    m.add(key + "_unstable_rate", unstable, "rad/s").note =
        "the lowest rate above ω1 where the mean step rises through zero: the rocking grows "
        "above it (NaN: none)";
  }
  ctx.writer->write_csv("rate_map.csv", csv);
  ctx.writer->write_csv("rate_map_steps.csv", steps);
  auto& total = m.add("rate_map_alphas_with_stable_gait", static_cast<double>(with_stable));
  total.thesis = static_cast<double>(sweep.alphas.size());
  total.tolerance = 0;
  total.note =
      "thrusts α whose section-rate map has a stable fixed point; 5.3.2: every α settles into a "
      "stable oscillation";
}

}  // namespace

void run_fig5_3(io::Config& config, RunContext& ctx) {
  const auto gains = models::walker3d::read_feedback(config.table("controller"));
  const LimitCycleSetup setup = read_limit_cycle_setup(config);
  const ThrustSweepSpec sweep = read_thrust_sweep(config.table("thrust_sweep"));
  const RateMapSpec map = read_rate_map(config.table("rate_map"));
  ctx.parameters_read();
  control::FeedbackController controller(gains);
  record_limit_cycle(ctx, setup, controller, "Toddler, feedback controller (Fig. 5-3)");
  thrust_sweep(ctx, setup, sweep, gains);
  rate_map(ctx, setup, sweep, map, gains);
}

}  // namespace gaitlab::experiments
