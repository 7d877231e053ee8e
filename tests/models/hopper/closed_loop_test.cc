// The hopper under Raibert's controller (thesis 6.2) as a closed hybrid loop: the retracted leg
// lands at rest at its set length, the energy balance of a hop closes, the steady apex rises
// monotonically with the thrust, the steady gait forgets the drop height, and T_s is the last
// stance's measured duration.
#include "gaitlab/models/hopper/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gaitlab/sim/simulate.h"

namespace gaitlab::models {
namespace {

sim::SimulationOptions tight(double t_final) {
  sim::SimulationOptions o;
  o.t_final = t_final;
  o.integrator.rtol = o.integrator.atol = 1e-9;
  o.events.time_tolerance = 1e-11;
  o.sampling = sim::Sampling::kNone;
  o.record_events = true;
  o.max_steps = 10'000'000;
  return o;
}

HopperLoop raibert_loop(const RaibertGains& gains = {},
                        RaibertForm form = RaibertForm::kAutonomous) {
  return HopperLoop(Hopper{}, gains, form, HopperCost{}, HopperNetwork{});
}

/// Runs `loop` from an upright drop with the whole robot's COM at rest at `height` [m].
sim::SimulationResult<HopperLoop::State> drop(const HopperLoop& loop, double height, double t) {
  const Hopper::State x0 = loop.hopper().at_rest_with_com(0, 0, 1.0, 0, height);
  const auto r = sim::simulate(loop, loop.initial(x0), 0.0, tight(t));
  EXPECT_EQ(r.status, sim::Status::kReachedFinalTime);
  return r;
}

/// The steady gait at the end of a run: apex of the whole robot's COM after the last lift-off
/// [m], the last touchdown-to-touchdown period [s] and the COM's mean speed over it [m/s].
struct Gait {
  double apex = 0, period = 0, speed = 0;
};
Gait last_hop(const Hopper& h, const sim::SimulationResult<HopperLoop::State>& r) {
  std::vector<double> td_t, td_x;
  Gait g;
  for (const auto& e : r.events) {
    const Hopper::State s = e.after.plant();
    if (e.guard == HopperLoop::kTouchdown) {
      td_t.push_back(e.t);
      td_x.push_back(h.center_of_mass(s).x());
    } else if (e.guard == HopperLoop::kLiftoff) {
      const Eigen::Vector2d v = h.linear_momentum(s) / h.parameters().total_mass();
      g.apex = h.center_of_mass(s).y() + v.y() * v.y() / (2 * h.parameters().gravity);
    }
  }
  const std::size_t n = td_t.size();
  if (n < 2) return g;
  g.period = td_t[n - 1] - td_t[n - 2];
  g.speed = (td_x[n - 1] - td_x[n - 2]) / g.period;
  return g;
}

TEST(HopperLoop, TheRetractedLegLandsAtRestAtItsSetLength) {
  const HopperLoop loop = raibert_loop();
  const auto r = drop(loop, 1.8, 30);
  const double set_length = 1.0 + loop.gains().retract;
  int touchdowns = 0;
  for (const auto& e : r.events) {
    if (e.guard != HopperLoop::kTouchdown || e.t < 20) continue;
    ++touchdowns;
    // Held against the moved stop in flight: at the set length, not swinging.
    EXPECT_NEAR(e.before.plant().leg_length(), set_length, 1e-4) << e.t;
    EXPECT_NEAR(e.before.plant().leg_length_rate(), 0.0, 1e-3) << e.t;
  }
  EXPECT_GE(touchdowns, 5);
}

// The closed loop with an energy ledger: hip work ∫τ(θ̇ − φ̇) dt and dissipation (stop and
// ground dampers) as quadratures, and the leg actuator's work: the power of its force, and the
// jump of the leg's potential where a phase switch steps the set-point.
struct LedgerLoop {
  struct State : sim::StateVector<18> {
    using StateVector::StateVector;
    HopperLoop::State loop() const { return HopperLoop::State(this->template head<15>()); }
    double hip_work() const { return (*this)[15]; }
    double dissipated() const { return (*this)[16]; }
    double leg_work() const { return (*this)[17]; }
  };
  static constexpr auto kGuardDirections = HopperLoop::kGuardDirections;
  HopperLoop inner;

