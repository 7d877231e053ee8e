#pragma once
/// The hopper under u = π_raibert(x) + π_w(x) (thesis 6.3) as a sim::HybridModel: the plant,
/// Raibert's controller in either form, the small network π_w, the running cost of 6.3 as a
/// quadrature state, and every kink of the closed loop's vector field declared as a guard so
/// that Dormand–Prince never steps across one.
///
/// State (15): the plant's 11 (Hopper::State), the accumulated cost ∫(α g − 1) dt, and the
/// controller's memory, constant in the flow and set by the resets: the phase, the last
/// touchdown time and the measured T_s.
///
/// Guards: touchdown (z_ft falls through 0; sets the ground anchor x_td), lift-off (z_ft rises
/// through 0), the normal force's clamp, full extension (r − r_s0, each way: the THRUST /
/// NEUTRAL switch), the leg stop at the actuated set-point (r − (r_s0 + δ), each way, δ
/// Raibert's leg command), the leg's rate (ṙ, each way: the COMPRESSION / THRUST
/// switch) and the fall.
///
/// The controller's phase is loop memory in both forms, set by the resets: the state machine's
/// transitions, or for the autonomous law autonomous_phase() of the state after each reset.
/// Every boundary of autonomous_phase() is one of the guards, so the stored phase equals the
/// state's phase along the flow, while the vector field stays smooth between located events:
/// the phase, and with it the leg set-point and the stop guard, switch only at a reset (a
/// phase read from the state inside an integration step would move the stop guard
/// discontinuously and could hide the touchdown that moved it). "Fallen" is physical: the hip
/// or the body touches the ground, i.e. the hip or the body's centre of mass comes within
/// body_radius (0.2 m, the envelope of the hip and body) of z = 0. An angle threshold would end
/// the rollouts of a controller that spins the body through 360°, as the thesis's learned one
/// does. (With body_radius = 0 a robot whose leg lies flat makes its foot chatter on the
/// ground for thousands of tiny contacts before the hip lands: the envelope ends it first.)
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "gaitlab/models/hopper/hopper.h"
#include "gaitlab/models/hopper/network.h"
#include "gaitlab/models/hopper/raibert_controller.h"
#include "gaitlab/sim/hybrid_model.h"
#include "gaitlab/sim/state.h"

namespace gaitlab::models {

/// The running cost of thesis 6.3, g = ½(y − y_d)² + (1 − cos(φ − φ_d)) + ½(ẋ − ẋ_d)², with y
/// and ẋ the body COM's height and forward speed. The attitude term is 6.3's ½(φ − φ_d)² to
/// second order, made 2π-periodic so that a body that spins a full turn upright again is not
/// charged for the turn. C = ∫(α g − 1) dt.
struct HopperCost {
  double alpha = 0.1;     // α [1/cost unit], > 0 (6.3: keeps α g < 1 near the gait)
  double height = 1.5;    // y_d, body COM [m]
  double body_angle = 0;  // φ_d [rad]
  double speed = 0.5;     // ẋ_d [m/s]

  /// g for body COM height y [m], body angle φ [rad] and body COM forward speed ẋ [m/s].
  double running(double y, double phi, double xdot) const {
    return running_given_cos(y, std::cos(phi - body_angle), xdot);
  }
  /// As above with cos(φ − φ_d) given.
  double running_given_cos(double y, double cos_attitude_error, double xdot) const {
    const double dy = y - height;
    const double dv = xdot - speed;
    return 0.5 * dy * dy + (1 - cos_attitude_error) + 0.5 * dv * dv;
  }
  /// g(x) for the plant state x.
  double running(const Hopper& hopper, const Hopper::State& x) const {
    return running(hopper.points(x).body_com.y(), x.body_angle(), hopper.body_velocity(x).x());
  }
};

/// The closed loop u = π_raibert(x) + π_w(x) with its cost, as a sim::HybridModel.
class HopperLoop {
 public:
  struct State : sim::StateVector<15> {
    using StateVector::StateVector;
    Hopper::State plant() const { return Hopper::State(this->template head<11>()); }
    double cost() const { return (*this)[11]; }  // ∫(α g − 1) dt so far
    HopperPhase phase() const { return static_cast<HopperPhase>(static_cast<int>((*this)[12])); }
    double touchdown_time() const { return (*this)[13]; }  // [s]
    double stance_time() const { return (*this)[14]; }     // measured T_s [s]
  };
  static constexpr int kTouchdown = 0;
  static constexpr int kLiftoff = 1;
  static constexpr int kClampRelease = 2;  // F_z's argument falls through 0: the foot unloads
  static constexpr int kClampEngage = 3;   // and rises back through 0
  // Full extension comes before the stop so that where the two coincide (δ = 0) the phase
  // switch wins the tie.
  static constexpr int kExtensionRising = 4;   // r reaches r_s0: THRUST → NEUTRAL
  static constexpr int kExtensionFalling = 5;  // r falls below r_s0
  static constexpr int kStopEngage = 6;        // r reaches the stop at r_s0 + δ
  static constexpr int kStopRelease = 7;       // r leaves it
  static constexpr int kRateRising = 8;
  static constexpr int kRateFalling = 9;
  static constexpr int kFall = 10;
  static constexpr std::size_t kGuards = 11;
  static constexpr std::array<sim::Crossing, kGuards> kGuardDirections{
      sim::Crossing::kFalling, sim::Crossing::kRising,  sim::Crossing::kFalling,
      sim::Crossing::kRising,  sim::Crossing::kRising,  sim::Crossing::kFalling,
      sim::Crossing::kRising,  sim::Crossing::kFalling, sim::Crossing::kRising,
      sim::Crossing::kFalling, sim::Crossing::kFalling};

