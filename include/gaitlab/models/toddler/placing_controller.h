#pragma once
/// The placing controller of thesis 5.6: "a simple controller to place the robot in random
/// initial conditions on the return map", which the learner calls when the robot comes to a
/// halt, falls or has walked reset_period seconds. It runs on the robot, in simulated time, on
/// the same noisy estimate as the learner: from wherever the robot is (standing, walking), it
/// drives the roll rate at the section θ_roll = 0 (θ̇_roll > 0) to the learner's chosen rate and
/// hands the robot over at the first crossing within `tolerance` of it.
///
/// The law: 5.3.2's thrust with an amplitude a adapted from crossing to crossing. With
/// |θ| > roll_threshold the stance ankle is commanded |a| (u_ra for θ > 0, u_la for θ < 0):
/// for a > 0 while the robot rolls outward (θ̇ away from zero), which pumps roll energy in; for
/// a < 0 while it rolls back, which brakes (measured on the calibrated robot: 0.03 rad takes a
/// section rate of 1.2 rad/s to 0.2 in three steps; thrusting backwards on the way out does not
/// brake). At each crossing of rate r, with e = target − r, a PI law: the integral
/// I ← clamp(I + gain·e, ±max_thrust), then a ← clamp(I + proportional_gain·e, ±max_thrust).
/// The proportional part is what holds a rate where the open-loop energy balance is unstable
/// (fig5-3's rate map, near 1 rad/s): linearised, the crossing map r' = λr + b·a (b > 0) with
/// the integral alone (a = I, I' = I − gain·r) has determinant λ + gain·b, above 1 for every
/// gain when λ > 1; the proportional part lowers it to λ − b·proportional_gain + gain·b. From
/// standing (no crossing yet and |θ| below roll_threshold for kick_wait), 5.3.1's oscillator
/// (kick_amplitude at kick_frequency) rocks the robot until the roll first leaves the
/// threshold. Invariant: the commands stay within ±max(max_thrust, kick_amplitude).
#include <optional>

#include "gaitlab/models/toddler/actor_critic.h"
#include "gaitlab/models/toddler/environment.h"

namespace gaitlab::models::walker3d {

/// The placing controller's settings (the [placing] table of the learning experiments).
struct PlacingParams {
  double gain = 0.02;               // change of the integral per unit section-rate error [rad per
                                    // rad/s], > 0
  double proportional_gain = 0.05;  // a's part proportional to the last error [rad per rad/s],
                                    // >= 0 (README, "Placing": 0.1 falls on the way to 1.4)
  double max_thrust = 0.15;         // |a| limit [rad], in (0, 0.5]
  double start_thrust = 0.0;        // a when placing begins [rad], |.| <= max_thrust
  double roll_threshold = 0.03;     // thrust only beyond this roll [rad], in [0, 0.3]
  double tolerance = 0.1;           // placed: section rate within this of the target [rad/s], > 0
  double max_rate = 1.6;            // targets above are placed at this [rad/s], > 0 (measured: the
                                    // calibrated robot falls on the way to 1.9 from every start)
  double timeout = 20;              // after this, placed at the next crossing, anywhere [s], > 0
  double kick_amplitude = 0.08;  // the oscillator's ankle amplitude from standing [rad], [0, 0.5]
  double kick_frequency = 0.55;  // [Hz], > 0 (5.3.1's ω)
  double kick_wait = 0.5;        // standing this long starts the oscillator [s], >= 0
  double pickup_time = 10;       // robot time of a person standing a fallen robot up [s], >= 0
  /// Throws std::invalid_argument naming the field and its range.
  void validate() const;
};

/// The placing controller on the noisy estimate (roll, roll rate) at irregular control ticks.
class PlacingController {
 public:
  /// Validates p (see PlacingParams::validate); `detector` finds the crossings (the learner's).
  PlacingController(const PlacingParams& p, const control::ReturnMapDetectorParams& detector);

  /// Starts placing at time t [s] towards section roll rate min(target, max_rate) [rad/s].
  void begin(double t, double target);
  /// One tick: the ankle command to hold. When this tick completes a crossing within tolerance
  /// of the target (or any crossing after the timeout), placed() holds that crossing.
  AnkleCommand command(double t, double roll, double roll_rate);
  /// The crossing at which the robot was handed over (empty while placing).
  const std::optional<control::Crossing>& placed() const { return placed_; }
  /// The current thrust amplitude a [rad].
  double thrust() const { return thrust_; }

 private:
  PlacingParams p_;
  control::ReturnMapDetector detector_;
  double target_ = 0, start_ = 0, thrust_ = 0;
  double integral_ = 0;      // the integral part of a [rad], |.| <= max_thrust
  double last_outside_ = 0;  // last time |θ| was beyond roll_threshold [s]
  bool kicking_ = false;
  double kick_start_ = 0;
  std::optional<control::Crossing> placed_;
};

}  // namespace gaitlab::models::walker3d
