#pragma once
/// Parameter sets of the 3D curved-foot walkers (thesis 4.5, 5.1): the passive walker (one hip
/// pin joint, arms coupled to the opposite leg) and Toddler (the same frame with a computer
/// hanging passively from the hip and position-servoed roll and pitch at each ankle).
///
/// Robot frame, upright on level ground: x forward, y to the left, z up, origin on the ground
/// under the midpoint of the hip. Both soles are pieces of the one surface of 4.5,
///   z = Rf − sqrt(Rf² − y²) + Rs − sqrt(Rs² − x²)   (y from the midline, x from the leg),
/// i.e. models/curved_foot/foot_surface.h turned sole-down: in the frontal plane the feet are
/// one arc of radius Rf centred on the midline, cut away between the inner edges at arc angle
/// ±φ.
#include <array>
#include <string>

#include "gaitlab/models/toddler/hobby_servo.h"

namespace gaitlab::models::walker3d {

/// How the ankle servos turn set-points into torque (eq. 5.4's h).
enum class ServoModel {
  ideal_pd,  // τ = clamp(kp·e − kd·ω, ±servo_torque_limit), continuous, in MuJoCo's actuator
  hobby,     // hobby_servo.h: PWM frames, latency, deadband, backlash, torque–speed line
};

/// Every physical and numerical parameter of a 3D walker (SI units). validate() checks them.
///
/// The values marked "fit" are Toddler as calibrated to the thesis's measurements (issue 13):
/// `gaitlab run experiments/toddler-calibrate.toml` at commit 906a14b4e25c, seed 1, from the
/// design values in that file; final costs 3.77 (geometry and masses) and 50.3 (losses); each
/// target's residual is in docs/results.md#toddler-calibrate. The test
/// `ToddlerDefaults.AreTheStoredCalibration` keeps them equal to the stored run.
struct Params {
  std::string name = "toddler";
  bool actuated = true;  // Toddler: ankle roll/pitch servos and the hanging computer

  // Frame and masses.
  double hip_height = 0.30;              // hip axis above the ground, upright [m], > ankle_height
  double hip_width = 0.10;               // lateral distance between the legs' centrelines [m], > 0
  double leg_mass = 0.858739;            // fit: each leg without its foot [kg], > 0
  double leg_com_below_hip = 0.0896689;  // fit [m], in (0, hip_height)
  double leg_inertia_pitch = 0.0193347;  // fit: about the leg's COM, pitch (y) axis [kg m²], > 0
  double leg_inertia_roll = 0.0193347;   // fit: about the leg's COM, roll (x) axis [kg m²], > 0
  double leg_inertia_yaw = 0.00386694;   // fit: about the leg's COM, yaw (z) axis [kg m²],
                                         // > 0; the three satisfy the triangle inequality
  double leg_top_above_hip = 0.14;       // the frame's top (for the drawing and height) [m], >= 0
  double foot_mass = 0.20;               // each foot (with the ankle servos) [kg], > 0
  double arm_mass = 0.25;                // each arm (batteries) [kg], >= 0 (0: no arms)
  double arm_com_below_hip = 0.10;       // the arms hang below the hip axis [m], > 0
  double arm_lateral_offset = 0.04;      // outside the leg's centreline [m], >= 0
  double computer_mass = 0.282523;  // fit: Toddler's body, hanging from the hip (passive: rigid,
                                    // half on each leg) [kg], >= 0
  double computer_com_below_hip = 0.0460027;  // fit [m], > 0
  double computer_inertia = 0.002;            // about its COM, each axis [kg m²], > 0

  // Feet (the 4.5 surface). The outline is a rectangle: laterally from the inner edge
  // (arc angle φ) to `foot_outer_lateral` from the midline, fore-aft ±foot_half_length.
  double frontal_radius = 0.348535;       // fit: Rf [m], > foot_outer_lateral
  double sagittal_radius = 0.590399;      // fit: Rs [m], > foot_half_length
  double inner_edge_angle = 0.03;         // φ [rad], in (0, π/4)
  double foot_outer_lateral = 0.0931851;  // fit [m], > Rf sin φ
  double foot_half_length = 0.07;         // [m], > 0
  double foot_thickness = 0.02;           // flat back above the sole's highest point [m], > 0
  double ankle_height = 0.05;             // ankle joints above the ground, upright [m], > 0
  int mesh_cells_lateral = 60;            // grid cells across the sole (>= 60: notes) in [4, 400]
  int mesh_cells_fore_aft = 80;           // grid cells along the sole (>= 80) in [4, 400]
  double sole_friction = 1.0;             // sliding friction coefficient, > 0
  double torsional_friction = 0.01;       // torsional friction (condim >= 4) [m], >= 0

