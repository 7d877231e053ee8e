// The planar hopper built in MuJoCo 2.2.2 (the peer of bench/hopper_bench.cc): an MJCF with
// slide x, slide z and hinge θ joints at the foot, and a slide r (leg length) and hinge
// ψ = φ − θ at the hip; no geoms, so MuJoCo's own contact is off. The ground spring–damper, the
// leg spring and the stop at the actuated set-point, and Raibert's autonomous controller (T_s
// measured from the touchdown and lift-off seen at the callbacks) are the very functions of
// models::Hopper and models::raibert_control, applied as passive forces in mjcb_passive, which
// MuJoCo evaluates at every RK4 stage: the same physics, integrated by MuJoCo's fixed-step RK4.
#pragma once

#include "gaitlab/models/hopper/task.h"

namespace gaitlab::bench {

/// Outcome of one MuJoCo rollout.
struct MujocoHopperRollout {
  double duration = 0;  // [s]
  bool fell = false;
  long steps = 0;
};

/// A MuJoCo model of task's hopper at fixed step dt [s]. Not thread-safe (MuJoCo's callbacks
/// are global): one instance at a time.
class MujocoHopper {
 public:
  MujocoHopper(const experiments::HopperTask& task, double dt);
  ~MujocoHopper();
  MujocoHopper(const MujocoHopper&) = delete;
  MujocoHopper& operator=(const MujocoHopper&) = delete;

  /// One rollout of the plain Raibert controller (autonomous form) from `ic` until a fall or
  /// the task's horizon.
  MujocoHopperRollout rollout(const experiments::HopperInitialCondition& ic);

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace gaitlab::bench
