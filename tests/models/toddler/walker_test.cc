// The generated 3D walkers: the compiled model against its parameters (mass, left/right
// symmetry, feet on the 4.5 surface), the servos holding zero, the arm coupling, passive
// walking down the ramp, resets to a chosen roll, and determinism from a seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "gaitlab/models/curved_foot/foot_surface.h"
#include "gaitlab/models/toddler/environment.h"
#include "gaitlab/models/toddler/mjcf.h"
#include "gaitlab/mujoco/names.h"

namespace gaitlab::models::walker3d {
namespace {

double body_mass_total(const mjModel* m) {
  double total = 0;
  for (int b = 1; b < m->nbody; ++b) total += m->body_mass[b];
  return total;
}

TEST(Walker3dModel, TotalMassMatchesTheParametersAndToddlerIs2_9kg) {
  for (const Params& p : {toddler(), passive_walker()}) {
    Walker w(p);
    EXPECT_NEAR(body_mass_total(w.model().get()), p.total_mass(), 1e-9) << p.name;
  }
  EXPECT_NEAR(toddler().total_mass(), 2.9, 0.05);
  // About 44 cm tall: the frame's top above the ground.
  const Params t = toddler();
  EXPECT_NEAR(t.hip_height + t.leg_top_above_hip, 0.44, 0.01);
}

TEST(Walker3dModel, DegreesOfFreedomOfEq5_1) {
  Walker toddler_walker(toddler());
  const mjModel* m = toddler_walker.model().get();
  // Free root (6) + hip + body pitch + 4 ankles + 2 arms held by equalities = 14 dof, 9 of
  // them the DOF of eq. 5.1 once the position (3) and the arms (2) are discounted.
  EXPECT_EQ(m->nv, 14);
  EXPECT_EQ(m->nu, 4);
  EXPECT_EQ(m->neq, 2);
  Walker passive(passive_walker());
  EXPECT_EQ(passive.model()->nv, 6 + 1 + 2);
  EXPECT_EQ(passive.model()->nu, 0);
}

TEST(Walker3dModel, LeftAndRightAreMirrorImages) {
  Walker w(toddler());
  const mjModel* m = w.model().get();
  const mjData* d = w.data().get();  // reset(0): upright, all joints at zero
  for (const char* part : {"leg", "foot", "arm"}) {
    const int l = mujoco::require_id(m, mjOBJ_BODY, std::string("left_") + part);
    const int r = mujoco::require_id(m, mjOBJ_BODY, std::string("right_") + part);
    EXPECT_DOUBLE_EQ(m->body_mass[l], m->body_mass[r]) << part;
    EXPECT_NEAR(d->xipos[3 * l + 0], d->xipos[3 * r + 0], 1e-12) << part;
    EXPECT_NEAR(d->xipos[3 * l + 1], -d->xipos[3 * r + 1], 1e-12) << part;
    EXPECT_NEAR(d->xipos[3 * l + 2], d->xipos[3 * r + 2], 1e-12) << part;
  }
  const auto left = sole_vertices(toddler(), true), right = sole_vertices(toddler(), false);
  ASSERT_EQ(left.size(), right.size());
  for (std::size_t k = 0; k < left.size(); ++k) {
    EXPECT_EQ(left[k].x(), right[k].x());
    EXPECT_EQ(left[k].y(), -right[k].y());
    EXPECT_EQ(left[k].z(), right[k].z());
  }
}

TEST(Walker3dModel, CompiledFeetLieOnTheFootSurface) {
  const Params p = toddler();
  Walker w(p);
  const mjModel* m = w.model().get();
  mjData* d = w.data().get();
  FootSurface::Params sp;
  sp.frontal_radius = p.frontal_radius;
  sp.sagittal_radius = p.sagittal_radius;
  sp.half_width = p.foot_outer_lateral;
  sp.half_length = p.foot_half_length;
  sp.back_depth = 0.1;
  const FootSurface surface(sp);
  for (const char* side : {"left", "right"}) {
    const int g = mujoco::require_id(m, mjOBJ_GEOM, std::string(side) + "_sole");
    const int mesh = m->geom_dataid[g];
    const int n = m->mesh_vertnum[mesh];
    ASSERT_GT(n, 4 * (p.mesh_cells_lateral + p.mesh_cells_fore_aft));  // the hull keeps the sole
    double min_x = 1, max_x = -1, min_y = 1, max_y = -1;
    int on_sole = 0;
    for (int k = 0; k < n; ++k) {
      // MuJoCo recentres a mesh on its centroid: back to the world frame, upright at reset(0).
      const float* v = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + k);
      double local[3] = {v[0], v[1], v[2]}, world[3];
      mju_rotVecMat(world, local, d->geom_xmat + 9 * g);
      for (int i = 0; i < 3; ++i) world[i] += d->geom_xpos[3 * g + i];
      const double ground_z = world[2] - (d->qpos[2] - p.hip_height);
      min_x = std::min(min_x, world[0]);
      max_x = std::max(max_x, world[0]);
      min_y = std::min(min_y, std::abs(world[1]));
      max_y = std::max(max_y, std::abs(world[1]));
      if (std::abs(ground_z + surface.height(std::abs(world[1]), world[0])) < 1e-5) ++on_sole;
    }
    EXPECT_NEAR(min_x, -p.foot_half_length, 1e-5) << side;
    EXPECT_NEAR(max_x, p.foot_half_length, 1e-5) << side;
    EXPECT_NEAR(min_y, p.inner_edge_lateral(), 1e-5) << side;
    EXPECT_NEAR(max_y, p.foot_outer_lateral, 1e-5) << side;
    EXPECT_GE(on_sole, n - 4) << side;  // all but the flat back's corners
  }
}

TEST(Walker3dModel, InvalidParametersNameTheField) {
  Params p = toddler();
  p.frontal_radius = -1;
  try {
    make_mjcf(p);
    FAIL() << "a negative Rf was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("frontal_radius"), std::string::npos) << e.what();
  }
  p = toddler();
  p.timestep = 0.1;
  EXPECT_THROW(make_mjcf(p), std::invalid_argument);
}

TEST(Walker3dWalker, ResetPutsTheRequestedRollAndRate) {
  Walker w(toddler());
  w.reset(0.12, -0.4, 0.2);
  const Coordinates c = w.coordinates();
  EXPECT_NEAR(c.roll, 0.12, 1e-12);
  EXPECT_NEAR(c.roll_rate, -0.4, 1e-12);
  EXPECT_NEAR(c.yaw, 0.2, 1e-12);
  EXPECT_NEAR(c.left_pitch, 0, 1e-12);
}

TEST(Walker3dModel, ComHeightIsTheCompiledModels) {
  for (const Params& p : {toddler(), passive_walker()}) {
    Walker w(p);  // reset(0): upright, 2e-4 m above the ground
    const int root = mujoco::require_id(w.model().get(), mjOBJ_BODY, "left_leg");
    EXPECT_NEAR(w.data()->subtree_com[3 * root + 2] - 2e-4, p.com_height(), 1e-9) << p.name;
  }
}

// The lowest point of the named sole in the world [m].
double lowest_sole_point(const Walker& w, const char* sole) {
  const mjModel* m = w.model().get();
  const mjData* d = w.data().get();
  const int g = mujoco::require_id(m, mjOBJ_GEOM, sole);
  const int mesh = m->geom_dataid[g];
  double lowest = 1e9;
  for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) {
    const float* v = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + i);
    const double* r = d->geom_xmat + 9 * g;
    lowest = std::min(lowest, d->geom_xpos[3 * g + 2] + r[6] * v[0] + r[7] * v[1] + r[8] * v[2]);
  }
  return lowest;
}

