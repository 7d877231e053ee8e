#pragma once
/// Raibert's three-part hopping controller (thesis 6.2; Raibert 1986): foot placement for
/// forward speed in flight, a body-attitude servo in stance, and a fixed thrust for height.
///
/// Two forms, both measuring T_s, "the duration of the last stance phase" (6.2), as the time
/// from the last touchdown to the last lift-off (controller state, carried by the closed loop):
///  - the autonomous feedback law u = π_raibert(x) of 6.2 (Buehler & Koditschek 1988), whose
///    phase is a function of the state: FLIGHT when z_ft > 0, COMPRESSION when the foot is down
///    and ṙ < 0, THRUST when the foot is down, ṙ >= 0 and r < r_s0, NEUTRAL otherwise;
///  - the original state machine, with an internal phase that only advances FLIGHT →
///    COMPRESSION (touchdown) → THRUST (ṙ rises through 0) → NEUTRAL (r reaches r_s0) →
///    FLIGHT (lift-off).
/// `constant_stance_time` holds T_s at `stance_time` instead: a deviation from the thesis, kept
/// because Tedrake's own StateMachineControl.m does it (T_s = .425, "todo: handle T_s").
///
/// The law, in this repo's signs (τ acts on the leg in +θ, its reaction on the body in −φ; δ is
/// the leg spring's set-point offset, Hopper's u[1]):
///   FLIGHT:      θ_d = −asin( (ẋ T_s / 2 + k_x (ẋ − ẋ_d)) / r ),
///                τ = −k_fp (θ − θ_d) − b_fp θ̇,              δ = retract
///   COMPRESSION: τ = k_att (φ − φ_d) + b_att φ̇,  φ_d = attitude_leg_fraction · θ,  δ = 0
///   THRUST:      τ as in COMPRESSION,                        δ = thrust
///   NEUTRAL:     τ = 0,                                       δ = 0
/// with ẋ the body COM's forward speed. Against the printed 6.2: the thesis's τ_hip is the
/// torque on the body (ours negated); its foot-placement term k_x(x − x_d) must be
/// k_x(ẋ − ẋ_d) (x_d is called the desired forward *velocity*, and Raibert's foot placement is
/// x_f = ẋT_s/2 + k_ẋ(ẋ − ẋ_d)); its attitude target θ/2 is kept as attitude_leg_fraction
/// (0.5 as printed; 0 is Raibert's upright servo). Its F_leg values v_retract and v_thrust are
/// positions of the leg spring's actuator, as on Raibert's robot and in Tedrake's HopperPlant.m
/// (u(1), "position of leg spring actuator"): the set-point moves the spring's rest point and
/// the leg stop with it (see hopper.h), so a retracted leg is held against the stop in flight.
#include <algorithm>
#include <cmath>

#include "gaitlab/models/hopper/hopper.h"
#include "gaitlab/models/require_parameter.h"

namespace gaitlab::models {

/// Gains and set-points of Raibert's controller (Tedrake's reimplementation). validate().
struct RaibertGains {
  double k_fp = 153;                   // foot-placement stiffness [N m/rad], >= 0
  double b_fp = 14;                    // foot-placement damping [N m s/rad], >= 0
  double k_att = 153;                  // attitude stiffness [N m/rad], >= 0
  double b_att = 14;                   // attitude damping [N m s/rad], >= 0
  double k_x = 0.01;                   // speed-error gain of the foot placement [s], >= 0
  double thrust = 0.035;               // leg set-point offset δ in THRUST [m], [-0.5, 0.5]
  double retract = -0.1;               // leg set-point offset δ in FLIGHT [m], [-0.5, 0.5]
  double stance_time = 0.425;          // T_s [s] before the first stance is measured, > 0
  bool constant_stance_time = false;   // hold T_s at stance_time (a deviation; see above)
  double desired_speed = 0.5;          // ẋ_d [m/s]
  double attitude_leg_fraction = 0.5;  // φ_d = fraction · θ in stance, [0, 1]

