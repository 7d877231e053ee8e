#pragma once
/// Shared by the chapter 2 value-iteration experiments (fig2-1, fig2-2, fig2-3): reading the
/// grid/solver keys, solving, and writing the cost, value and policy maps and a closed-loop
/// trajectory of the greedy policy as CSV. Internal to src/experiments.
#include <cmath>
#include <string>
#include <vector>

#include "gaitlab/control/value_iteration.h"
#include "gaitlab/experiments/experiment.h"
#include "gaitlab/io/config.h"

namespace gaitlab::experiments::chapter2 {

/// The keys every chapter 2 value-iteration experiment shares, typed.
struct SolverParams {
  control::GridAxis position;  // [grid] first state axis
  control::GridAxis velocity;  // [grid] second state axis
  double max_input = 10;       // [actions] |u| <= this
  int actions = 21;            // [actions] count, odd so that u = 0 is one
  control::ValueIterationOptions vi;
  double initial_position = 0, initial_velocity = 0;  // [trajectory] start
  double duration = 10;                               // [trajectory] [s]
};

/// Reads [grid], [actions], [solver] and [trajectory] with the given defaults.
inline SolverParams read_solver_params(io::Config& c, SolverParams d, bool periodic_position) {
  SolverParams p = d;
  io::Config& g = c.table("grid");
  if (!periodic_position) {
    p.position.min = g.number("position_min", d.position.min, io::Range::any());
    p.position.max = g.number("position_max", d.position.max, io::Range::any());
  }
  p.position.points = static_cast<int>(g.integer("position_points", d.position.points, 3, 4001));
  p.velocity.min = g.number("velocity_min", d.velocity.min, io::Range::any());
  p.velocity.max = g.number("velocity_max", d.velocity.max, io::Range::any());
  p.velocity.points = static_cast<int>(g.integer("velocity_points", d.velocity.points, 3, 4001));
  if (!periodic_position) {
    g.require(p.position.min < p.position.max, "position_min < position_max",
              {"position_min", "position_max"});
  }
  g.require(p.velocity.min < p.velocity.max, "velocity_min < velocity_max",
            {"velocity_min", "velocity_max"});
  io::Config& a = c.table("actions");
  p.max_input = a.number("max_input", d.max_input, io::Range::greater_than(0));
  p.actions = static_cast<int>(a.integer("count", d.actions, 2, 1001));
  io::Config& s = c.table("solver");
  p.vi.dt = s.number("dt", d.vi.dt, io::Range::open(0, 10));
  p.vi.discount = s.number("discount", d.vi.discount, io::Range::open(0, 1));
  if (s.has("time_constant")) {
    // The continuous-time discount e^{−t/τ} of thesis 2.1.3, as γ = e^{−dt/τ} per interval.
    if (s.has("discount")) {
      throw io::ConfigError(c.source() + ": [solver] give either 'discount' or 'time_constant'");
    }
    p.vi.discount = control::discount_for_time_constant(
        p.vi.dt, s.number("time_constant", io::Range::greater_than(0)));
  }
  p.vi.substeps = static_cast<int>(s.integer("substeps", d.vi.substeps, 1, 1000));
  p.vi.tolerance = s.number("tolerance", d.vi.tolerance, io::Range::open(0, 1));
  p.vi.max_sweeps = static_cast<int>(s.integer("max_sweeps", d.vi.max_sweeps, 1, 10'000'000));
  const bool barycentric = d.vi.interpolation == control::Interpolation::kBarycentric;
  const std::string interp = s.string("interpolation", barycentric ? "barycentric" : "multilinear",
                                      {"multilinear", "barycentric"});
  p.vi.interpolation = interp == "barycentric" ? control::Interpolation::kBarycentric
                                               : control::Interpolation::kMultilinear;
  io::Config& t = c.table("trajectory");
  p.initial_position = t.number("initial_position", d.initial_position, io::Range::any());
  p.initial_velocity = t.number("initial_velocity", d.initial_velocity, io::Range::any());
  p.duration = t.number("duration", d.duration, io::Range::open(0, 1e4));
  return p;
}

/// Writes maps.csv: one row per grid node with the state, g(x, u*) at the greedy u*, g(x, 0),
/// J and the greedy input.
template <class P, class Cost>
void write_maps(RunContext& ctx, const control::ValueIteration<P>& vi,
                const control::ValueIterationResult& r, const Cost& cost) {
  io::CsvTable maps{{"position", "velocity", "cost_u0", "value", "input"}, {}};
  using State = typename P::State;
  using Input = typename P::Input;
  for (std::int32_t i = 0; i < vi.grid().size(); ++i) {
    const State x = vi.grid().template node<State>(i);
    maps.add_row({x[0], x[1], cost(x, Input(0.0)), r.J[i], vi.actions()[r.policy[i]][0]});
  }
  ctx.writer->write_csv("maps.csv", maps);
}

/// Writes trajectory.csv (t, position, velocity, input) of a sampled closed-loop run.
template <class Run>
void write_trajectory(RunContext& ctx, const Run& run, const std::string& name = "trajectory.csv") {
  io::CsvTable traj{{"t", "position", "velocity", "input"}, {}};
  for (std::size_t k = 0; k < run.x.size(); ++k) {
    const double u = k < run.u.size() ? run.u[k][0] : std::nan("");
    traj.add_row({run.t[k], run.x[k][0], run.x[k][1], u});
  }
  ctx.writer->write_csv(name, traj);
}

/// Adds the solver's own numbers: sweeps, final change, error bound, backups/s.
template <class P>
void add_solver_metrics(io::Metrics& m, const control::ValueIteration<P>& vi,
                        const control::ValueIterationResult& r) {
  m.add("grid_nodes", vi.grid().size());
  m.add("actions", static_cast<double>(vi.actions().size()));
  m.add("sweeps", r.sweeps);
  m.add("final_max_change", r.max_change);
  m.add("value_error_bound", r.error_bound(vi.options().discount)).note =
      "γ/(1−γ) · last max |ΔJ|: bound on max |J − J*| on the grid";
  m.add("backups_per_second",
        static_cast<double>(r.sweeps) * static_cast<double>(vi.backups_per_sweep()) /
            std::max(r.sweep_seconds, 1e-12),
        "1/s")
      .note = "timed under whatever load the machine has; see bench/ for measured figures";
}

}  // namespace gaitlab::experiments::chapter2
