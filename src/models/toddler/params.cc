#include "gaitlab/models/toddler/params.h"

#include <cmath>

#include "gaitlab/models/require_parameter.h"

namespace gaitlab::models::walker3d {

void Params::validate() const {
  constexpr const char* kModel = "walker3d";
  const auto positive = [&](double v, const char* name, const char* unit) {
    require_finite_parameter(v > 0, kModel, name, v, std::string("(0, inf) ") + unit);
  };
  const auto non_negative = [&](double v, const char* name, const char* unit) {
    require_finite_parameter(v >= 0, kModel, name, v, std::string("[0, inf) ") + unit);
  };
  positive(hip_width, "hip_width", "m");
  positive(leg_mass, "leg_mass", "kg");
  require_finite_parameter(leg_com_below_hip > 0 && leg_com_below_hip < hip_height, kModel,
                           "leg_com_below_hip", leg_com_below_hip, "(0, hip_height) m");
  positive(leg_inertia_pitch, "leg_inertia_pitch", "kg m^2");
  positive(leg_inertia_roll, "leg_inertia_roll", "kg m^2");
  positive(leg_inertia_yaw, "leg_inertia_yaw", "kg m^2");
  const double ix = leg_inertia_roll, iy = leg_inertia_pitch, iz = leg_inertia_yaw;
  require_finite_parameter(ix + iy >= iz && iy + iz >= ix && iz + ix >= iy, kModel,
                           "leg_inertia_roll", ix,
                           "principal moments of a rigid body: each <= the sum of the other two "
                           "(leg_inertia_pitch, leg_inertia_yaw)");
  non_negative(leg_top_above_hip, "leg_top_above_hip", "m");
  positive(foot_mass, "foot_mass", "kg");
  non_negative(arm_mass, "arm_mass", "kg");
  positive(arm_com_below_hip, "arm_com_below_hip", "m");
  non_negative(arm_lateral_offset, "arm_lateral_offset", "m");
  non_negative(computer_mass, "computer_mass", "kg");
  positive(computer_com_below_hip, "computer_com_below_hip", "m");
  positive(computer_inertia, "computer_inertia", "kg m^2");
  require_finite_parameter(inner_edge_angle > 0 && inner_edge_angle < M_PI / 4, kModel,
                           "inner_edge_angle (phi)", inner_edge_angle, "(0, pi/4) rad");
  positive(frontal_radius, "frontal_radius (Rf)", "m");
  require_finite_parameter(
      foot_outer_lateral > inner_edge_lateral() && foot_outer_lateral < frontal_radius, kModel,
      "foot_outer_lateral", foot_outer_lateral, "(Rf sin(phi), Rf) m");
  positive(foot_half_length, "foot_half_length", "m");
  require_finite_parameter(sagittal_radius > foot_half_length, kModel, "sagittal_radius (Rs)",
                           sagittal_radius, "(foot_half_length, inf) m");
  positive(foot_thickness, "foot_thickness", "m");
  positive(ankle_height, "ankle_height", "m");
  require_finite_parameter(hip_height > ankle_height, kModel, "hip_height", hip_height,
                           "(ankle_height, inf) m");
  require_finite_parameter(mesh_cells_lateral >= 4 && mesh_cells_lateral <= 400, kModel,
                           "mesh_cells_lateral", mesh_cells_lateral, "[4, 400]");
  require_finite_parameter(mesh_cells_fore_aft >= 4 && mesh_cells_fore_aft <= 400, kModel,
                           "mesh_cells_fore_aft", mesh_cells_fore_aft, "[4, 400]");
  positive(sole_friction, "sole_friction", "");
  non_negative(torsional_friction, "torsional_friction", "m");
  require_parameter(contact_condim == 3 || contact_condim == 4 || contact_condim == 6, kModel,
                    "contact_condim", contact_condim, "{3, 4, 6}");
  non_negative(rolling_friction, "rolling_friction", "m");
  require_finite_parameter(sole_time_constant > 0 && sole_time_constant <= 0.1, kModel,
                           "sole_time_constant", sole_time_constant, "(0, 0.1] s");
  require_finite_parameter(sole_damping_ratio > 0 && sole_damping_ratio <= 10, kModel,
                           "sole_damping_ratio", sole_damping_ratio, "(0, 10]");
  require_finite_parameter(sole_impedance > 0 && sole_impedance < 1, kModel, "sole_impedance",
                           sole_impedance, "(0, 1)");
  non_negative(hip_damping, "hip_damping", "N m s/rad");
  non_negative(hip_friction, "hip_friction", "N m");
  non_negative(computer_pivot_damping, "computer_pivot_damping", "N m s/rad");
  non_negative(computer_pivot_friction, "computer_pivot_friction", "N m");
  non_negative(arm_damping, "arm_damping", "N m s/rad");
  positive(servo_kp, "servo_kp", "N m/rad");
  non_negative(servo_kd, "servo_kd", "N m s/rad");
  positive(servo_torque_limit, "servo_torque_limit", "N m");
  hobby_servo.validate();
  positive(ankle_range, "ankle_range", "rad");
  require_finite_parameter(ramp_slope > -0.2 && ramp_slope < 0.2, kModel, "ramp_slope", ramp_slope,
                           "(-0.2, 0.2) rad");
  positive(gravity, "gravity", "m/s^2");
  require_finite_parameter(timestep >= 1e-4 && timestep <= 5e-3, kModel, "timestep", timestep,
                           "[1e-4, 5e-3] s");
  require_finite_parameter(noslip_iterations >= 0 && noslip_iterations <= 100, kModel,
                           "noslip_iterations", noslip_iterations, "[0, 100]");
}

double Params::total_mass() const { return 2 * (leg_mass + foot_mass + arm_mass) + computer_mass; }

std::array<double, 3> Params::tilted_gravity() const {
  return {gravity * std::sin(ramp_slope), 0.0, -gravity * std::cos(ramp_slope)};
}

double Params::inner_edge_lateral() const { return frontal_radius * std::sin(inner_edge_angle); }

double Params::outer_edge_roll() const { return std::asin(foot_outer_lateral / frontal_radius); }

double Params::com_height() const {
  // As mjcf.cc places them: each leg's COM leg_com_below_hip below the hip, each foot's
  // ankle_height/2 above the ground, the arms and the computer below the hip.
  const double moment = 2 * leg_mass * (hip_height - leg_com_below_hip) +
                        2 * foot_mass * ankle_height / 2 +
                        2 * arm_mass * (hip_height - arm_com_below_hip) +
                        computer_mass * (hip_height - computer_com_below_hip);
  return moment / total_mass();
}

double Params::leg_roll_inertia_bound() const {
  const double top = leg_top_above_hip;             // the frame's top, above the hip [m]
  const double bottom = hip_height - ankle_height;  // the ankle, below the hip [m]
  return leg_mass * (leg_com_below_hip + top) * (bottom - leg_com_below_hip);
}

double Params::tipping_roll() const {
  const double edge_height = frontal_radius - std::sqrt(frontal_radius * frontal_radius -
                                                        foot_outer_lateral * foot_outer_lateral);
  return std::atan2(foot_outer_lateral, com_height() - edge_height);
}

Params toddler() { return Params{}; }

Params toddler_design() {
  Params p;
  p.leg_mass = 0.75;
  p.leg_com_below_hip = 0.14;
  p.leg_inertia_pitch = 0.010;
  p.leg_inertia_roll = 0.010;
  p.leg_inertia_yaw = 0.002;
  p.computer_mass = 0.50;
  p.computer_com_below_hip = 0.06;
  p.frontal_radius = 0.30;
  p.sagittal_radius = 0.40;
  p.foot_outer_lateral = 0.10;
  p.contact_condim = 4;
  p.rolling_friction = 0.0001;
  p.sole_time_constant = 0.005;
  p.hip_damping = 0;
  p.servo_kd = 0.4;
  return p;
}

Params toddler_on_flat_ground() {
  Params p;
  p.ramp_slope = 0;
  return p;
}

Params passive_walker() {
  Params p = toddler_design();
  p.name = "passive_walker";
  p.actuated = false;
  // Fig. 4-10 was recorded on Toddler with its ankles locked (4.5), with the feet and (half
  // each) the computer rigid parts of the legs, so one hip pin joint remains. It keeps the
  // design masses and feet of its own: with the calibrated Toddler's (params.h "fit"), locked
  // ankles fall in 42 of fig4-10's 60 trials down 0.035 rad, since the calibration fits the
  // 4.5 targets on Toddler with its servos holding zero. With locked ankles the design feet
  // (Rf 0.30, Rs 0.40) rock too far.
  //
  // Rubber soles that give: standing, they are pressed 0.14 mm into the floor, against the
  // swing sole's lift of 2 Rf sin φ sin θ (0.7 mm at 1.25φ). Released at rest from a small roll
  // the swing sole scuffs instead of clearing, and the robot comes to a stand (4.5). On
  // quasi-rigid soles (impedance 0.999, 5 ms) it walks from any release of 0.0125 rad or more.
  // The feet's outer edge at 8.15 cm puts ψ at the thesis's 0.49 rad; with these soles and
  // edges, Rf 0.32 and Rs 0.60 walk down 0.027 and 0.035 rad under D(t) and stand below about
  // 0.028 rad (fig4-10's basin_stand_boundary). Chosen by a scan of fig4-10's Rf, Rs and soles
  // (issue 13's closing note of 2026-12-23), not fitted.
  //
  // Feet that slip in yaw (torsional friction 5 mm; 4.5: the robot "will twist and turn
  // whenever the point contact of the foot slips"): with 10 mm, more than half the releases
  // from 0.415 rad on fell, short of ψ; with 5 mm the walker walks from releases up to 0.475 rad
  // and falls from 0.5 (fig4-10's basin_fall_roll; the 10 mm walker is a row of its feet
  // trade-off). Chosen from that trade-off as the variant that meets the most of 4.5's targets.
  p.frontal_radius = 0.32;
  p.sagittal_radius = 0.60;
  p.foot_outer_lateral = 0.0815;
  p.ramp_slope = 0.027;
  p.sole_impedance = 0.5;
  p.sole_time_constant = 0.008;
  p.torsional_friction = 0.005;
  return p;
}

}  // namespace gaitlab::models::walker3d
