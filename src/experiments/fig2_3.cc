#include "gaitlab/experiments/fig2_3.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "chapter2_common.h"
#include "gaitlab/models/pendulum/pendulum.h"

namespace gaitlab::experiments {
namespace {

using models::Pendulum;

/// θ wrapped into [−π, π).
double wrap(double theta) {
  return theta -
         2 * std::numbers::pi * std::floor((theta + std::numbers::pi) / (2 * std::numbers::pi));
}

/// g = 4θ² + ½θ̇² + u²/10 (thesis Fig. 2-3) with θ wrapped, per unit time.
double pendulum_cost(const Pendulum::State& x, const Pendulum::Input& u) {
  const double th = wrap(x[0]);
  return 4 * th * th + 0.5 * x[1] * x[1] + u[0] * u[0] / 10;
}

}  // namespace

void run_fig2_3(io::Config& config, RunContext& ctx) {
  chapter2::SolverParams defaults;
  defaults.position = {-std::numbers::pi, std::numbers::pi, 101, true};
  defaults.velocity = {-10, 10, 101};
  defaults.max_input = 5;
  defaults.actions = 41;
  defaults.vi.dt = 0.05;
  defaults.vi.discount = 0.9;
  defaults.vi.tolerance = 1e-8;
  defaults.initial_position = std::numbers::pi;
  defaults.initial_velocity = 0;
  defaults.duration = 10;
  chapter2::SolverParams p = chapter2::read_solver_params(config, defaults, true);
  io::Config& goal = config.table("goal");
  const double goal_angle = goal.number("angle", io::Range::greater_than(0));
  const double goal_rate = goal.number("rate", io::Range::greater_than(0));
  ctx.parameters_read();
  p.vi.threads = ctx.threads;
  p.position.periodic = true;

  const Pendulum plant({.max_torque = p.max_input});
  const control::ValueIteration vi(
      plant, control::StateGrid<2>({p.position, p.velocity}),
      control::uniform_actions<Pendulum::Input>(-p.max_input, p.max_input, p.actions),
      pendulum_cost, p.vi);
  const auto r = vi.solve();
  chapter2::write_maps(ctx, vi, r, pendulum_cost);
  const control::GreedyPolicy<Pendulum, decltype(&pendulum_cost)> policy{&vi, &r.J, &pendulum_cost};
  const int steps = static_cast<int>(std::lround(p.duration / p.vi.dt));
  auto run = control::simulate_sampled(
      plant, policy, Pendulum::State(p.initial_position, p.initial_velocity), 0.0, p.vi.dt, steps);
  for (auto& x : run.x) x[0] = wrap(x[0]);
  chapter2::write_trajectory(ctx, run);

  // Time at which the state enters the goal box and stays there to the end of the run.
  double reached = NAN;
  for (std::size_t k = run.x.size(); k-- > 0;) {
    if (std::abs(run.x[k][0]) > goal_angle || std::abs(run.x[k][1]) > goal_rate) break;
    reached = run.t[k];
  }
  double max_u = 0;
  for (const auto& u : run.u) max_u = std::max(max_u, std::abs(u[0]));
  int reversals = 0;  // swings: sign changes of θ̇ before reaching the goal
  for (std::size_t k = 1; k < run.x.size() && !(run.t[k] >= reached); ++k) {
    if (run.x[k - 1][1] * run.x[k][1] < 0) ++reversals;
  }

  io::Metrics& m = *ctx.metrics;
  chapter2::add_solver_metrics(m, vi, r);
  m.add("torque_limit", p.max_input, "N·m").note =
      "below m g l = 9.8 N·m: the pendulum cannot be lifted directly and must be swung up";
  auto& goal_metric = m.add("reaches_upright", std::isfinite(reached) ? 1.0 : 0.0);
  goal_metric.reference = 1;
  goal_metric.reference_source = "the goal: θ = 0 (upright) reached from θ = π and held";
  goal_metric.tolerance = 0;
  m.add("time_to_upright", reached, "s").note =
      "first time after which |θ| <= goal.angle and |θ̇| <= goal.rate to the end of the run";
  auto& torque = m.add("max_applied_torque", max_u, "N·m");
  torque.reference = p.max_input;
  torque.reference_source = "the torque limit (must not be exceeded)";
  torque.tolerance = 1e-12;
  m.add("swing_reversals", reversals).note = "sign changes of θ̇ on the way up (pumping swings)";
  m.add("final_angle", run.x.back()[0], "rad");
  m.add("final_rate", run.x.back()[1], "rad/s");
}

}  // namespace gaitlab::experiments
