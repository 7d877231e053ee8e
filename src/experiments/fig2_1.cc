#include "gaitlab/experiments/fig2_1.h"

#include <cmath>

#include "chapter2_common.h"
#include "gaitlab/control/lqr.h"
#include "gaitlab/models/double_integrator/double_integrator.h"

namespace gaitlab::experiments {
namespace {

using models::DoubleIntegrator;

/// g = ½x² + ½ẋ² + u²/10 (thesis Fig. 2-1), per unit time.
double quadratic_cost(const DoubleIntegrator::State& x, const DoubleIntegrator::Input& u) {
  return 0.5 * x[0] * x[0] + 0.5 * x[1] * x[1] + u[0] * u[0] / 10;
}

}  // namespace

void run_fig2_1(io::Config& config, RunContext& ctx) {
  chapter2::SolverParams defaults;
  defaults.position = {-5, 5, 101};
  defaults.velocity = {-5, 5, 101};
  defaults.max_input = 10;
  defaults.actions = 41;
  defaults.vi.dt = 0.1;
  defaults.vi.discount = 0.9;
  defaults.vi.tolerance = 1e-9;
  defaults.initial_position = -3;
  defaults.initial_velocity = 2;
  defaults.duration = 8;
  chapter2::SolverParams p = chapter2::read_solver_params(config, defaults, false);
  const double interior =
      config.table("comparison").number("interior_fraction", io::Range::open(0, 1));
  ctx.parameters_read();
  p.vi.threads = ctx.threads;

  const DoubleIntegrator plant({.max_force = p.max_input});
  const control::ValueIteration vi(
      plant, control::StateGrid<2>({p.position, p.velocity}),
      control::uniform_actions<DoubleIntegrator::Input>(-p.max_input, p.max_input, p.actions),
      quadratic_cost, p.vi);
  const auto r = vi.solve();
  chapter2::write_maps(ctx, vi, r, quadratic_cost);
  const control::GreedyPolicy<DoubleIntegrator, decltype(&quadratic_cost)> policy{&vi, &r.J,
                                                                                  &quadratic_cost};
  const int steps = static_cast<int>(std::lround(p.duration / p.vi.dt));
  const auto run = control::simulate_sampled(
      plant, policy, DoubleIntegrator::State(p.initial_position, p.initial_velocity), 0.0, p.vi.dt,
      steps);
  chapter2::write_trajectory(ctx, run);

  // The exact analogue of the grid problem: ZOH dynamics, stage cost g·dt, discount γ.
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const auto [Ad, Bd] = control::discretize(A, B, p.vi.dt);
  const auto lqr = control::dlqr(Ad, Bd, 0.5 * p.vi.dt * Eigen::MatrixXd::Identity(2, 2),
                                 Eigen::MatrixXd::Constant(1, 1, 0.1 * p.vi.dt), p.vi.discount);
  // The continuous discounted LQR with τ = −dt / ln γ, for reference.
  const double tau = -p.vi.dt / std::log(p.vi.discount);
  const auto clqr = control::lqr(A, B, 0.5 * Eigen::MatrixXd::Identity(2, 2),
                                 Eigen::MatrixXd::Constant(1, 1, 0.1), 1 / tau);

  // Policy and value errors at the interior nodes (|x| and |ẋ| within the interior fraction of
  // the half-widths, and |u_LQR| inside the action range).
  io::CsvTable cmp{{"position", "velocity", "input_vi", "input_lqr", "value_vi", "value_lqr"}, {}};
  double max_u_err = 0, sum_u_err2 = 0, max_j_rel = 0;
  int count = 0;
  const double cx = 0.5 * (p.position.min + p.position.max),
               hx = 0.5 * (p.position.max - p.position.min);
  const double cv = 0.5 * (p.velocity.min + p.velocity.max),
               hv = 0.5 * (p.velocity.max - p.velocity.min);
  for (std::int32_t i = 0; i < vi.grid().size(); ++i) {
    const auto x = vi.grid().node<DoubleIntegrator::State>(i);
    const double u_lqr = -(lqr.K * x)(0);
    const double j_lqr = x.dot(lqr.S * x);
    cmp.add_row({x[0], x[1], vi.actions()[r.policy[i]][0], u_lqr, r.J[i], j_lqr});
    if (std::abs(x[0] - cx) > interior * hx || std::abs(x[1] - cv) > interior * hv) continue;
    if (std::abs(u_lqr) > p.max_input) continue;
    const double e = std::abs(vi.actions()[r.policy[i]][0] - u_lqr);
    max_u_err = std::max(max_u_err, e);
    sum_u_err2 += e * e;
    if (j_lqr > 0.1) max_j_rel = std::max(max_j_rel, std::abs(r.J[i] - j_lqr) / j_lqr);
    ++count;
  }
  ctx.writer->write_csv("lqr_comparison.csv", cmp);

  io::Metrics& m = *ctx.metrics;
  chapter2::add_solver_metrics(m, vi, r);
  const double spacing = 2 * p.max_input / (p.actions - 1);
  m.add("action_spacing", spacing, "N").note = "policy errors below half of this are quantisation";
  m.add("interior_nodes", count);
  auto& max_err = m.add("interior_policy_max_error", max_u_err, "N");
  max_err.reference = 0;
  max_err.reference_source = "discounted discrete LQR of the same sampled problem (u = −Kx)";
  max_err.tolerance = spacing;
  max_err.note = "max |u_VI − u_LQR| over interior nodes; agrees within one action spacing";
  m.add("interior_policy_rms_error", std::sqrt(sum_u_err2 / std::max(count, 1)), "N");
  m.add("interior_value_max_relative_error", max_j_rel).note =
      "max |J_VI − xᵀSx| / xᵀSx over interior nodes with xᵀSx > 0.1";
  auto& k0 = m.add("lqr_gain_position", lqr.K(0, 0), "N/m");
  k0.reference = clqr.K(0, 0);
  k0.reference_source = "continuous discounted LQR, τ = −dt/ln γ (differs by O(dt))";
  auto& k1 = m.add("lqr_gain_velocity", lqr.K(0, 1), "N·s/m");
  k1.reference = clqr.K(0, 1);
  k1.reference_source = k0.reference_source;
  m.add("trajectory_final_distance", run.x.back().norm()).note =
      "|x| at the end of the closed-loop trajectory (the origin is the goal)";
}

}  // namespace gaitlab::experiments
