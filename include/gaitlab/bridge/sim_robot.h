#pragma once
/// The simulated Toddler as a robot on the bridge: the MuJoCo environment (its noisy estimate,
/// its irregular control loop, D(t)) driven by a RemoteController, so that whatever answers over
/// LCM (`gaitlab bridge`, or another lab's learner) controls it as it would the physical robot.
/// When the learner asks for a trial at a section roll rate, the robot's own placing controller
/// (thesis 5.6, models/toddler/placing_controller.h) walks it there in simulated time, from
/// wherever it is, and hands it to the learner at that crossing: no teleport onto the section. A
/// fallen robot is first stood up at rest, as a person does for the real one, and that is
/// charged `placing.pickup_time` of robot time.
#include <functional>
#include <limits>

#include "gaitlab/bridge/remote_controller.h"
#include "gaitlab/models/toddler/placing_controller.h"

namespace gaitlab::bridge {

/// How the simulated robot runs.
struct SimRobotOptions {
  double initial_rate = 0.8;  // section θ̇_roll the first trial is placed at [rad/s]
  double max_time = std::numeric_limits<double>::infinity();  // simulated seconds in all, > 0
  int reset_timeout_ms = 10000;  // how long a fallen robot waits for a reset request, > 0
  double chunk = 0.1;            // [s] of simulation between looks for a reset request
  models::walker3d::PlacingParams placing;    // the placing controller (thesis 5.6)
  control::ReturnMapDetectorParams detector;  // its section crossings
};

/// What the session did on the robot's side.
struct SimRobotResult {
  double simulated = 0;      // [s], placing included
  double placing = 0;        // [s] of it under the placing controller
  int trials = 0;            // handed to the learner
  int falls = 0;             // under the learner's commands
  int placing_falls = 0;     // under the placing controller (each stood up and placed again)
  int placing_timeouts = 0;  // placings not handed over within 2 × placing.timeout (each
                             // stood up and placed again, after a look for the learner's word)
  int pickups = 0;           // a person stood the robot up (after a fall or a timeout)
  bool stopped_by_learner = false;
  /// Robot time: simulated time plus the pickups' (pickup_time each) [s].
  double robot_time(const SimRobotOptions& o) const {
    return simulated + pickups * o.placing.pickup_time;
  }
};

/// Runs the robot until the learner stops the session, `max_time` is simulated, a fallen robot
/// gets no reset in time, or `stop()` (if given) returns true. The robot starts standing, and
/// the first trial is placed at `initial_rate`.
SimRobotResult run_sim_robot(models::walker3d::Environment& env, RemoteController& remote,
                             const SimRobotOptions& options,
                             const std::function<bool()>& stop = {});

}  // namespace gaitlab::bridge
