// The losses of the 3D walkers (params.h, "Dissipation"; the servos' damping). Each one, added
// to the same walking state, takes more mechanical energy out of the next 0.6 s of the gait: an
// energy audit over short windows, starting from states of Toddler's passive gait down
// 0.03 rad. (Over a whole run the gait can switch between coexisting limit cycles, so the
// steady gait's amplitude is not a reliable measure of one loss.) Not here, because the
// direction is not a loss's: a higher torsional friction *lowers* the loss (a grippier sole
// spins less), and softer soles change where impacts dissipate, not how much, in MuJoCo's
// critically damped soft contacts. And the hobby servo with its non-idealities at zero is the
// ideal PD servo in the robot too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "gaitlab/models/toddler/walker.h"
#include "gaitlab/mujoco/state.h"

namespace gaitlab::models::walker3d {
namespace {

// Kinetic plus gravitational potential energy of the walker's current state [J].
double mechanical_energy(Walker& w) {
  const mjModel* m = w.model().get();
  mjData* d = w.data().get();
  mj_forward(m, d);
  std::vector<double> mv(static_cast<std::size_t>(m->nv));
  mj_mulM(m, d, mv.data(), d->qvel);
  double e = 0;
  for (int i = 0; i < m->nv; ++i) e += 0.5 * d->qvel[i] * mv[i];
  for (int b = 1; b < m->nbody; ++b) {
    for (int i = 0; i < 3; ++i) e -= m->body_mass[b] * m->opt.gravity[i] * d->xipos[3 * b + i];
  }
  return e;
}

void walk(Walker& w, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / w.params().timestep));
  for (int k = 0; k < steps; ++k) {
    w.command({});
    w.step();
  }
}

// States of `p`'s gait from roll 0.1 rad at rest, servos at zero, at 8, 10, 12 and 14 s.
std::vector<mujoco::State> gait_states(const Params& p) {
  Walker w(p);
  w.reset(0.1, 0);
  std::vector<mujoco::State> states;
  walk(w, 8);
  for (int k = 0; k < 4; ++k) {
    states.push_back(mujoco::State::save(w.model().get(), w.data().get()));
    walk(w, 2);
  }
  return states;
}

// Toddler with none of the losses the calibration fits (params.h "fit"): condim 4 contacts, no
// hip damping, the servo's datasheet damping (0.4, the hobby servo's stall/no-load), so that each
// loss below is measured against none of itself.
Params without_fitted_losses() {
  Params p = toddler();
  p.contact_condim = 4;
  p.rolling_friction = 0;
  p.hip_damping = 0;
  p.servo_kd = 0.4;
  return p;
}

// The energy the walker `p` loses in 0.6 s from `state` [J].
double energy_lost(const Params& p, const mujoco::State& state) {
  Walker w(p);
  state.restore(w.model().get(), w.data().get());
  const double before = mechanical_energy(w);
  walk(w, 0.6);
  return before - mechanical_energy(w);
}

struct Loss {
  const char* name;
  void (*apply)(Params&);
};

void expect_each_takes_more_energy(const Params& base, const std::vector<Loss>& losses) {
  const std::vector<mujoco::State> states = gait_states(base);
  std::vector<double> reference;
  for (const auto& s : states) reference.push_back(energy_lost(base, s));
  for (const Loss& loss : losses) {
    Params p = base;
    loss.apply(p);
    double sum = 0, reference_sum = 0;
    for (std::size_t k = 0; k < states.size(); ++k) {
      const double lost = energy_lost(p, states[k]);
      EXPECT_GT(lost, reference[k]) << loss.name << ", window " << k;
      sum += lost;
      reference_sum += reference[k];
    }
    std::cout << loss.name << ": " << sum << " J lost over the windows, " << reference_sum
              << " J without\n";
    EXPECT_GT(sum, 1.03 * reference_sum) << loss.name;
  }
}

TEST(Walker3dLosses, EachLossTakesMoreEnergyOutOfTheGait) {
  // On the design robot (toddler_design(): the calibrated computer's small swing about its
  // pivot leaves that pivot's losses below what an audit of 0.6 s resolves). Measured, the four
  // windows' sum: 0.265 J without; hip damping 0.05 → 0.343, hip friction 0.01 → 0.278, arm damping
  // 0.01 → 0.302, pivot damping 0.05 → 0.309, pivot friction 0.01 → 0.291, servo kd 0.6 (from 0.4)
  // → 0.2775, rolling friction 3e-3 (condim 6) → 0.322.
  expect_each_takes_more_energy(
      toddler_design(),
      {{"hip damping", [](Params& p) { p.hip_damping = 0.05; }},
       {"hip friction", [](Params& p) { p.hip_friction = 0.01; }},
       {"arm damping", [](Params& p) { p.arm_damping = 0.01; }},
       {"computer pivot damping", [](Params& p) { p.computer_pivot_damping = 0.05; }},
       {"computer pivot friction", [](Params& p) { p.computer_pivot_friction = 0.01; }},
       {"servo damping", [](Params& p) { p.servo_kd = 0.6; }},
       {"rolling friction (condim 6)", [](Params& p) {
          p.contact_condim = 6;
          p.rolling_friction = 3e-3;
        }}});
}

TEST(Walker3dLosses, TheHobbyServosBackEmfIsALoss) {
  // The hobby servo's damping is its back-EMF, stall_torque/no_load_speed: a slower motor.
  Params hobby = without_fitted_losses();
  hobby.servo_model = ServoModel::hobby;
  expect_each_takes_more_energy(
      hobby, {{"slower servo motor", [](Params& p) { p.hobby_servo.no_load_speed = 3; }}});
}

TEST(Walker3dLosses, IncompleteContactsCarryNoRollingFriction) {
  // Rolling friction acts through condim 6 contacts only: with condim 4 its value is inert (the
  // issue's finding on the old model), bit for bit.
  Params a = without_fitted_losses(), b = a;
  b.rolling_friction = 5e-3;
  const mujoco::State s = gait_states(a)[0];
  EXPECT_EQ(energy_lost(a, s), energy_lost(b, s));
  b.contact_condim = 6;
  EXPECT_NE(energy_lost(a, s), energy_lost(b, s));
}

TEST(Walker3dLosses, TheIdealHobbyServoIsThePdServoInTheRobot) {
  Params pd = toddler();
  Params hobby = pd;
  hobby.servo_model = ServoModel::hobby;
  hobby.hobby_servo.frame_period = 0;
  hobby.hobby_servo.latency = 0;
  hobby.hobby_servo.deadband = 0;
  hobby.hobby_servo.backlash = 0;
  hobby.hobby_servo.stall_torque = pd.servo_torque_limit;
  hobby.hobby_servo.proportional_band = pd.servo_torque_limit / pd.servo_kp;
  hobby.hobby_servo.no_load_speed = pd.servo_torque_limit / pd.servo_kd;
  Walker a(pd), b(hobby);
  a.reset(0.1, 0);
  b.reset(0.1, 0);
  double largest = 0;
  for (int k = 0; k < 2000; ++k) {  // 2 s: the two differ by rounding, which the gait amplifies
    const AnkleCommand u{0.02 * std::sin(k * 0.003), -0.02 * std::sin(k * 0.003), 0, 0};
    a.command(u);
    b.command(u);
    a.step();
    b.step();
    const Coordinates x = a.coordinates(), y = b.coordinates();
    largest = std::max({largest, std::abs(x.roll - y.roll), std::abs(x.ankle[0] - y.ankle[0])});
  }
  EXPECT_LT(largest, 1e-6);
}

}  // namespace
}  // namespace gaitlab::models::walker3d
