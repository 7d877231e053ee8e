#include "gaitlab/experiments/fig4_3.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/io/animation.h"
#include "gaitlab/io/simulation_config.h"
#include "gaitlab/models/rimless_wheel/config.h"
#include "gaitlab/models/rimless_wheel/rimless_wheel.h"
#include "gaitlab/models/rimless_wheel/step_map.h"

namespace gaitlab::experiments {
namespace {

using models::RimlessWheel;
using Coords = analysis::RimlessWheelMap::Coords;

/// Stance time from θ = −α to α starting at rate ω0 > ω1, by composite Simpson quadrature of
/// dt = dθ / θ̇(θ) with θ̇² = ω0² + 2(g/l)(cos(α − γ) − cos(θ + γ)) (energy conservation):
/// an independent check of the simulated period.
double stance_time_quadrature(const RimlessWheel& w, double omega0) {
  const double a = w.p.half_angle, g = w.p.slope, gl = w.g_over_l();
  auto inv_rate = [&](double th) {
    return 1 / std::sqrt(omega0 * omega0 + 2 * gl * (std::cos(a - g) - std::cos(th + g)));
  };
  constexpr int kN = 20000;  // even
  const double h = 2 * a / kN;
  double s = inv_rate(-a) + inv_rate(a);
  for (int i = 1; i < kN; ++i) s += (i % 2 ? 4 : 2) * inv_rate(-a + i * h);
  return s * h / 3;
}

/// The trajectory as an animation (animation.json): one body, the wheel, its frame at the hub
/// with spoke 0 along −z. The stance contact moves by ±2l·sin α along the slope at each forward
/// (backward) strike; the hub is l(sin(θ + γ), cos(θ + γ)) above it, and the wheel has turned
/// by θ + γ + 2α·(net strikes) about +y (θ is measured from the slope normal, γ the slope).
/// Samples at an impact's time (before and after) give one frame, the one after: the pose is
/// continuous through it.
io::Animation wheel_animation(const RimlessWheel& w,
                              const sim::SimulationResult<RimlessWheel::State>& run) {
  const double l = w.p.leg_length, a = w.p.half_angle, g = w.p.slope;
  io::Animation anim;
  char title[96];
  std::snprintf(title, sizeof title, "Rimless wheel (thesis Fig. 4-3): α = %.4g rad, γ = %.4g rad",
                a, g);
  anim.title = title;
  anim.ramp_slope = g;
  io::AnimationBody wheel{"wheel", {}};
  const int spokes = std::max(3, static_cast<int>(std::lround(std::numbers::pi / a)));
  const double radius = 0.02 * l;  // drawing only, m
  for (int i = 0; i < spokes; ++i) {
    const double phi = 2 * a * i;
    io::AnimationShape spoke;
    spoke.kind = io::AnimationShape::Kind::kCapsule;
    spoke.size = {radius, l / 2, 0};
    spoke.position = {-std::sin(phi) * l / 2, 0, -std::cos(phi) * l / 2};
    spoke.orientation = io::axis_angle(0, 1, 0, phi);
    spoke.rgba = i == 0 ? std::array<double, 4>{0.8, 0.25, 0.2, 1}
                        : std::array<double, 4>{0.3, 0.35, 0.45, 1};
    wheel.shapes.push_back(spoke);
  }
  io::AnimationShape hub;
  hub.kind = io::AnimationShape::Kind::kSphere;
  hub.size = {0.08 * l, 0, 0};
  hub.rgba = {0.2, 0.2, 0.25, 1};
  wheel.shapes.push_back(hub);
  anim.bodies.push_back(std::move(wheel));

  io::Animation::Trace angle{"θ (rad)", {}}, rate{"θ̇ (rad/s)", {}};
  const double step = 2 * l * std::sin(a);  // m along the slope per strike
  std::size_t next_event = 0;
  int net_strikes = 0;
  for (std::size_t k = 0; k < run.trajectory.t.size(); ++k) {
    const double t = run.trajectory.t[k];
    while (next_event < run.events.size() && run.events[next_event].t <= t) {
      net_strikes += w.angle(run.events[next_event].before) > 0 ? 1 : -1;
      ++next_event;
    }
    if (!anim.times.empty() && !(t > anim.times.back())) {
      // The second sample at an impact (after it, with the strike counted) replaces the first.
      anim.times.pop_back();
      anim.poses.pop_back();
      angle.values.pop_back();
      rate.values.pop_back();
    }
    const auto& x = run.trajectory.x[k];
    const double th = w.angle(x);
    const double s = net_strikes * step;
    const io::Pose pose{
        {s * std::cos(g) + l * std::sin(th + g), 0, -s * std::sin(g) + l * std::cos(th + g)},
        io::axis_angle(0, 1, 0, th + g + 2 * a * net_strikes)};
    anim.add_frame(t, {pose});
    angle.values.push_back(th);
    rate.values.push_back(x.rate());
  }
  anim.traces = {std::move(angle), std::move(rate)};
  return anim;
}

}  // namespace

void run_fig4_3(io::Config& config, RunContext& ctx) {
  const RimlessWheel wheel(models::read_rimless_wheel(config));
  const sim::SimulationOptions options = io::read_integrator(config);
  io::Config& traj = config.table("trajectory");
  const double rate0 = traj.number("initial_rate", io::Range::closed(-50, 50));
  const double duration = traj.number("duration", io::Range::open(0, 1e4));
  const double interval = traj.number("sample_interval", io::Range::open(0, 1));
  ctx.parameters_read();

  // The trajectory from θ = −α (the thesis's red dot), in the thesis's section convention.
  const analysis::RimlessWheelSection section(wheel);
  sim::SimulationOptions o = options;
  o.t_final = duration;
  o.sampling = sim::Sampling::kInterval;
  o.sample_interval = interval;
  const auto run = sim::simulate(wheel, section.lift(Coords(rate0)), 0.0, o);
  if (!sim::is_normal_end(run.status)) {
    throw std::runtime_error("fig4-3: the trajectory failed: " +
                             std::string(sim::to_string(run.status)));
  }
  io::CsvTable table{{"t", "theta", "theta_dot", "energy"}, {}};
  for (std::size_t i = 0; i < run.trajectory.t.size(); ++i) {
    const auto& x = run.trajectory.x[i];
    table.add_row({run.trajectory.t[i], wheel.angle(x), x.rate(), wheel.energy(x)});
  }
  ctx.writer->write_csv("trajectory.csv", table);
  io::CsvTable impacts{{"t", "theta", "rate_before", "rate_after"}, {}};
  for (const auto& e : run.events) {
    impacts.add_row({e.t, wheel.angle(e.before), e.before.rate(), e.after.rate()});
  }
  ctx.writer->write_csv("impacts.csv", impacts);
  ctx.writer->write_text("animation.json", wheel_animation(wheel, run).to_json().dump() + "\n");

  // The limit cycle: the rolling fixed point of the simulated map.
  const analysis::RimlessWheelMap analytic(wheel);
  if (!analytic.rolling_exists()) {
    throw std::runtime_error("fig4-3: no rolling fixed point at this slope (ω*_roll <= ω1)");
  }
  const analysis::RimlessWheelSimulatedMap map(wheel, section, options);
  const auto fp = analysis::find_fixed_point(map, Coords(analytic.rolling_fixed_point() * 1.1),
                                             {.tolerance = 20 * options.integrator.rtol});
  if (!fp.converged) throw std::runtime_error("fig4-3: no fixed point found: " + fp.message);
  const auto cycle = map.trajectory(fp.x, interval / 5);
  io::CsvTable cycle_table{{"t", "theta", "theta_dot"}, {}};
  for (std::size_t i = 0; i < cycle.trajectory.t.size(); ++i) {
    cycle_table.add_row(
        {cycle.trajectory.t[i], wheel.angle(cycle.trajectory.x[i]), cycle.trajectory.x[i].rate()});
  }
  ctx.writer->write_csv("limit_cycle.csv", cycle_table);

  io::Metrics& m = *ctx.metrics;
  auto& roll = m.add("rolling_fixed_point", fp.x[0], "rad/s");
  roll.reference = analytic.rolling_fixed_point();
  roll.reference_source = "cot(2α)·sqrt(4(g/l) sin α sin γ) (thesis 4.1.4, derived)";
  roll.tolerance = 1e-8;
  roll.note = "θ̇ just after transfer of support on the limit cycle (simulated map)";
  auto& mult = m.add("rolling_multiplier", fp.eigenvalues[0].real());
  mult.reference = analytic.rolling_multiplier();
  mult.reference_source = "f'(ω*) = cos²2α of the analytic map";
  mult.tolerance = 1e-5;
  auto& period = m.add("step_period", fp.period, "s");
  period.reference = stance_time_quadrature(wheel, fp.x[0]);
  period.reference_source = "Simpson quadrature of dθ/θ̇ from energy conservation";
  period.tolerance = 1e-8;
  m.add("step_length", 2 * wheel.p.leg_length * std::sin(wheel.p.half_angle), "m");
  m.add("forward_speed", 2 * wheel.p.leg_length * std::sin(wheel.p.half_angle) / fp.period, "m/s");
  m.add("omega1", analytic.omega1(), "rad/s").note = "least θ̇_n that vaults the stance spoke";
  m.add("trajectory_impacts", static_cast<double>(run.events.size()));
  double drift = 0;  // largest relative energy change between impacts along the trajectory
  for (std::size_t i = 1; i < run.trajectory.t.size(); ++i) {
    if (run.trajectory.t[i] == run.trajectory.t[i - 1]) continue;  // an impact
    bool impact_between = false;
    for (const auto& e : run.events) {
      impact_between |= e.t > run.trajectory.t[i - 1] && e.t <= run.trajectory.t[i];
    }
    if (impact_between) continue;
    const double e0 = wheel.energy(run.trajectory.x[i - 1]);
    drift = std::max(drift, std::abs(wheel.energy(run.trajectory.x[i]) - e0) / std::abs(e0));
  }
  m.add("stance_energy_drift", drift).note =
      "largest relative energy change between consecutive samples within a stance phase";
}

}  // namespace gaitlab::experiments