TEST(Walker3dWalker, SetRampSlopeTiltsGravityAsTheCompiledModelDoes) {
  Params flat = toddler_on_flat_ground(), ramp = flat;
  ramp.ramp_slope = 0.02;
  Walker tilted(flat);
  const Walker compiled(ramp);
  tilted.set_ramp_slope(0.02);
  EXPECT_EQ(tilted.params().ramp_slope, 0.02);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(tilted.model()->opt.gravity[i], compiled.model()->opt.gravity[i], 1e-9) << i;
  }
  EXPECT_GT(tilted.model()->opt.gravity[0], 0);  // downhill along +x
  EXPECT_THROW(tilted.set_ramp_slope(0.3), std::invalid_argument);
}

TEST(Walker3dWalker, ResetBeyondTheOuterEdgePivotsOnTheEdge) {
  const Params p = passive_walker();
  Walker w(p);
  const double edge = p.outer_edge_roll();
  // Continuous through the edge's roll.
  w.reset(edge - 1e-9, 0.3);
  const double y0 = w.data()->qpos[1], z0 = w.data()->qpos[2], v0 = w.data()->qvel[1];
  w.reset(edge + 1e-9, 0.3);
  EXPECT_NEAR(w.data()->qpos[1], y0, 1e-8);
  EXPECT_NEAR(w.data()->qpos[2], z0, 1e-8);
  EXPECT_NEAR(w.data()->qvel[1], v0, 1e-8);
  // Beyond it the stance foot (the right, for a positive roll) stands on its outer edge, at the
  // reset's gap above the ground (the mesh's vertices sample the edge), not lifted off it.
  for (double roll : {edge + 0.05, edge + 0.2, -(edge + 0.1)}) {
    w.reset(roll, 0, 0.3);
    EXPECT_NEAR(w.coordinates().roll, roll, 1e-12);
    EXPECT_NEAR(lowest_sole_point(w, roll > 0 ? "right_sole" : "left_sole"), 2e-4, 2e-4) << roll;
  }
}

