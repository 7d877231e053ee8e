// The cart-pole's physics: energy conserved without the force, horizontal momentum changed by
// exactly the force, the hanging and upright equilibria, and the linearisation at the top
// against its closed form.
#include "gaitlab/models/cart_pole/cart_pole.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "../../support/tight_options.h"
#include "gaitlab/control/controlled_model.h"
#include "gaitlab/control/lqr.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::models {
namespace {

static_assert(control::ControlledModel<CartPole>);

sim::SimulationOptions tight(double t_final) { return testing_support::tight_options(t_final); }

TEST(CartPole, EnergyIsConservedWithoutTheForce) {
  const CartPole cp;
  const control::ClosedLoop loop{
      cp, [](double, const CartPole::State&) { return CartPole::Input::Zero().eval(); }};
  const CartPole::State x0(0.1, 2.0, -0.4, 3.0);  // swinging over the top and back
  const auto r = sim::simulate(loop, x0, 0.0, tight(5.0));
  ASSERT_EQ(r.status, sim::Status::kReachedFinalTime);
  EXPECT_NEAR(cp.energy(r.x), cp.energy(x0), 1e-8 * std::abs(cp.energy(x0)));
  EXPECT_GT(std::abs(r.x.angle() - x0.angle()), 0.5);  // it moved
  // No force: no horizontal momentum change either.
  EXPECT_NEAR(cp.horizontal_momentum(r.x), cp.horizontal_momentum(x0), 1e-8);
}

TEST(CartPole, MomentumChangesByTheForcesImpulse) {
  const CartPole cp;
  const control::ClosedLoop loop{
      cp, [](double t, const CartPole::State&) { return CartPole::Input(3 * std::cos(2 * t)); }};
  const CartPole::State x0(0.0, 0.7, 0.2, -1.0);
  const double t = 2.0;
  const auto r = sim::simulate(loop, x0, 0.0, tight(t));
  const double impulse = 1.5 * std::sin(2 * t);  // ∫ 3 cos 2s ds
  EXPECT_NEAR(cp.horizontal_momentum(r.x) - cp.horizontal_momentum(x0), impulse, 1e-8);
}

TEST(CartPole, HangingAndUprightAreEquilibria) {
  const CartPole cp;
  const CartPole::Input zero = CartPole::Input::Zero();
  EXPECT_LT(cp.derivative(0, CartPole::State(0.3, 0, 0, 0), zero).norm(), 1e-15);
  EXPECT_LT(cp.derivative(0, CartPole::upright(), zero).norm(), 1e-14);
  // Displaced from upright, the pole falls further: θ̈ has the sign of θ − π.
  EXPECT_GT(cp.derivative(0, CartPole::State(0, M_PI + 0.01, 0, 0), zero)[3], 0);
}

TEST(CartPole, LinearisationAtTheTopMatchesItsClosedForm) {
  const CartPole cp;
  const auto lin = control::linearize(cp, CartPole::upright(), CartPole::Input::Zero());
  // About θ = π, with φ = θ − π (cos θ ≈ −1, sin θ ≈ −φ): ẍ = (f + m_p g φ)/m_c and
  // φ̈ = (f + (m_c + m_p) g φ)/(m_c l).
  const double mc = cp.p.cart_mass, mp = cp.p.pole_mass, l = cp.p.pole_length, g = cp.p.gravity;
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a(0, 2) = a(1, 3) = 1;
  a(2, 1) = mp * g / mc;
  a(3, 1) = (mc + mp) * g / (mc * l);
  Eigen::Vector4d b(0, 0, 1 / mc, 1 / (mc * l));
  EXPECT_LT((lin.A - a).norm(), 1e-7);
  EXPECT_LT((lin.B - b).norm(), 1e-7);
}

TEST(CartPole, RejectsParametersOutOfRangeByName) {
  CartPole::Params p;
  p.pole_length = -1;
  try {
    const CartPole cp(p);
    FAIL() << "accepted a negative pole length";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pole_length"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitlab::models
