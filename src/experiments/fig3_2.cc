#include "gaitlab/experiments/fig3_2.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/analysis/return_map.h"
#include "gaitlab/io/progress.h"
#include "gaitlab/models/van_der_pol/van_der_pol.h"
#include "gaitlab/parallel/parallel_for.h"

namespace gaitlab::experiments {
namespace {

using models::VanDerPol;
using Coords = Eigen::Matrix<double, 1, 1>;

/// The typed parameters of fig3-2, read and validated once from the TOML file.
struct Fig32Params {
  double mu = 0.2;                    // Van der Pol μ, >= 0
  VanDerPol::State inner_start;       // (x, ẋ)(0) of the trajectory spiralling out onto the cycle
  VanDerPol::State outer_start;       // (x, ẋ)(0) of the trajectory spiralling in onto it
  double trajectory_duration = 60.0;  // [time] of the sample trajectory
  double sample_interval = 0.02;      // [time] between trajectory samples
  double map_min = 0.05,
         map_max = 4.0;      // range of ẋ_n drawn for the return map curve, 0 < min < max
  int map_points = 80;       // points on the return map curve, >= 2
  double tolerance = 1e-10;  // integrator rtol = atol, and event time tolerance
};

Fig32Params read_params(io::Config& c) {
  Fig32Params p;
  io::Config& model = c.table("model");
  p.mu = model.number("mu", p.mu, io::Range::closed(0, 1e3));
  io::Config& traj = c.table("trajectory");
  const auto inner = traj.required_numbers("inner_start", io::Range::closed(-10, 10), 2, 2);
  const auto outer = traj.required_numbers("outer_start", io::Range::closed(-10, 10), 2, 2);
  p.inner_start = VanDerPol::State(inner[0], inner[1]);
  p.outer_start = VanDerPol::State(outer[0], outer[1]);
  p.trajectory_duration = traj.number("duration", p.trajectory_duration, io::Range::open(0, 1e4));
  p.sample_interval = traj.number("sample_interval", p.sample_interval, io::Range::open(0, 1));
  io::Config& map = c.table("return_map");
  p.map_min = map.number("min_velocity", p.map_min, io::Range::greater_than(0));
  p.map_max = map.number("max_velocity", p.map_max, io::Range::greater_than(0));
  if (p.map_max <= p.map_min) {
    throw io::ConfigError(
        c.source() + ": key 'return_map.max_velocity' = " + std::to_string(p.map_max) +
        " must be greater than 'return_map.min_velocity' = " + std::to_string(p.map_min));
  }
  p.map_points = static_cast<int>(map.integer("points", p.map_points, 2, 100000));
  io::Config& integ = c.table("integrator");
  p.tolerance = integ.number("tolerance", p.tolerance, io::Range::closed(1e-14, 1e-3));
  return p;
}

/// Van der Pol with the running integral of the divergence −μ(x² − 1) as a third state: after
/// one period on the limit cycle, exp of that integral is the return map's slope.
struct VanDerPolWithDivergence {
  using State = Eigen::Vector3d;
  VanDerPol vdp;
  State derivative(double t, const State& s) const {
    const VanDerPol::State xy(s[0], s[1]);
    const auto d = vdp.derivative(t, xy);
    return {d[0], d[1], vdp.divergence(xy)};
  }
};

}  // namespace

void run_fig3_2(io::Config& config, RunContext& ctx) {
  const Fig32Params p = read_params(config);
  ctx.parameters_read();
  const VanDerPol vdp({p.mu});

  sim::SimulationOptions options;
  options.t_final = 200;  // longest allowed return [time]
  options.integrator.rtol = options.integrator.atol = p.tolerance;
  options.events.time_tolerance = p.tolerance;
  const analysis::HyperplaneSection<VanDerPol::State> section{0, 0.0, sim::Crossing::kRising};
  const analysis::ReturnMap map(vdp, section, options);

  // Two sample trajectories (left panel), from inside and outside the limit cycle, and their
  // crossings of the section (the staircases of the right panel).
  sim::SimulationOptions traj_options = options;
  traj_options.t_final = p.trajectory_duration;
  traj_options.sampling = sim::Sampling::kInterval;
  traj_options.sample_interval = p.sample_interval;
  auto on_section = [](double, const VanDerPol::State& x) { return x[0]; };
  io::CsvTable trajectory{{"trajectory", "t", "x", "xdot"}, {}};
  io::CsvTable staircase{{"trajectory", "n", "t", "xdot_n", "xdot_next"}, {}};
  std::size_t crossings = 0;
  for (int k = 0; k < 2; ++k) {
    // A SurfaceStop that is never reached logs every crossing of the section on the way.
    const auto traj = sim::simulate(
        vdp, k == 0 ? p.inner_start : p.outer_start, 0.0, traj_options,
        sim::SurfaceStop{on_section, sim::Crossing::kRising, std::numeric_limits<int>::max()});
    if (!sim::is_normal_end(traj.status)) {
      throw std::runtime_error("fig3-2: a sample trajectory failed: " +
                               std::string(sim::to_string(traj.status)));
    }
    for (std::size_t i = 0; i < traj.trajectory.t.size(); ++i) {
      trajectory.add_row({static_cast<double>(k), traj.trajectory.t[i], traj.trajectory.x[i][0],
                          traj.trajectory.x[i][1]});
    }
    // The section crossings (t, ẋ), the start included when it lies on the section.
    const VanDerPol::State& start = k == 0 ? p.inner_start : p.outer_start;
    std::vector<std::array<double, 2>> hits;
    if (start.position() == 0 && start.velocity() > 0) hits.push_back({0.0, start.velocity()});
    for (const auto& e : traj.events) hits.push_back({e.t, e.before.velocity()});
    for (std::size_t n = 0; n + 1 < hits.size(); ++n) {
      staircase.add_row(
          {static_cast<double>(k), static_cast<double>(n), hits[n][0], hits[n][1], hits[n + 1][1]});
    }
    crossings += hits.size();
  }
  ctx.writer->write_csv("trajectory.csv", trajectory);
  ctx.writer->write_csv("staircase.csv", staircase);

  // The return map curve ẋ_n -> ẋ_{n+1} (right panel), evaluated in parallel.
  io::Progress progress("fig3-2 return map", static_cast<std::size_t>(p.map_points));
  const auto curve = parallel::parallel_map(
      static_cast<std::size_t>(p.map_points), ctx.threads, [&](std::size_t i) {
        const double v =
            p.map_min + (p.map_max - p.map_min) * static_cast<double>(i) / (p.map_points - 1);
        const auto r = map(Coords(v));
        progress.advance();
        return std::array<double, 3>{v, r.returned ? r.next[0] : std::nan(""), r.period};
      });
  io::CsvTable map_table{{"xdot_n", "xdot_next", "return_time"}, {}};
  for (const auto& row : curve) map_table.add_row({row[0], row[1], row[2]});
  ctx.writer->write_csv("return_map.csv", map_table);

  // The fixed point, its slope and period, with independent references.
  const auto fp = analysis::find_fixed_point(map, Coords(1.0), {.tolerance = 10 * p.tolerance});
  if (!fp.converged) throw std::runtime_error("fig3-2: no fixed point found: " + fp.message);
  const VanDerPolWithDivergence augmented{vdp};
  const auto loop =
      sim::simulate(augmented, Eigen::Vector3d(0.0, fp.x[0], 0.0), 0.0, options,
                    sim::SurfaceStop{[](double, const Eigen::Vector3d& s) { return s[0]; },
                                     sim::Crossing::kRising, 1});
  const double slope_reference = std::exp(loop.x[2]);
  const double slope = fp.eigenvalues[0].real();

  io::Metrics& m = *ctx.metrics;
  m.add("mu", p.mu);
  m.add("fixed_point_velocity", fp.x[0]).note =
      "ẋ where the limit cycle crosses x = 0 upward (amplitude ≈ 2 for small μ)";
  auto& slope_metric = m.add("return_map_slope", slope);
  slope_metric.reference = slope_reference;
  slope_metric.reference_source = "exp of the divergence integral over one period";
  slope_metric.tolerance = 1e-5;
  slope_metric.note = "the Floquet multiplier; < 1 means the limit cycle is stable";
  auto& period = m.add("period", fp.period, "s");
  period.reference = VanDerPol::period_series(p.mu);
  period.reference_source = "small-mu series 2π(1 + μ²/16 − 5μ⁴/3072)";
  period.tolerance = 1e-2 * std::pow(std::max(p.mu, 1e-3), 6) + 1e-7;
  period.note = "the series' truncation error is O(μ⁶)";
  m.add("fixed_point_residual", fp.residual);
  m.add("newton_iterations", fp.iterations);
  m.add("map_evaluations", fp.map_evaluations);
  m.add("trajectory_crossings", static_cast<double>(crossings));
  m.add("small_mu_slope_estimate", std::exp(-2 * std::numbers::pi * p.mu)).note =
      "exp(−2πμ), the first-order estimate of the slope";
}

}  // namespace gaitlab::experiments