TEST(Walker3dWalker, ReleasedBeyondPsiItFallsOver) {
  // ψ (4.5): the centre of mass straight above the outer edge. The passive walker, released at
  // rest 0.04 rad inside ψ, rocks back; 0.04 rad beyond, it falls over sideways.
  const Params p = passive_walker();
  const double psi = p.tipping_roll();
  EXPECT_GT(psi, p.outer_edge_roll());  // it pivots on the edge before it tips
  for (double offset : {-0.04, 0.04}) {
    Walker w(p);
    w.reset(psi + offset, 0);
    double extreme = psi + offset;
    for (int k = 0; k < 600; ++k) {  // 0.6 s
      w.step();
      const double r = w.coordinates().roll;
      extreme = offset < 0 ? std::min(extreme, r) : std::max(extreme, r);
    }
    if (offset < 0) {
      EXPECT_LT(extreme, psi - 0.2) << "inside ψ it rolls back";
    } else {
      EXPECT_GT(extreme, psi + 0.3) << "beyond ψ it tips over";
    }
  }
}

// Walks Toddler (servos at zero) down 0.03 rad for `seconds`, recording the worst arm coupling
// error and ankle deviation from zero.
struct PassiveRun {
  bool walked = false;
  int footfalls = 0;
  double frequency = 0;                   // return-map crossings per second [Hz]
  double step_length = 0;                 // forward distance per footfall [m]
  double arm_error = 0, ankle_error = 0;  // [rad]
};

PassiveRun walk_passively(double seconds) {
  EnvironmentOptions o;
  o.angle_noise = 0;
  o.rate_noise = 0;
  Environment env(toddler(), o, 1);
  env.reset(0.1);
  const mjModel* m = env.walker().model().get();
  const mjData* d = env.walker().data().get();
  const auto hip = mujoco::joint(m, "hip"), la = mujoco::joint(m, "left_arm"),
             ra = mujoco::joint(m, "right_arm");
  PassiveRun r;
  r.walked = env.run(seconds, nullptr, [&](const Coordinates& c) {
    const double q = d->qpos[hip.qpos];
    r.arm_error =
        std::max({r.arm_error, std::abs(d->qpos[la.qpos] - q), std::abs(d->qpos[ra.qpos] + q)});
    for (double a : c.ankle) r.ankle_error = std::max(r.ankle_error, std::abs(a));
  });
  const auto& x = env.crossings();
  if (x.size() > 6) r.frequency = (x.size() - 5.0) / (x.back().at.time - x[4].at.time);
  r.footfalls = env.footfalls();
  r.step_length = env.coordinates().forward / std::max(1, r.footfalls);
  return r;
}

TEST(Walker3dPassive, WalksDownTheRampWithServosHoldingZero) {
  const PassiveRun r = walk_passively(20);
  ASSERT_TRUE(r.walked);
  EXPECT_GE(r.footfalls, 30);
  EXPECT_GT(r.frequency, 0.7);
  EXPECT_LT(r.frequency, 1.1);
  EXPECT_GT(r.step_length, 0.04);
  EXPECT_LT(r.step_length, 0.09);
  EXPECT_LT(r.arm_error, 2e-3);    // the joint equalities hold the arms to the opposite leg
  EXPECT_LT(r.ankle_error, 0.05);  // the servos hold zero under the stance load
}

