#pragma once
/// The passive gait's measures that the thesis reports for Toddler (5.1: "walk passively at
/// 0.8 Hz, and take steps of approximately 6.5 cm when walking down a ramp of 0.03 radians";
/// 5.7: the section roll rate x_d ≈ 1.0 rad/s), measured on the noise-free simulated robot with
/// its servos at zero from a few starts.
#include <cstdint>
#include <span>
#include <vector>

#include "gaitlab/models/toddler/params.h"
#include "gaitlab/parallel/distributed_map.h"

namespace gaitlab::models::walker3d {

/// How the gait is measured: each start at rest from a roll in `initial_rolls` [rad], run for
/// `duration` [s], measured over its last `window` [s]. Invariant: 0 < window < duration.
struct PassiveGaitSpec {
  std::vector<double> initial_rolls{0.08, 0.12, 0.16};
  double duration = 20;  // [s]
  double window = 10;    // [s]
};

/// The gait's measures, averaged over the starts that kept walking to the end.
struct PassiveGait {
  int starts = 0;                // starts run
  int walked = 0;                // of them, still walking (>= 4 footfalls in the window, no fall)
  int fell = 0;                  // of them, fell
  double frequency = 0;          // roll cycles per second (return-map crossings) [Hz]
  double step_length = 0;        // forward distance per footfall [m]
  double section_roll_rate = 0;  // mean θ̇_roll at the crossings θ_roll = 0 rising: x_d [rad/s]
};

/// One start at rest from `initial_roll` [rad] (servos at zero, no noise or disturbance), run
/// and measured as `s` says (its initial_rolls unused); deterministic. starts = 1.
PassiveGait measure_passive_start(const Params& p, const PassiveGaitSpec& s, double initial_roll);

/// The gait of several starts (measure_passive_start each): starts, walked and fell summed,
/// the measures averaged over the starts that walked (0 when none did).
PassiveGait combine_passive_starts(std::span<const PassiveGait> runs);

/// One start's measures as a row of numbers, for gathering across ranks
/// (parallel/distributed_map.h), and back: passive_start_from_row(passive_start_to_row(g))
/// equals g for a start (starts = 1).
parallel::Row passive_start_to_row(const PassiveGait& g);
/// Throws std::invalid_argument on a row that passive_start_to_row did not write.
PassiveGait passive_start_from_row(std::span<const double> row);

/// Runs every start of `s` on `p`, each rank of `group` its share on `threads` threads, and
/// combines them (combine_passive_starts); deterministic, the same at any thread and rank count.
PassiveGait measure_passive_gait(
    const Params& p, const PassiveGaitSpec& s, int threads = 1,
    const parallel::AnyProcessGroup& group = parallel::SingleProcess{});

}  // namespace gaitlab::models::walker3d