  /// Throws std::invalid_argument naming the first gain out of its range.
  void validate() const {
    constexpr std::string_view kName = "Raibert controller";
    require_finite_parameter(k_fp >= 0, kName, "k_fp", k_fp, "[0, inf)");
    require_finite_parameter(b_fp >= 0, kName, "b_fp", b_fp, "[0, inf)");
    require_finite_parameter(k_att >= 0, kName, "k_att", k_att, "[0, inf)");
    require_finite_parameter(b_att >= 0, kName, "b_att", b_att, "[0, inf)");
    require_finite_parameter(k_x >= 0, kName, "k_x", k_x, "[0, inf)");
    require_finite_parameter(std::abs(thrust) <= 0.5, kName, "thrust", thrust, "[-0.5, 0.5]");
    require_finite_parameter(std::abs(retract) <= 0.5, kName, "retract", retract, "[-0.5, 0.5]");
    require_finite_parameter(stance_time > 0, kName, "stance_time", stance_time, "(0, inf)");
    require_finite_parameter(std::abs(desired_speed) <= 100, kName, "desired_speed", desired_speed,
                             "[-100, 100]");
    require_finite_parameter(attitude_leg_fraction >= 0 && attitude_leg_fraction <= 1, kName,
                             "attitude_leg_fraction", attitude_leg_fraction, "[0, 1]");
  }
};

/// Phases of the hopping cycle (6.2). Values are stored in a state component: keep them small
/// integers.
enum class HopperPhase { kFlight = 0, kCompression = 1, kThrust = 2, kNeutral = 3 };

/// Which form of the controller runs.
enum class RaibertForm {
  kAutonomous,    // phase from the state, constant T_s (thesis 6.2)
  kStateMachine,  // internal phase and measured T_s (Raibert's robot)
};

/// The autonomous phase of state x (thesis 6.2's FLIGHT / COMPRESSION / THRUST, and NEUTRAL
/// for the "otherwise" case: foot down, leg at or beyond full extension, not compressing).
inline HopperPhase autonomous_phase(const HopperParameters& p, const Hopper::State& x) {
  if (x.foot_z() > 0) return HopperPhase::kFlight;
  if (x.leg_length_rate() < 0) return HopperPhase::kCompression;
  if (x.leg_length() < p.leg_rest_length) return HopperPhase::kThrust;
  return HopperPhase::kNeutral;
}

/// Raibert's leg command in `phase`: the set-point offset δ [m] (retract in FLIGHT, thrust in
/// THRUST, 0 otherwise). It depends on the phase alone, so the stop moves only where the phase
/// switches.
inline double raibert_leg_offset(const RaibertGains& k, HopperPhase phase) {
  if (phase == HopperPhase::kFlight) return k.retract;
  return phase == HopperPhase::kThrust ? k.thrust : 0.0;
}

/// Raibert's control law in phase `phase` with stance duration `stance_time` [s]; `speed` is
/// the body COM's forward speed ẋ [m/s] (hopper.body_velocity(x).x()). Returns (τ [N m],
/// δ [m], 0): Raibert's leg commands are set-points only.
inline Hopper::Input raibert_control(const RaibertGains& k, HopperPhase phase, double stance_time,
                                     const Hopper::State& x, double speed) {
  Hopper::Input u = Hopper::Input::Zero();
  switch (phase) {
    case HopperPhase::kFlight: {
      const double reach =
          (speed * stance_time / 2 + k.k_x * (speed - k.desired_speed)) / x.leg_length();
      const double theta_d = -std::asin(std::clamp(reach, -1.0, 1.0));
      u[0] = -k.k_fp * (x.leg_angle() - theta_d) - k.b_fp * x.leg_angle_rate();
      break;
    }
    case HopperPhase::kCompression:
    case HopperPhase::kThrust: {
      const double phi_d = k.attitude_leg_fraction * x.leg_angle();
      u[0] = k.k_att * (x.body_angle() - phi_d) + k.b_att * x.body_angle_rate();
      break;
    }
    case HopperPhase::kNeutral:
      break;
  }
  u[1] = raibert_leg_offset(k, phase);
  return u;
}
/// As above, computing ẋ from x.
inline Hopper::Input raibert_control(const RaibertGains& k, const Hopper& hopper, HopperPhase phase,
                                     double stance_time, const Hopper::State& x) {
  return raibert_control(k, phase, stance_time, x, hopper.body_velocity(x).x());
}

/// The state machine's memory: its phase, the last touchdown time and the measured T_s.
struct RaibertMemory {
  HopperPhase phase = HopperPhase::kFlight;
  double touchdown_time = 0;   // [s]
  double stance_time = 0.425;  // T_s [s]: the last stance's duration (initially the gains')
};

/// The state machine's transitions on the located events of a run (see the file comment).
struct RaibertStateMachine {
  static void on_touchdown(RaibertMemory& m, double t) {
    m.phase = HopperPhase::kCompression;
    m.touchdown_time = t;
  }
  static void on_leg_rate_rising(RaibertMemory& m) {
    if (m.phase == HopperPhase::kCompression) m.phase = HopperPhase::kThrust;
  }
  static void on_full_extension(RaibertMemory& m) {
    if (m.phase == HopperPhase::kThrust) m.phase = HopperPhase::kNeutral;
  }
  static void on_liftoff(RaibertMemory& m, double t) {
    if (m.phase != HopperPhase::kFlight && t > m.touchdown_time) {
      m.stance_time = t - m.touchdown_time;
    }
    m.phase = HopperPhase::kFlight;
  }
};

}  // namespace gaitlab::models
