#include "gaitlab/experiments/frontal_plane.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "gaitlab/io/progress.h"
#include "gaitlab/models/curved_foot/foot_design.h"
#include "gaitlab/models/curved_foot/walker_config.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/sim/simulate.h"
#include "gaitlab/util/short_number.h"

namespace gaitlab::experiments {
namespace {

/// The typed parameters of frontal-plane.
struct FrontalParams {
  WalkerProperties walker;
  double rf_min = 0.3, rf_max = 2.0;  // sweep of the foot radius [m], above the COM height
  int rf_points = 60;
  std::vector<double> amplitudes{0.05, 0.1,
                                 0.2};  // peak rolls at which the frequency is drawn [rad]
  double rf = 0.75;                     // radius of the sample trajectory [m]
  double initial_roll = 0.15;           // of the sample trajectory, at rest [rad]
  double duration = 4;                  // of the sample trajectory [s]
  double sample_interval = 0.002;       // [s]
  double target_frequency = 1.4;        // the Rf giving this frequency is reported [Hz]
  double tolerance = 1e-10;
};

FrontalParams read_params(io::Config& c) {
  FrontalParams p;
  p.walker = read_walker(c.table("walker"));
  io::Config& sweep = c.table("rf_sweep");
  p.rf_min = sweep.number("min", p.rf_min, io::Range::open(0, 100));
  p.rf_max = sweep.number("max", p.rf_max, io::Range::open(0, 100));
  p.rf_points = static_cast<int>(sweep.integer("points", p.rf_points, 2, 100000));
  p.amplitudes = sweep.numbers("amplitudes", p.amplitudes, io::Range::open(0, 1), 1, 16);
  sweep.require(p.walker.com_height() < p.rf_min && p.rf_min < p.rf_max,
                "COM height < min < max, the COM height " + short_number(p.walker.com_height()) +
                    " m from keys 'walker.leg_mass', 'walker.hip_mass', 'walker.leg_length' "
                    "and 'walker.com_below_hip'",
                {"min", "max"});
  io::Config& traj = c.table("trajectory");
  p.rf = traj.number("rf", p.rf, io::Range::open(0, 100));
  p.initial_roll = traj.number("initial_roll", p.initial_roll, io::Range::open(0, 1));
  p.duration = traj.number("duration", p.duration, io::Range::open(0, 1e3));
  p.sample_interval = traj.number("sample_interval", p.sample_interval, io::Range::open(0, 1));
  p.target_frequency =
      c.table("design").number("target_frequency", p.target_frequency, io::Range::open(0, 100));
  p.tolerance =
      c.table("integrator").number("tolerance", p.tolerance, io::Range::closed(1e-13, 1e-4));
  return p;
}

}  // namespace

void run_frontal_plane(io::Config& config, RunContext& ctx) {
  const FrontalParams p = read_params(config);
  ctx.parameters_read();
  const std::size_t n_amp = p.amplitudes.size();

  // Frequency against Rf at each amplitude, with the gap-free small-amplitude closed form.
  io::Progress progress("frontal-plane Rf sweep", static_cast<std::size_t>(p.rf_points));
  const auto rows = parallel::parallel_map(
      static_cast<std::size_t>(p.rf_points), ctx.threads, [&](std::size_t i) {
        const double rf =
            p.rf_min + (p.rf_max - p.rf_min) * static_cast<double>(i) / (p.rf_points - 1);
        std::vector<double> row{rf};
        const auto model = frontal_model(p.walker, rf);
        for (double a : p.amplitudes) {
          row.push_back(1 / rocking_period(model, a, p.tolerance));
        }
        row.push_back(model.small_amplitude_frequency_without_gap() / (2 * std::numbers::pi));
        row.push_back(model.impact_energy_loss_fraction());
        row.push_back(1 - std::pow(model.thesis_impact_coefficient(), 2));
        progress.advance();
        return row;
      });
  std::vector<std::string> cols{"rf"};
  for (std::size_t k = 0; k < n_amp; ++k) cols.push_back("frequency_" + std::to_string(k));
  cols.insert(cols.end(), {"frequency_linear_no_gap", "energy_loss_fraction",
                           "energy_loss_fraction_thesis_formula"});
  io::CsvTable sweep{cols, {}};
  for (const auto& r : rows) sweep.add_row(r);
  ctx.writer->write_csv("rf_sweep.csv", sweep);
  io::CsvTable amps{{"index", "amplitude"}, {}};
  for (std::size_t k = 0; k < n_amp; ++k) amps.add_row({double(k), p.amplitudes[k]});
  ctx.writer->write_csv("amplitudes.csv", amps);

  // A damped rocking from rest at initial_roll; the energy before and after every impact.
  const auto model = frontal_model(p.walker, p.rf);
  sim::SimulationOptions o;
  o.t_final = p.duration;
  o.integrator.rtol = o.integrator.atol = p.tolerance;
  o.events.time_tolerance = p.tolerance;
  o.sampling = sim::Sampling::kInterval;
  o.sample_interval = p.sample_interval;
  const auto run = sim::simulate(model, models::FrontalPlane::State(p.initial_roll, 0.0), 0.0, o);
  // The rocking ends in chatter on the inner edges (a rocking block's Zeno sequence of
  // impacts), which the simulator reports; the trajectory up to it is what is drawn.
  if (!sim::is_normal_end(run.status) && run.status != sim::Status::kZenoChatter) {
    throw std::runtime_error("frontal-plane: the rocking trajectory failed: " +
                             std::string(sim::to_string(run.status)));
  }
  io::CsvTable traj{{"t", "roll", "roll_rate", "energy"}, {}};
  for (std::size_t i = 0; i < run.trajectory.t.size(); ++i) {
    const auto& x = run.trajectory.x[i];
    traj.add_row({run.trajectory.t[i], x.roll(), x.roll_rate(), model.energy(x)});
  }
  ctx.writer->write_csv("trajectory.csv", traj);
  io::CsvTable impacts{{"t", "energy_before", "energy_after", "loss_fraction_of_kinetic"}, {}};
  const double rest = model.energy(models::FrontalPlane::State(0.0, 0.0));
  double first_loss = std::nan("");
  for (const auto& e : run.events) {
    if (e.guard != models::FrontalPlane::kImpactGuard) continue;
    const double eb = model.energy(e.before), ea = model.energy(e.after);
    const double frac = (eb - ea) / (eb - rest);
    if (std::isnan(first_loss)) first_loss = frac;
    impacts.add_row({e.t, eb, ea, frac});
  }
  ctx.writer->write_csv("impacts.csv", impacts);

  // The Rf that gives the target frequency at the first amplitude (bisection; the frequency
  // rises with Rf).
  auto freq = [&](double rf) {
    return 1 / rocking_period(frontal_model(p.walker, rf), p.amplitudes[0], p.tolerance);
  };
  double lo = p.rf_min, hi = p.rf_max;
  const bool bracketed = freq(lo) <= p.target_frequency && freq(hi) >= p.target_frequency;
  for (int i = 0; bracketed && i < 60 && hi - lo > 1e-10; ++i) {
    const double mid = 0.5 * (lo + hi);
    (freq(mid) < p.target_frequency ? lo : hi) = mid;
  }

  io::Metrics& m = *ctx.metrics;
  m.add("com_height", p.walker.com_height(), "m");
  m.add("inner_edge_angle", p.walker.inner_edge_angle, "rad").note = "φ; the thesis's 0.03 rad";
  m.add("rf", p.rf, "m").note = "foot radius of the sample trajectory";
  m.add("rocking_frequency", freq(p.rf), "Hz").note = "at the first amplitude of rf_sweep";
  auto& lin = m.add("rocking_frequency_small_amplitude_no_gap",
                    model.small_amplitude_frequency_without_gap() / (2 * std::numbers::pi), "Hz");
  lin.note = "closed form sqrt(m g a/(I + m (Rf − a)²))/2π of the foot without the inner gap";
  auto& loss = m.add("energy_loss_fraction_per_impact", first_loss);
  loss.reference = model.impact_energy_loss_fraction();
  loss.reference_source =
      "1 − c², c = (I + m d² cos 2β)/(I + m d²), angular momentum about the "
      "new edge (derived)";
  loss.tolerance = 1e-6;
  loss.note = "fraction of the kinetic energy removed at the first simulated impact";
  m.add("energy_loss_fraction_thesis_formula", 1 - std::pow(model.thesis_impact_coefficient(), 2))
      .note = "from the thesis's θ̇⁺ = θ̇⁻ cos 2β, exact only for a point mass (I = 0)";
  m.add("impacts_simulated", static_cast<double>(impacts.rows.size()));
  m.add("trajectory_end", static_cast<double>(run.t), "s").note =
      std::string("ended by ") + std::string(sim::to_string(run.status));
  auto& rf_target =
      m.add("rf_for_target_frequency", bracketed ? 0.5 * (lo + hi) : std::nan(""), "m");
  rf_target.note =
      "Rf whose rocking has the target frequency (design.target_frequency; the "
      "thesis's 1.4 Hz) at the first amplitude; the thesis does not print its Rf";
}

}  // namespace gaitlab::experiments