  // Dissipation where the real robot has it (thesis 4.5, 5.1); the calibration fits the rolling
  // friction, the soles' softness and the hip's damping, and leaves the others at none.
  int contact_condim = 6;                  // MuJoCo contact dimension: 3 sliding, 4 + torsional,
                                           // 6 + rolling friction; in {3, 4, 6}
  double rolling_friction = 9.60387e-06;   // fit: acts with condim 6 only [m], >= 0
  double sole_time_constant = 0.00723544;  // fit: contact softness of the rubber soles, MuJoCo
                                           // solref time constant [s], in (0, 0.1]; MuJoCo
                                           // takes at least 2·timestep
  double sole_damping_ratio = 1.0;         // the contact's damping ratio (solref), in (0, 10]
  double sole_impedance = 0.999;           // MuJoCo solimp d of the soles' contact, in (0, 1):
                                           // lower lets the rubber compress under load
  double hip_damping = 0.0413515;          // fit: viscous friction at the hip [N m s/rad], >= 0
  double hip_friction = 0;                 // dry (Coulomb) friction at the hip [N m], >= 0
  double computer_pivot_damping = 0;       // at the computer's pivot (Toddler) [N m s/rad], >= 0
  double computer_pivot_friction = 0;      // [N m], >= 0
  double arm_damping = 0;                  // at each arm's pivot [N m s/rad], >= 0

  // Ankle servos (Toddler), eq. 5.4's h. The ideal PD is the hobby servo's linear limit with
  // kp = stall_torque/proportional_band, kd = stall_torque/no_load_speed (hobby_servo.h).
  ServoModel servo_model = ServoModel::ideal_pd;
  double servo_kp = 40;           // ideal PD [N m/rad], > 0
  double servo_kd = 0.3088;       // fit: ideal PD [N m s/rad], >= 0
  double servo_torque_limit = 2;  // ideal PD [N m], > 0
  HobbyServoParams hobby_servo;   // the hobby servo's (servo_model = hobby)
  double ankle_range = 0.5;       // joint limit ± [rad], > 0

  // Environment and numerics.
  double ramp_slope = 0.03;    // γ [rad], in (−0.2, 0.2): gravity tilted, downhill along +x
  double gravity = 9.81;       // [m/s²], > 0
  double timestep = 0.001;     // [s], in [1e-4, 5e-3]
  int noslip_iterations = 10;  // MuJoCo noslip solver iterations, in [0, 100]

  /// Throws std::invalid_argument naming the first parameter out of range and its range.
  void validate() const;

  /// The robot's total mass [kg].
  double total_mass() const;

  /// Gravity tilted by the ramp: (g sin γ, 0, −g cos γ) [m/s²], downhill along +x (the MJCF's
  /// option and Walker::set_ramp_slope).
  std::array<double, 3> tilted_gravity() const;

  /// The lateral position of a foot's inner edge from the midline, Rf sin φ [m].
  double inner_edge_lateral() const;

  /// The roll at which the foot's contact reaches its outer edge, rolling on the Rf arc:
  /// asin(foot_outer_lateral / Rf) [rad]. Beyond it the robot pivots on the edge.
  double outer_edge_roll() const;

  /// The whole robot's centre of mass above the ground, upright with every joint at zero [m].
  double com_height() const;

  /// The largest roll moment of inertia about its own centre of mass [kg m²] that a leg of
  /// leg_mass with that centre leg_com_below_hip below the hip can have, its mass on the frame
  /// from leg_top_above_hip above the hip down to the ankle (hip_height − ankle_height below
  /// it): m (c + top)(L − c), all the mass at the frame's two ends (the Bhatia–Davis bound on a
  /// variance: (μ − a)(b − μ)). The leg's lateral extent is left out: a 4 cm wide frame adds
  /// m w²/12 ≈ 1e-4 kg m². A uniform bar along the frame, its centre at the middle, has a third of
  /// its bound.
  double leg_roll_inertia_bound() const;

  /// ψ of 4.5: the roll at which the centre of mass is straight above the foot's outer edge,
  /// atan(foot_outer_lateral / (com_height − edge height)) [rad]; released at rest beyond it
  /// the robot falls over sideways (test Walker3dWalker.ReleasedBeyondPsiItFallsOver).
  double tipping_roll() const;
};

/// Toddler (5.1): about 44 cm tall and 2.9 kg, walking passively at about 0.8 Hz down
/// 0.03 rad with its servos holding zero.
Params toddler();

/// The design robot before the calibration, which toddler-calibrate starts from (its TOML's
/// [walker] table, test ToddlerDefaults.TheCalibrationStartsFromTheDesignRobot): legs 0.75 kg
/// with their centres of mass 14 cm below the hip, a 0.5 kg computer 6 cm below it, feet
/// Rf 0.30 m, Rs 0.40 m and 10 cm wide, condim 4 contacts, no hip damping, servo kd 0.4.
Params toddler_design();

/// Toddler on flat ground (ramp_slope = 0), as chapter 5's controllers and learning run it.
Params toddler_on_flat_ground();

/// The passive walker of 4.5 (Toddler with its ankles locked and no separate computer) on the
/// 0.027 rad ramp of Fig. 4-10: the design robot with feet of its own (params.cc says why).
Params passive_walker();

}  // namespace gaitlab::models::walker3d