  /// `weights` empty (plain Raibert) or of network.parameter_count() values. A network of at
  /// most PackedHopperNetwork::kHidden units is copied into its packed form; a larger one is
  /// not copied, and `weights` must then outlive the loop. Throws std::invalid_argument for a
  /// wrong size or bad gains.
  HopperLoop(const Hopper& hopper, const RaibertGains& gains, RaibertForm form,
             const HopperCost& cost, const HopperNetwork& network,
             std::span<const double> weights = {})
      : hopper_(hopper), gains_(gains), form_(form), cost_(cost), net_(network), weights_(weights) {
    gains_.validate();
    net_.validate();
    if (!weights_.empty() && weights_.size() != net_.parameter_count()) {
      throw std::invalid_argument("HopperLoop: " + std::to_string(weights_.size()) +
                                  " weights given; the network takes " +
                                  std::to_string(net_.parameter_count()));
    }
    if (!weights_.empty() && PackedHopperNetwork::fits(net_)) packed_.emplace(net_, weights_);
  }

  const Hopper& hopper() const { return hopper_; }
  const RaibertGains& gains() const { return gains_; }

  /// The loop's state for plant state x at time t: zero cost, the phase of x (the state
  /// machine starts in FLIGHT if the foot is up, else COMPRESSION), T_s = gains.stance_time
  /// until a stance is measured.
  State initial(const Hopper::State& x, double t = 0) const {
    State s;
    s.template head<11>() = x;
    const HopperPhase start =
        form_ == RaibertForm::kAutonomous
            ? autonomous_phase(hopper_.parameters(), x)
            : (x.foot_z() > 0 ? HopperPhase::kFlight : HopperPhase::kCompression);
    s[12] = static_cast<double>(start);
    s[13] = t;
    s[14] = gains_.stance_time;
    return s;
  }

  /// The phase the controller acts in at x (the stored one; see the file comment).
  static HopperPhase phase(const State& x) { return x.phase(); }
  /// u = π_raibert(x) + π_w(x).
  Hopper::Input control(const State& x) const {
    const Hopper::State p = x.plant();
    return control(x, p, hopper_.body_velocity(p).x());
  }

  /// ẋ: the plant under u, the cost's integrand, and zero for the controller's memory. The
  /// angles' sin and cos are taken once and shared by dynamics, controller and cost.
  State derivative(double /*t*/, const State& x) const {
    const Hopper::State p = x.plant();
    const HopperTrig tr = Hopper::trig(p);
    const Eigen::Vector2d v = hopper_.body_velocity(p, tr);
    const double y =
        p.foot_z() + p.leg_length() * tr.ct + hopper_.parameters().hip_to_body_com * tr.cp;
    State d;
    d.template head<11>() = hopper_.derivative(p, tr, control(x, p, v.x()));
    const double cos_error =  // cos(φ − φ_d), free from cos φ when φ_d = 0
        cost_.body_angle == 0 ? tr.cp : std::cos(p.body_angle() - cost_.body_angle);
    d[11] = cost_.alpha * cost_.running_given_cos(y, cos_error, v.x()) - 1;
    return d;
  }

  /// Height of the lowest of the hip and the body COM above body_radius [m]: the fall guard's
  /// value (<= 0: the hip or the body touches the ground).
  double clearance(const State& x) const {
    const double hip = x[1] + x[4] * std::cos(x[2]);
    const double body = hip + hopper_.parameters().hip_to_body_com * std::cos(x[3]);
    return std::min(hip, body) - hopper_.parameters().body_radius;
  }