  State derivative(double t, const State& x) const {
    const HopperLoop::State l = x.loop();
    const Hopper::State p = l.plant();
    const Hopper::Input u = inner.control(l);
    State d;
    d.template head<15>() = inner.derivative(t, l);
    d[15] = u[0] * (p.leg_angle_rate() - p.body_angle_rate());
    d[16] = inner.hopper().dissipated_power(p, u[1]);
    d[17] = u[2] * p.leg_length_rate();  // the leg force's power (zero for π_w = 0)
    return d;
  }
  std::array<double, HopperLoop::kGuards> guards(double t, const State& x) const {
    return inner.guards(t, x.loop());
  }
  sim::Reset<State> reset(int guard, double t, const State& x) const {
    const HopperLoop::State before = x.loop();
    const auto r = inner.reset(guard, t, before);
    sim::Reset<State> out{x, r.action};
    out.state.template head<15>() = r.state;
    const Hopper& h = inner.hopper();
    out.state[17] += h.leg_potential(r.state.plant(), inner.control(r.state)[1]) -
                     h.leg_potential(before.plant(), inner.control(before)[1]);
    return out;
  }
};

TEST(HopperLoop, EnergyBalanceOfEachHopCloses) {
  for (const RaibertForm form : {RaibertForm::kAutonomous, RaibertForm::kStateMachine}) {
    const LedgerLoop m{raibert_loop({}, form)};
    const Hopper& h = m.inner.hopper();
    LedgerLoop::State x0 = LedgerLoop::State::Zero();
    x0.template head<15>() = m.inner.initial(h.at_rest_with_com(0, 0, 1.0, 0, 1.8));
    const auto r = sim::simulate(m, x0, 0.0, tight(12));
    ASSERT_EQ(r.status, sim::Status::kReachedFinalTime);
    // From one lift-off to the next (the foot in the air: no ground spring energy).
    std::vector<LedgerLoop::State> liftoffs;
    for (const auto& e : r.events) {
      if (e.guard == HopperLoop::kLiftoff) liftoffs.push_back(e.after);
    }
    ASSERT_GE(liftoffs.size(), 8u);
    auto energy = [&](const LedgerLoop::State& s) {
      return h.energy(s.loop().plant(), m.inner.control(s.loop())[1]);
    };
    for (std::size_t k = 1; k < liftoffs.size(); ++k) {
      const auto &a = liftoffs[k - 1], &b = liftoffs[k];
      const double de = energy(b) - energy(a);
      const double w_hip = b.hip_work() - a.hip_work(), w_leg = b.leg_work() - a.leg_work();
      const double d = b.dissipated() - a.dissipated();
      EXPECT_GT(w_leg, 1.0) << k;  // J: the thrust and the touchdown preload inject energy
      EXPECT_GT(d, 1.0) << k;      // and the stop and the ground take it out
      EXPECT_NEAR(de, w_hip + w_leg - d, 1e-5 * energy(a)) << "hop " << k;
    }
  }
}

TEST(HopperLoop, SteadyApexRisesMonotonicallyWithTheThrust) {
  // Thesis 6.2: the thrust "is monotonically related to the hopping height".
  double previous = 0;
  for (const double thrust : {0.0, 0.01, 0.02, 0.03, 0.04, 0.05}) {
    RaibertGains g;
    g.thrust = thrust;
    const HopperLoop loop = raibert_loop(g);
    const auto r = drop(loop, 1.8, 60);
    const Gait gait = last_hop(loop.hopper(), r);
    EXPECT_GT(gait.apex, previous + 0.05) << "thrust " << thrust;
    previous = gait.apex;
  }
}

TEST(HopperLoop, SteadyGaitDoesNotDependOnTheDropHeight) {
  for (const RaibertForm form : {RaibertForm::kAutonomous, RaibertForm::kStateMachine}) {
    const HopperLoop loop = raibert_loop({}, form);
    const Gait ref = last_hop(loop.hopper(), drop(loop, 1.8, 80));
    // The figures README quotes for both forms.
    EXPECT_NEAR(ref.apex, 2.05, 0.005);
    EXPECT_NEAR(ref.speed, 0.28, 0.005);
    EXPECT_NEAR(ref.period, 1.15, 0.005);
    for (const double height : {1.5, 2.5}) {
      const Gait g = last_hop(loop.hopper(), drop(loop, height, 80));
      EXPECT_NEAR(g.apex, ref.apex, 1e-3) << height;
      EXPECT_NEAR(g.period, ref.period, 1e-3) << height;
      EXPECT_NEAR(g.speed, ref.speed, 1e-3) << height;
    }
  }
}

TEST(HopperLoop, StanceTimeIsTheLastStancesMeasuredDuration) {
  for (const RaibertForm form : {RaibertForm::kAutonomous, RaibertForm::kStateMachine}) {
    const HopperLoop loop = raibert_loop({}, form);
    const auto r = drop(loop, 1.8, 6);
    double touchdown = -1;
    int stances = 0;
    for (const auto& e : r.events) {
      if (e.guard == HopperLoop::kTouchdown) touchdown = e.t;
      if (e.guard == HopperLoop::kLiftoff && touchdown >= 0) {
        EXPECT_DOUBLE_EQ(e.after.stance_time(), e.t - touchdown);
        ++stances;
      }
    }
    EXPECT_GE(stances, 4);
    EXPECT_NE(r.x.stance_time(), loop.gains().stance_time);
  }
}

TEST(HopperLoop, AConstantStanceTimeIsAnOptionThatChangesTheGait) {
  RaibertGains constant;
  constant.constant_stance_time = true;
  const HopperLoop measured = raibert_loop(), held = raibert_loop(constant);
  const Gait a = last_hop(measured.hopper(), drop(measured, 1.8, 40));
  const Gait b = last_hop(held.hopper(), drop(held, 1.8, 40));
  // Held at 0.425 s, longer than the measured ~0.35 s: the foot lands further forward and
  // brakes the robot.
  EXPECT_LT(b.speed, a.speed - 0.1);
}

TEST(RaibertController, NeutralPhaseCommandsNothing) {
  // Thesis 6.2: τ_hip = 0 and F_leg = 0 "otherwise" (NEUTRAL; Tedrake's UNLOADING).
  Hopper::State x;
  x << 0.1, -0.01, 0.2, -0.3, 1.01, 0.4, -0.2, 1.0, 2.0, 0.5, 0.0;
  const RaibertGains g;
  EXPECT_EQ(raibert_control(g, HopperPhase::kNeutral, 0.4, x, 0.3), Hopper::Input::Zero());
  EXPECT_NE(raibert_control(g, HopperPhase::kThrust, 0.4, x, 0.3)[0], 0.0);
  EXPECT_EQ(raibert_control(g, HopperPhase::kThrust, 0.4, x, 0.3)[1], g.thrust);
  EXPECT_EQ(raibert_control(g, HopperPhase::kFlight, 0.4, x, 0.3)[1], g.retract);
  EXPECT_EQ(raibert_control(g, HopperPhase::kCompression, 0.4, x, 0.3)[1], 0.0);
}

}  // namespace
}  // namespace gaitlab::models
