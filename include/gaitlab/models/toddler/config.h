#pragma once
/// Toddler's config readers: each fills its struct from a table of an experiment file over the
/// struct's own defaults (or a given base), and throws io::ConfigError naming the key and its
/// range for a bad value. Used by fig4-10, fig5-2, fig5-3, fig5-4, table5-7 and
/// toddler-adaptation.
#include "gaitlab/io/config.h"
#include "gaitlab/models/toddler/controllers.h"
#include "gaitlab/models/toddler/environment.h"
#include "gaitlab/models/toddler/learning_session.h"
#include "gaitlab/models/toddler/recording.h"
#include "gaitlab/models/toddler/stability_trials.h"

namespace gaitlab::models::walker3d {

/// The [walker] keys over `base`: ramp_slope, frontal_radius, sagittal_radius, sole_friction,
/// timestep; the masses and geometry that toddler-calibrate fits (foot_outer_lateral,
/// leg_mass, computer_mass, leg_com_below_hip, computer_com_below_hip, leg_inertia_roll,
/// leg_inertia_pitch, leg_inertia_yaw); the losses (torsional_friction, contact_condim,
/// rolling_friction, sole_time_constant, sole_damping_ratio, sole_impedance, hip_damping,
/// hip_friction, computer_pivot_damping, computer_pivot_friction, arm_damping); the servos
/// (servo_model = "pd" | "hobby"; the PD's servo_kp, servo_kd, servo_torque_limit; the hobby
/// servo's servo_frame_period, servo_latency, servo_deadband, servo_backlash,
/// servo_proportional_band, servo_no_load_speed, servo_stall_torque). The model's own validation
/// becomes a ConfigError.
Params read_walker(io::Config& table, Params base);

/// The [environment] keys: sensor noise, D(t) and the irregular control loop (control_interval
/// >= the physics `timestep`).
EnvironmentOptions read_environment(io::Config& table, double timestep);

/// The [trajectory] keys (initial_roll, initial_roll_rate, duration) over `base`.
RecordingSpec read_recording(io::Config& table, RecordingSpec base);

/// The trial keys of the experimental stability analysis over `base`: trials, roll_min,
/// roll_max, roll_rate_max, duration, skip, resamples, and the sensor log's sample_rate,
/// filter_cutoff, vibration_frequency and vibration_rms.
TrialSpec read_trials(io::Config& table, TrialSpec base);

/// The [basin] keys (roll_max, points, duration, boundary_tolerance, boundary_repeats) over
/// DomainOfAttractionSpec's defaults.
DomainOfAttractionSpec read_domain_of_attraction(io::Config& table);

/// 5.3.1's oscillator (alpha, omega).
control::FeedForwardController::Params read_feed_forward(io::Config& table);

/// 5.3.2's state machine (alpha, theta1, omega1).
control::FeedbackController::Params read_feedback(io::Config& table);

/// A learning session's tables [robot], [learner], [exploration], [loop], [run] and [sagittal]
/// of `config` over LearningParams' defaults; validates the learner.
LearningParams read_learning(io::Config& config);

}  // namespace gaitlab::models::walker3d
