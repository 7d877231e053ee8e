#pragma once
/// toddler-sensitivity (issue 13, beyond the thesis): which physical property makes walking hard
/// to learn. Each calibrated loss and servo parameter of Toddler (servo damping and stiffness,
/// rolling friction, hip damping, sole softness) is scaled by each factor in turn, the others
/// kept at the calibrated robot's, and the robot learns from a blank slate over several seeds as
/// in fig5-4 (toddler_learning_time.h); the learning time is robot time to the level-off of the
/// learning curve. x_d stays the calibrated robot's, so every variant learns the same task.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// toddler-sensitivity: reads the learning session's tables (models/toddler/config.h,
/// read_learning), [run]'s level-off keys (read_level_off) and [sensitivity] (factors, and one
/// boolean per parameter: servo_kd, servo_kp, rolling_friction, hip_damping,
/// sole_time_constant). Writes sensitivity.csv (a row per variant), and per parameter the
/// elasticity d log(time) / d log(parameter) between the smallest and largest factor.
void run_toddler_sensitivity(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
