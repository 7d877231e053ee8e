#include "gaitlab/experiments/fig5_3.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "gaitlab/experiments/walker_reports.h"
#include "gaitlab/io/results.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/models/toddler/recording.h"

namespace gaitlab::experiments {

namespace {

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

}  // namespace

void run_fig5_3(io::Config& config, RunContext& ctx) {
  const auto gains = models::walker3d::read_feedback(config.table("controller"));
  const LimitCycleSetup setup = read_limit_cycle_setup(config);
  const ThrustSweepSpec sweep = read_thrust_sweep(config.table("thrust_sweep"));
  ctx.parameters_read();
  control::FeedbackController controller(gains);
  record_limit_cycle(ctx, setup, controller, "Toddler, feedback controller (Fig. 5-3)");
  thrust_sweep(ctx, setup, sweep, gains);
}

}  // namespace gaitlab::experiments
