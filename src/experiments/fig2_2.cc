#include "gaitlab/experiments/fig2_2.h"

#include <algorithm>
#include <cmath>

#include "chapter2_common.h"
#include "gaitlab/models/double_integrator/double_integrator.h"

namespace gaitlab::experiments {
namespace {

using models::DoubleIntegrator;

/// g = ½x² + ½(|ẋ| − 5)² + u²/20 per unit time: our reading of thesis Fig. 2-2, whose caption
/// was transcribed as ½|ẋ − 5.0|². For a scalar |a|² = a², so the bars only make sense around
/// ẋ: a cost for moving at speed 5 in either direction near x = 0, which is a limit cycle. The
/// literal reading ½(ẋ − 5)² has no limit cycle: its discounted optimum comes to rest where
/// the discounted gain of moving, −5τ, balances the position cost, x τ², i.e. at x = 5/τ
/// (τ = −dt/ln γ); the experiment solves that reading too and checks this closed form.
double limit_cycle_cost(const DoubleIntegrator::State& x, const DoubleIntegrator::Input& u) {
  const double ds = std::abs(x[1]) - 5.0;
  return 0.5 * x[0] * x[0] + 0.5 * ds * ds + u[0] * u[0] / 20;
}

/// The literal transcription ½x² + ½(ẋ − 5)² + u²/20.
double literal_cost(const DoubleIntegrator::State& x, const DoubleIntegrator::Input& u) {
  const double dv = x[1] - 5.0;
  return 0.5 * x[0] * x[0] + 0.5 * dv * dv + u[0] * u[0] / 20;
}

/// The steady oscillation of a sampled run: over its last `tail` fraction, the velocity range
/// and the mean and spread of the period between upward crossings of x = 0 (times by linear
/// interpolation between samples).
struct CycleSummary {
  double min_velocity = NAN, max_velocity = NAN;
  double min_position = NAN, max_position = NAN;
  double period = NAN, period_spread = NAN;
  int cycles = 0;
};

template <class Run>
CycleSummary summarise(const Run& run, double tail) {
  CycleSummary s;
  const std::size_t n = run.x.size();
  const std::size_t first = static_cast<std::size_t>((1 - tail) * static_cast<double>(n));
  std::vector<double> crossings;
  s.min_velocity = s.min_position = INFINITY;
  s.max_velocity = s.max_position = -INFINITY;
  for (std::size_t k = first; k < n; ++k) {
    s.min_velocity = std::min(s.min_velocity, run.x[k][1]);
    s.max_velocity = std::max(s.max_velocity, run.x[k][1]);
    s.min_position = std::min(s.min_position, run.x[k][0]);
    s.max_position = std::max(s.max_position, run.x[k][0]);
    if (k > first && run.x[k - 1][0] < 0 && run.x[k][0] >= 0) {
      const double a = run.x[k - 1][0], b = run.x[k][0];
      crossings.push_back(run.t[k - 1] + (run.t[k] - run.t[k - 1]) * (-a) / (b - a));
    }
  }
  if (crossings.size() >= 2) {
    s.cycles = static_cast<int>(crossings.size()) - 1;
    s.period = (crossings.back() - crossings.front()) / s.cycles;
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t k = 1; k < crossings.size(); ++k) {
      lo = std::min(lo, crossings[k] - crossings[k - 1]);
      hi = std::max(hi, crossings[k] - crossings[k - 1]);
    }
    s.period_spread = hi - lo;
  }
  return s;
}

}  // namespace

