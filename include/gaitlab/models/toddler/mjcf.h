#pragma once
/// The MJCF generator of the 3D walkers: writes a self-contained MuJoCo model (feet as inline
/// convex meshes of the 4.5 surface) from a walker3d::Params. The ground is the plane z = 0 of
/// the ramp's frame and gravity is tilted by the slope (downhill along +x).
///
/// Names in the model (stable: controllers, tests and the learner look them up):
///  bodies  left_leg (root, free joint "root"), right_leg, left_foot/right_foot (Toddler),
///          left_arm/right_arm (if arm_mass > 0), computer (Toddler, if computer_mass > 0);
///  joints  root, hip (right leg relative to left, pitch), body_pitch (computer), left_arm,
///          right_arm (held to +hip and −hip by joint equalities: each arm swings with the
///          opposite leg), {left,right}_ankle_roll, {left,right}_ankle_pitch (Toddler);
///  actuators {left,right}_ankle_{roll,pitch}: PD position servos, set-point in rad;
///  geoms   floor, left_sole, right_sole (the only geoms that collide).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gaitlab/models/toddler/params.h"

namespace gaitlab::models::walker3d {

/// The MJCF text of the walker; validates `p` first (std::invalid_argument).
std::string make_mjcf(const Params& p);

/// The sole's vertices of one foot in the robot frame (upright, origin on the ground under the
/// hip's midpoint): a (cells_lateral+1)×(cells_fore_aft+1) grid on the 4.5 surface plus the
/// four corners of the flat back. `left` picks the foot at y > 0.
std::vector<Eigen::Vector3d> sole_vertices(const Params& p, bool left);

}  // namespace gaitlab::models::walker3d
