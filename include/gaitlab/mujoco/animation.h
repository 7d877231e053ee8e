#pragma once
/// A generic converter from a MuJoCo model and recorded qpos frames to io::Animation (the
/// scene the viewer plays): one animation body per MuJoCo body that has drawable geoms (box,
/// sphere, capsule, cylinder, mesh with its vertices and faces; planes are the ground and are
/// left out), posed from xpos/xquat after mj_kinematics at every frame.
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "gaitlab/io/animation.h"

namespace gaitlab::mujoco {

/// Builds the animation. `frames[k]` is a full qpos (m->nq values) at `times[k]` [s]
/// (strictly increasing). The simulation runs in the ramp's frame (gravity tilted by
/// `ramp_slope` [rad], downhill along +x); poses are rotated into the animation's world frame,
/// where the ground is tilted instead. `d` is scratch (its state is overwritten). Throws
/// std::invalid_argument on mis-sized frames.
io::Animation make_animation(const mjModel* m, mjData* d, const std::vector<double>& times,
                             const std::vector<std::vector<double>>& frames,
                             const std::string& title, double ramp_slope);

}  // namespace gaitlab::mujoco
