#pragma once
/// One recorded trajectory of the 3D walker: the thesis's 100 Hz sensor table (4.5), the MuJoCo
/// configurations at 25 frames/s for the viewer, and the section crossings.
#include <cstdint>
#include <vector>

#include "gaitlab/io/results.h"
#include "gaitlab/models/toddler/environment.h"

namespace gaitlab::models::walker3d {

/// A recorded run. `table` columns: t, roll, roll_rate, yaw, left_pitch, right_pitch,
/// body_pitch, left_ankle_roll, right_ankle_roll, forward (rad, rad/s, m); one row per 0.01 s.
struct Recording {
  io::CsvTable table{{"t", "roll", "roll_rate", "yaw", "left_pitch", "right_pitch", "body_pitch",
                      "left_ankle_roll", "right_ankle_roll", "forward"},
                     {}};
  std::vector<double> frame_times;          // [s], every 0.04 s
  std::vector<std::vector<double>> frames;  // qpos at frame_times
  bool fell = false;
  int footfalls = 0;
  std::vector<SectionCrossing> crossings;
};

/// Where a recorded trajectory starts and how long it runs ([trajectory] of fig4-10, fig5-2,
/// fig5-3).
struct RecordingSpec {
  double initial_roll = 0.15;    // [rad], in [0, 0.6]
  double initial_roll_rate = 0;  // [rad/s], in [-5, 5]
  double duration = 30;          // [s], > 0
};

/// Runs the walker from (roll, roll_rate) for `duration` s under `controller` (nullptr: the
/// servos at zero) in an environment of Rng(seed, stream), recording as above.
Recording record(const Params& p, const EnvironmentOptions& o, Controller* controller, double roll,
                 double roll_rate, double duration, std::uint64_t seed, std::uint64_t stream);

}  // namespace gaitlab::models::walker3d