void run_fig2_2(io::Config& config, RunContext& ctx) {
  chapter2::SolverParams defaults;
  defaults.position = {-10, 10, 161};
  defaults.velocity = {-12, 12, 161};
  defaults.max_input = 20;
  defaults.actions = 41;
  defaults.vi.dt = 0.1;
  defaults.vi.discount = 0.9;
  defaults.vi.tolerance = 1e-8;
  defaults.initial_position = 0;
  defaults.initial_velocity = 0;
  defaults.duration = 60;
  chapter2::SolverParams p = chapter2::read_solver_params(config, defaults, false);
  io::Config& second = config.table("second_trajectory");
  const double x2 = second.number("initial_position", io::Range::any());
  const double v2 = second.number("initial_velocity", io::Range::any());
  const double tail = config.table("cycle").number("tail_fraction", io::Range::open(0, 1));
  ctx.parameters_read();
  p.vi.threads = ctx.threads;

  const DoubleIntegrator plant({.max_force = p.max_input});
  const control::ValueIteration vi(
      plant, control::StateGrid<2>({p.position, p.velocity}),
      control::uniform_actions<DoubleIntegrator::Input>(-p.max_input, p.max_input, p.actions),
      limit_cycle_cost, p.vi);
  const auto r = vi.solve();
  chapter2::write_maps(ctx, vi, r, limit_cycle_cost);
  const control::GreedyPolicy<DoubleIntegrator, decltype(&limit_cycle_cost)> policy{
      &vi, &r.J, &limit_cycle_cost};
  const int steps = static_cast<int>(std::lround(p.duration / p.vi.dt));
  const auto run = control::simulate_sampled(
      plant, policy, DoubleIntegrator::State(p.initial_position, p.initial_velocity), 0.0, p.vi.dt,
      steps);
  const auto run2 = control::simulate_sampled(plant, policy, DoubleIntegrator::State(x2, v2), 0.0,
                                              p.vi.dt, steps);
  chapter2::write_trajectory(ctx, run);
  chapter2::write_trajectory(ctx, run2, "trajectory2.csv");
  const CycleSummary c1 = summarise(run, tail), c2 = summarise(run2, tail);

  io::Metrics& m = *ctx.metrics;
  chapter2::add_solver_metrics(m, vi, r);
  m.add("cycle_min_velocity", c1.min_velocity, "m/s");
  m.add("cycle_max_velocity", c1.max_velocity, "m/s").note =
      "the thesis says only that the cycle runs at a speed of about 5 (the target of the cost)";
  m.add("cycle_min_position", c1.min_position, "m");
  m.add("cycle_max_position", c1.max_position, "m");
  m.add("cycle_period", c1.period, "s").note = "mean time between upward crossings of x = 0";
  m.add("cycle_period_spread", c1.period_spread, "s").note =
      "max − min of the periods in the tail: ~dt for a settled cycle sampled every dt";
  m.add("cycles_in_tail", c1.cycles);
  auto& other = m.add("second_start_period", c2.period, "s");
  other.reference = c1.period;
  other.reference_source = "period from the first start: the same cycle attracts both";
  other.tolerance = p.vi.dt;
  auto& other_v = m.add("second_start_max_velocity", c2.max_velocity, "m/s");
  other_v.reference = c1.max_velocity;
  other_v.reference_source = "the first start's maximum velocity";
  other_v.tolerance = 0.25;

  // The literal reading of the caption: the closed loop comes to rest at x = 5/τ.
  const control::ValueIteration literal(
      plant, control::StateGrid<2>({p.position, p.velocity}),
      control::uniform_actions<DoubleIntegrator::Input>(-p.max_input, p.max_input, p.actions),
      literal_cost, p.vi);
  const auto rl = literal.solve();
  const control::GreedyPolicy<DoubleIntegrator, decltype(&literal_cost)> literal_policy{
      &literal, &rl.J, &literal_cost};
  const auto run3 = control::simulate_sampled(
      plant, literal_policy, DoubleIntegrator::State(p.initial_position, p.initial_velocity), 0.0,
      p.vi.dt, steps);
  chapter2::write_trajectory(ctx, run3, "trajectory_literal.csv");
  const double tau = -p.vi.dt / std::log(p.vi.discount);
  auto& rest = m.add("literal_cost_rest_position", run3.x.back()[0], "m");
  rest.reference = 5 / tau;
  rest.reference_source = "x = 5/τ, τ = −dt/ln γ: first-order balance of the discounted costs";
  rest.tolerance = 0.1 * rest.reference.value() +
                   2 * (p.position.max - p.position.min) / (p.position.points - 1);
  rest.note = "the literal caption ½(ẋ − 5)² gives a rest point, not a limit cycle";
  m.add("literal_cost_final_velocity", run3.x.back()[1], "m/s");
}

}  // namespace gaitlab::experiments
