#pragma once
/// The thesis's measurement of the return map (4.5): the robot's raw sensors logged at 100 Hz,
/// low-pass filtered at 8 Hz with a 4th-order Butterworth filter, and the section
/// θ_roll = 0, θ̇_roll > 0 found in the filtered signals, whose states feed the fit
/// (analysis/fit_return_map.h) with one equilibrium estimated per trial.
///
/// The raw sensors are the true coordinates plus white noise and the leg's mechanical vibration
/// "at approximately 10 Hz", which the thesis found to be "the majority of the noise visible in
/// our unfiltered data". The thesis gives no amplitude: here each angle carries a sinusoid of
/// `vibration_rms` (default 3× the white noise's std, so that the vibration holds 90% of the
/// noise power), frequency uniform in vibration_frequency ± 0.5 Hz and a random phase per trial
/// and channel, and each rate carries its exact derivative.
#include <array>
#include <cstdint>
#include <vector>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/models/toddler/walker.h"
#include "gaitlab/util/random.h"

namespace gaitlab::models::walker3d {

/// The sensing and filtering settings (SI units). The white noise is the environment's
/// (EnvironmentOptions::angle_noise, rate_noise): the same sensors. validate() checks them.
struct SensorSpec {
  double sample_rate = 100;         // of the log [Hz] (4.5), > 2 cutoff
  double cutoff = 8;                // of the zero-phase 4th-order Butterworth [Hz] (4.5), > 0
  double vibration_frequency = 10;  // the leg's mode [Hz] (4.5), in (0.5, sample_rate/2)
  double vibration_rms = 0.006;     // in each angle [rad], >= 0 (3× EnvironmentOptions'
                                    // default angle_noise); its rate's is 2πf times it
  double arm_roll = 0.01;           // the filtered roll must go below −arm_roll between two
                                    // crossings (as the true-state detector) [rad], > 0

  /// Throws std::invalid_argument naming the first field out of range and its range.
  void validate() const;
};

/// The channels of the log: angles then rates, in this order.
enum SensorChannel {
  kYaw,
  kLeftPitch,
  kRightPitch,
  kRoll,
  kBodyPitch,
  kYawRate,
  kLeftPitchRate,
  kRightPitchRate,
  kRollRate,
  kBodyPitchRate,
  kSensorChannels
};

/// One trial's raw sensor log: samples at t_k = k / sample_rate.
class SensorLog {
 public:
  /// A log with white noise of std `angle_noise` [rad] and `rate_noise` [rad/s] on each angle
  /// and rate, whose noise and vibration come from Rng(seed, stream).
  SensorLog(const SensorSpec& spec, double angle_noise, double rate_noise, std::uint64_t seed,
            std::uint64_t stream);

  /// Offers the true coordinates after a physics step; a sample is taken when c.time is within
  /// half of `timestep` [s] of a sample time k / sample_rate not yet sampled.
  void observe(const Coordinates& c, double timestep);

  const std::vector<double>& times() const { return times_; }
  /// The raw samples of one channel.
  const std::vector<double>& channel(SensorChannel k) const { return raw_[k]; }
  const SensorSpec& spec() const { return spec_; }

  /// The section states of eq. 5.1's return map (Environment::section_state's order; 7 for the
  /// passive walker, 9 with `actuated`) at the crossings of the filtered signals, interpolated
  /// linearly between samples. Crossings within two filter time constants (2/cutoff) of
  /// either end of the log, where the filter's start-up shows, are left out.
  analysis::Trial section_states(bool actuated) const;

 private:
  SensorSpec spec_;
  double angle_noise_, rate_noise_;
  Rng rng_;
  std::array<double, kSensorChannels / 2> frequency_{}, phase_{};  // vibration per angle
  long last_sample_ = -1;                                          // k of the last sample
  std::vector<double> times_;
  std::array<std::vector<double>, kSensorChannels> raw_;
};

}  // namespace gaitlab::models::walker3d