// Fig. 4-10's walker walks on (4.5): down both of fig4-10's slopes, under its D(t), it still
// steps forward with clearance a minute after its release. A gait that slowly comes to a stand
// can give the thesis's slow eigenvalues over 20 s trials and still not be a limit cycle: feet
// that slip in yaw (3 mm of torsional friction) on stiffer soles (impedance 0.7) did, standing
// within 10 to 20 s (issue 13's closing note of 2026-12-24). The walker's own feet slip too
// (5 mm), and its heading wanders (4.5: it "will twist and turn whenever the point contact of
// the foot slips"): down 0.035 rad from seed 1 it has turned 0.36 rad by 50 s and covers 0.21 m
// in the next 10 s with 16 steps, where the other three cover 0.66 to 0.71 m with 18.
TEST(Walker3dPassive, TheLockedAnkleWalkerStillWalksAMinuteAfterItsRelease) {
  EnvironmentOptions o;
  o.disturbance_torque = 0.01;  // fig4-10's D(t) [N m]
  o.disturbance_interval = 0.1;
  for (const double slope : {0.027, 0.035}) {
    for (const std::uint64_t seed : {1, 3}) {
      Params p = passive_walker();
      p.ramp_slope = slope;
      Environment e(p, o, seed);
      e.reset(0.15);  // fig4-10's trajectory start [rad]
      ASSERT_TRUE(e.run(50, nullptr)) << "slope " << slope << ", seed " << seed;
      const double forward = e.coordinates().forward;
      const int steps = e.clear_steps();
      ASSERT_TRUE(e.run(10, nullptr)) << "slope " << slope << ", seed " << seed;
      EXPECT_GT(e.coordinates().forward - forward, 0.15) << "slope " << slope << ", seed " << seed;
      EXPECT_GE(e.clear_steps() - steps, 12) << "slope " << slope << ", seed " << seed;
    }
  }
}

TEST(Walker3dEnvironment, DeterministicFromTheSeed) {
  EnvironmentOptions o;
  o.disturbance_torque = 0.02;
  const auto final_state = [&](std::uint64_t seed) {
    Environment env(toddler(), o, seed);
    env.reset(0.1);
    env.run(3, nullptr);
    return env.coordinates();
  };
  const Coordinates a = final_state(5), b = final_state(5), c = final_state(6);
  EXPECT_EQ(a.roll, b.roll);
  EXPECT_EQ(a.forward, b.forward);
  EXPECT_EQ(a.yaw, b.yaw);
  EXPECT_NE(a.roll, c.roll);
}

TEST(Walker3dEnvironment, FallDetectionStopsTheRun) {
  EnvironmentOptions o;
  Environment env(toddler(), o, 1);
  env.reset(0.65, 3.0);  // thrown far past the outer edge of the foot
  EXPECT_FALSE(env.run(5, nullptr));
  EXPECT_TRUE(env.fallen());
  EXPECT_LT(env.coordinates().time, 5);
}

// A feedback law on the estimate, the same whether it runs inside run() or outside the loop.
AnkleCommand rocking_feedback(const Estimate& x) {
  return {.left_roll = -0.1 * x.roll_rate, .right_roll = 0.1 * x.roll_rate};
}

struct RockingController : Controller {
  AnkleCommand command(const Estimate& x, double /*t*/) override { return rocking_feedback(x); }
};

TEST(Walker3dEnvironment, ControlStepIsTheLoopOfRunWithTheCommandGivenFromOutside) {
  EnvironmentOptions o;
  o.disturbance_torque = 0.02;
  Environment inside(toddler(), o, 7), outside(toddler(), o, 7);
  inside.reset(0.1);
  outside.reset(0.1);
  RockingController controller;
  inside.run(2, &controller);
  Estimate x = outside.estimate();
  while (outside.coordinates().time < 2 - 1e-9 && !outside.fallen()) {
    x = outside.control_step(rocking_feedback(x));
  }
  // The last tick may end a few physics steps past 2 s: run the inside copy to the same time.
  inside.run(outside.coordinates().time - inside.coordinates().time, &controller);
  EXPECT_EQ(inside.coordinates().time, outside.coordinates().time);
  EXPECT_EQ(inside.coordinates().roll, outside.coordinates().roll);
  EXPECT_EQ(inside.coordinates().yaw, outside.coordinates().yaw);
  EXPECT_EQ(inside.crossings().size(), outside.crossings().size());
}

TEST(Walker3dEnvironment, ReseedRepeatsAnEpisode) {
  EnvironmentOptions o;
  Environment env(toddler(), o, 1);
  const auto episode = [&] {
    env.reseed(42);
    env.reset(0.1);
    Estimate x = env.estimate();
    for (int k = 0; k < 50; ++k) x = env.control_step({});
    return x.roll_rate;
  };
  const double first = episode();
  EXPECT_EQ(first, episode());
}

}  // namespace
}  // namespace gaitlab::models::walker3d
