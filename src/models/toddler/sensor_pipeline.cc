#include "gaitlab/models/toddler/sensor_pipeline.h"

#include <cmath>
#include <numbers>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/models/toddler/environment.h"
#include "gaitlab/util/butterworth.h"

namespace gaitlab::models::walker3d {

void SensorSpec::validate() const {
  constexpr const char* kModel = "sensor";
  require_finite_parameter(cutoff > 0, kModel, "filter_cutoff", cutoff, "(0, inf) Hz");
  require_finite_parameter(sample_rate > 2 * cutoff, kModel, "sample_rate", sample_rate,
                           "(2 filter_cutoff, inf) Hz");
  require_finite_parameter(vibration_frequency > 0.5 && vibration_frequency < sample_rate / 2,
                           kModel, "vibration_frequency", vibration_frequency,
                           "(0.5, sample_rate/2) Hz");
  require_finite_parameter(vibration_rms >= 0, kModel, "vibration_rms", vibration_rms,
                           "[0, inf) rad");
  require_finite_parameter(arm_roll > 0, kModel, "arm_roll", arm_roll, "(0, inf) rad");
}

SensorLog::SensorLog(const SensorSpec& spec, double angle_noise, double rate_noise,
                     std::uint64_t seed, std::uint64_t stream)
    : spec_(spec), angle_noise_(angle_noise), rate_noise_(rate_noise), rng_(seed, stream) {
  spec_.validate();
  require_finite_parameter(angle_noise >= 0, "sensor", "angle_noise", angle_noise, "[0, inf) rad");
  require_finite_parameter(rate_noise >= 0, "sensor", "rate_noise", rate_noise, "[0, inf) rad/s");
  for (std::size_t k = 0; k < frequency_.size(); ++k) {
    frequency_[k] = spec_.vibration_frequency + rng_.uniform(-0.5, 0.5);
    phase_[k] = rng_.uniform(0, 2 * std::numbers::pi);
  }
}

void SensorLog::observe(const Coordinates& c, double timestep) {
  // The sample times are k / sample_rate; a physics step within half a step of one samples it.
  const long k = std::lround(c.time * spec_.sample_rate);
  const double at = static_cast<double>(k) / spec_.sample_rate;
  if (std::abs(c.time - at) > 0.5 * timestep || (!times_.empty() && k <= last_sample_)) return;
  last_sample_ = k;
  times_.push_back(at);
  const std::array<double, kSensorChannels> truth{
      c.yaw,      c.left_pitch,      c.right_pitch,      c.roll,      c.body_pitch,
      c.yaw_rate, c.left_pitch_rate, c.right_pitch_rate, c.roll_rate, c.body_pitch_rate};
  constexpr std::size_t angles = kSensorChannels / 2;
  const double amplitude = std::sqrt(2.0) * spec_.vibration_rms;
  for (std::size_t k = 0; k < angles; ++k) {
    const double w = 2 * std::numbers::pi * frequency_[k];
    const double arg = w * c.time + phase_[k];
    raw_[k].push_back(truth[k] + amplitude * std::sin(arg) + rng_.normal(0, angle_noise_));
    raw_[k + angles].push_back(truth[k + angles] + amplitude * w * std::cos(arg) +
                               rng_.normal(0, rate_noise_));
  }
}

analysis::Trial SensorLog::section_states(bool actuated) const {
  analysis::Trial out;
  if (times_.size() < 3) return out;
  std::array<std::vector<double>, kSensorChannels> f;
  for (int k = 0; k < kSensorChannels; ++k) {
    f[k] = butterworth_filtfilt(raw_[k], spec_.cutoff, spec_.sample_rate);
  }
  const double margin = 2 / spec_.cutoff, first = times_.front() + margin,
               last = times_.back() - margin;
  bool armed = false;
  for (std::size_t i = 1; i < times_.size(); ++i) {
    const double r0 = f[kRoll][i - 1], r1 = f[kRoll][i];
    if (r1 < -spec_.arm_roll) armed = true;
    if (!(armed && r0 <= 0 && r1 > 0)) continue;
    const double s = -r0 / (r1 - r0);
    const auto at = [&](int k) { return f[k][i - 1] + s * (f[k][i] - f[k][i - 1]); };
    if (at(kRollRate) <= 0) continue;
    armed = false;
    const double t = times_[i - 1] + s * (times_[i] - times_[i - 1]);
    if (t < first || t > last) continue;
    Coordinates c;
    c.time = t;
    c.yaw = at(kYaw);
    c.left_pitch = at(kLeftPitch);
    c.right_pitch = at(kRightPitch);
    c.body_pitch = at(kBodyPitch);
    c.yaw_rate = at(kYawRate);
    c.left_pitch_rate = at(kLeftPitchRate);
    c.right_pitch_rate = at(kRightPitchRate);
    c.roll_rate = at(kRollRate);
    c.body_pitch_rate = at(kBodyPitchRate);
    out.push_back(Environment::section_state(c, actuated));
  }
  return out;
}

}  // namespace gaitlab::models::walker3d
