#include "gaitlab/experiments/cart_pole_lqr.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "gaitlab/control/controlled_model.h"
#include "gaitlab/control/lqr.h"
#include "gaitlab/models/cart_pole/cart_pole.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::experiments {
namespace {

using io::Range;
using models::CartPole;

/// The cart-pole under u = −K(x − x*) with the running cost xᵀQx + uᵀRu as a fifth state.
struct BalancedCartPole {
  struct State : sim::StateVector<5> {
    using StateVector::StateVector;
  };
  CartPole plant;
  Eigen::Matrix<double, 1, 4> gain;
  Eigen::Matrix4d q;
  double r = 1;

  double force(const CartPole::State& x) const { return -(gain * (x - CartPole::upright()))(0); }
  State derivative(double t, const State& s) const {
    const CartPole::State x(s.template head<4>());
    const double u = force(x);
    const Eigen::Vector4d e = x - CartPole::upright();
    State d;
    d.template head<4>() = plant.derivative(t, x, CartPole::Input(u));
    d[4] = e.dot(q * e) + r * u * u;
    return d;
  }
};

}  // namespace

void run_cart_pole_lqr(io::Config& config, RunContext& ctx) {
  CartPole::Params p;
  io::Config& plant = config.table("cart_pole");
  p.cart_mass = plant.number("cart_mass", p.cart_mass, Range::open(0, 1e4));
  p.pole_mass = plant.number("pole_mass", p.pole_mass, Range::open(0, 1e4));
  p.pole_length = plant.number("pole_length", p.pole_length, Range::open(0, 100));
  p.gravity = plant.number("gravity", p.gravity, Range::closed(0, 100));
  io::Config& cost = config.table("cost");
  const auto q = cost.required_numbers("q_diagonal", Range::at_least(0), 4, 4);
  const double r = cost.number("r", Range::greater_than(0));
  io::Config& run = config.table("run");
  const double small_tilt = run.number("small_tilt", Range::open(0, 1));
  const double large_tilt = run.number("large_tilt", Range::open(0, M_PI));
  const double duration = run.number("duration", Range::greater_than(0));
  const double sample = run.number("sample_interval", Range::open(0, 1));
  ctx.parameters_read();

  const CartPole cp(p);
  const auto lin = control::linearize(cp, CartPole::upright(), CartPole::Input::Zero());
  const Eigen::Matrix4d qm = Eigen::Vector4d(q[0], q[1], q[2], q[3]).asDiagonal();
  const auto lqr = control::lqr(lin.A, lin.B, qm, Eigen::MatrixXd::Constant(1, 1, r));
  const BalancedCartPole loop{cp, lqr.K, qm, r};

  sim::SimulationOptions o;
  o.t_final = duration;
  o.integrator.rtol = o.integrator.atol = 1e-10;
  auto balance = [&](double tilt, bool record) {
    BalancedCartPole::State s = BalancedCartPole::State::Zero();
    s.template head<4>() = CartPole::upright();
    s[1] += tilt;
    sim::SimulationOptions so = o;
    so.sampling = record ? sim::Sampling::kInterval : sim::Sampling::kNone;
    so.sample_interval = sample;
    return sim::simulate(loop, s, 0.0, so);
  };
  const auto small = balance(small_tilt, false);
  const auto large = balance(large_tilt, true);

  io::CsvTable traj{{"t", "x", "theta", "xdot", "thetadot", "force"}, {}};
  for (std::size_t i = 0; i < large.trajectory.t.size(); ++i) {
    const CartPole::State x(large.trajectory.x[i].template head<4>());
    traj.add_row({large.trajectory.t[i], x[0], x[1], x[2], x[3], loop.force(x)});
  }
  ctx.writer->write_csv("trajectory.csv", traj);

  Eigen::Vector4d e0 = Eigen::Vector4d::Zero();
  e0[1] = small_tilt;
  io::Metrics& m = *ctx.metrics;
  const Eigen::EigenSolver<Eigen::MatrixXd> closed(lin.A - lin.B * lqr.K);
  m.add("closed_loop_max_real_part", closed.eigenvalues().real().maxCoeff(), "1/s").note =
      "of A − BK at the upright equilibrium: < 0, the linearisation is stabilised";
  auto& c = m.add("small_tilt_cost", small.x[4]);
  c.reference = e0.dot(lqr.S * e0);
  c.reference_source = "x₀ᵀSx₀, the LQR cost-to-go of the linearisation";
  c.tolerance = 0.01 * *c.reference;
  c.note = "∫(xᵀQx + uᵀRu) dt of the nonlinear closed loop from a tilt of run.small_tilt rad";
  const CartPole::State end(large.x.template head<4>());
  m.add("large_tilt_final_error", (end - CartPole::upright()).norm()).note =
      "|x(T) − x*| from a tilt of run.large_tilt rad: balanced when near 0";
  m.add("riccati_residual", lqr.residual);
  m.add("k_theta", lqr.K(0, 1), "N/rad");
}

}  // namespace gaitlab::experiments
