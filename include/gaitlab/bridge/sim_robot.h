#pragma once
/// The simulated Toddler as a robot on the bridge: the MuJoCo environment (its noisy estimate,
/// its irregular control loop, D(t)) driven by a RemoteController, so that whatever answers over
/// LCM (`gaitlab bridge`, or another lab's learner) controls it as it would the physical robot.
/// Resets onto the section are done when the learner asks for them, as a person does for the
/// real robot.
#include <functional>
#include <limits>

#include "gaitlab/bridge/remote_controller.h"

namespace gaitlab::bridge {

/// How the simulated robot runs.
struct SimRobotOptions {
  double initial_rate = 0.8;  // θ̇_roll of the first trial [rad/s]
  double max_time = std::numeric_limits<double>::infinity();  // simulated seconds in all, > 0
  int reset_timeout_ms = 10000;  // how long a fallen robot waits for a reset request, > 0
  double chunk = 0.1;            // [s] of simulation between looks for a reset request
};

/// What the session did on the robot's side.
struct SimRobotResult {
  double simulated = 0;  // [s]
  int trials = 1;
  int falls = 0;
  bool stopped_by_learner = false;
};

/// Runs the robot until the learner stops the session, `max_time` is simulated, a fallen robot
/// gets no reset in time, or `stop()` (if given) returns true.
SimRobotResult run_sim_robot(models::walker3d::Environment& env, RemoteController& remote,
                             const SimRobotOptions& options,
                             const std::function<bool()>& stop = {});

}  // namespace gaitlab::bridge