  /// Rate at which the leg-rate guards move away from zero in flight [1/s]: ṙ ± K·max(z_ft, 0)
  /// equals ṙ on the ground (where the COMPRESSION / THRUST switch is) and keeps its sign in
  /// flight, where the leg's free oscillation would otherwise fire an event at every turn.
  static constexpr double kFlightGate = 1e3;
  /// The same for the clamp guard, −k_g min(z, 0) − b_g ż + K' max(z, 0) [N/m]: it fires once
  /// just after lift-off instead of at every turn of ż in flight.
  static constexpr double kClampGate = 1e6;

  /// The clamp guard's value at x.
  double clamp_guard(const Hopper::State& s) const {
    return HopperKinks::normal_force_clamp(hopper_.parameters(), s) +
           kClampGate * std::max(s.foot_z(), 0.0);
  }

  std::array<double, kGuards> guards(double /*t*/, const State& x) const {
    const HopperParameters& p = hopper_.parameters();
    const Hopper::State s = x.plant();
    const double z = HopperKinks::contact(s);
    const double extension = s.leg_length() - p.leg_rest_length;
    // The stop's set-point is Raibert's δ, a function of the stored phase (π_w's leg output is a
    // force): no controller evaluation per guard check.
    const double stop = HopperKinks::leg_stop(p, s, raibert_leg_offset(gains_, phase(x)));
    const double gate = kFlightGate * std::max(z, 0.0);
    const double clamp = clamp_guard(s);
    return {z,
            z,
            clamp,
            clamp,
            extension,
            extension,
            stop,
            stop,
            s.leg_length_rate() + gate,
            s.leg_length_rate() - gate,
            clearance(x)};
  }

  /// The resets. A kink guard (all but the fall) leaves the flow unchanged except that the
  /// guard's own variable is set just past zero on the side it crossed to: the event state is
  /// re-integrated to the located time and can land a rounding error short of the crossing,
  /// which would make the next step find the same crossing again. The nudge is below the
  /// event time tolerance times the variable's rate. Every reset then stores the phase the
  /// controller acts in from here on.
  sim::Reset<State> reset(int guard, double t, const State& x) const {
    constexpr double kNudge = 1e-12;
    const HopperParameters& p = hopper_.parameters();
    sim::Reset<State> r{x};
    RaibertMemory m{x.phase(), x.touchdown_time(), x.stance_time()};
    switch (guard) {
      case kTouchdown:
        r.state[1] = -kNudge;
        r.state[10] = x[0];  // the ground spring is anchored where the foot lands
        RaibertStateMachine::on_touchdown(m, t);
        break;
      case kLiftoff:
        r.state[1] = kNudge;
        RaibertStateMachine::on_liftoff(m, t);
        break;
      case kClampRelease:
      case kClampEngage:
        if (p.ground_damping > 0) {  // set ż so that the guard's value is ∓kNudge
          const double sign = guard == kClampRelease ? -1.0 : 1.0;
          r.state[6] =
              (clamp_guard(x.plant()) + p.ground_damping * x[6] - sign * kNudge) / p.ground_damping;
        }
        break;
      case kExtensionRising:
        r.state[4] = p.leg_rest_length + kNudge;
        RaibertStateMachine::on_full_extension(m);
        break;
      case kExtensionFalling:
        r.state[4] = p.leg_rest_length - kNudge;
        break;
      case kStopEngage:
      case kStopRelease: {
        const double set_point = p.leg_rest_length + raibert_leg_offset(gains_, phase(x));
        r.state[4] = set_point + (guard == kStopEngage ? kNudge : -kNudge);
        break;
      }
      case kRateRising:
        if (x[1] <= 0) r.state[9] = kNudge;
        RaibertStateMachine::on_leg_rate_rising(m);
        break;
      case kRateFalling:
        if (x[1] <= 0) r.state[9] = -kNudge;
        break;
      case kFall:
        r.action = sim::ResetAction::kTerminate;
        break;
      default:
        break;
    }
    r.state[12] = static_cast<double>(
        form_ == RaibertForm::kAutonomous ? autonomous_phase(p, r.state.plant()) : m.phase);
    r.state[13] = m.touchdown_time;
    r.state[14] = m.stance_time;
    return r;
  }

 private:
  Hopper::Input control(const State& x, const Hopper::State& p, double speed) const {
    const double ts = gains_.constant_stance_time ? gains_.stance_time : x.stance_time();
    Hopper::Input u = raibert_control(gains_, phase(x), ts, p, speed);
    if (packed_) {
      u += (*packed_)(p);
    } else if (!weights_.empty()) {
      u += net_(weights_, p);
    }
    return u;
  }

  Hopper hopper_;
  RaibertGains gains_;
  RaibertForm form_;
  HopperCost cost_;
  HopperNetwork net_;
  std::span<const double> weights_;
  std::optional<PackedHopperNetwork> packed_;
};

}  // namespace gaitlab::models
