#pragma once
/// toddler-calibrate's free parameters (issue 13): each one's range, how it sets the robot, and
/// the map between the range and the unbounded coordinates the searches run on. Internal to
/// src/experiments.
#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "gaitlab/models/toddler/params.h"

namespace gaitlab::experiments::calibration {

namespace w3 = models::walker3d;

/// A fitted parameter: its range and how it sets the robot. The search runs on unbounded
/// coordinates z, mapped into the range by p = lo + (hi − lo)(1 + sin z)/2.
struct FreeParameter {
  const char* name;
  const char* unit;
  double lo, hi;
  const char* sets;  // the [walker] keys it sets, separated by spaces (for messages)
  void (*set)(w3::Params&, double, const w3::Params& base);
  double (*get)(const w3::Params&, const w3::Params& base);
};

/// Stage 1's parameters, with their default ranges (the committed file writes them in
/// [stage1.ranges]). The mass
/// split keeps the total: the computer takes what the legs give up (feet and arms stay, being
/// servos and batteries of known mass). The legs' three principal moments scale together, so they
/// stay a rigid body's.
using Stage1 = std::array<FreeParameter, 7>;
inline const Stage1 kStage1{{
    {"frontal_radius", "m", 0.20, 0.45, "frontal_radius",
     [](w3::Params& p, double v, const w3::Params&) { p.frontal_radius = v; },
     [](const w3::Params& p, const w3::Params&) { return p.frontal_radius; }},
    {"sagittal_radius", "m", 0.25, 1.0, "sagittal_radius",
     [](w3::Params& p, double v, const w3::Params&) { p.sagittal_radius = v; },
     [](const w3::Params& p, const w3::Params&) { return p.sagittal_radius; }},
    {"foot_outer_lateral", "m", 0.06, 0.14, "foot_outer_lateral",
     [](w3::Params& p, double v, const w3::Params&) { p.foot_outer_lateral = v; },
     [](const w3::Params& p, const w3::Params&) { return p.foot_outer_lateral; }},
    {"leg_mass", "kg", 0.50, 0.90, "leg_mass computer_mass",
     [](w3::Params& p, double v, const w3::Params& b) {
       p.leg_mass = v;
       p.computer_mass = b.total_mass() - 2 * (v + b.foot_mass + b.arm_mass);
     },
     [](const w3::Params& p, const w3::Params&) { return p.leg_mass; }},
    {"leg_com_below_hip", "m", 0.08, 0.22, "leg_com_below_hip",
     [](w3::Params& p, double v, const w3::Params&) { p.leg_com_below_hip = v; },
     [](const w3::Params& p, const w3::Params&) { return p.leg_com_below_hip; }},
    {"computer_com_below_hip", "m", 0.02, 0.20, "computer_com_below_hip",
     [](w3::Params& p, double v, const w3::Params&) { p.computer_com_below_hip = v; },
     [](const w3::Params& p, const w3::Params&) { return p.computer_com_below_hip; }},
    {"leg_inertia_scale", "", 0.5, 2.0, "leg_inertia_roll leg_inertia_pitch leg_inertia_yaw",
     [](w3::Params& p, double v, const w3::Params& b) {
       p.leg_inertia_roll = v * b.leg_inertia_roll;
       p.leg_inertia_pitch = v * b.leg_inertia_pitch;
       p.leg_inertia_yaw = v * b.leg_inertia_yaw;
     },
     [](const w3::Params& p, const w3::Params& b) {
       return p.leg_inertia_roll / b.leg_inertia_roll;
     }},
}};

/// The parameter's value at unbounded coordinate z (inside [lo, hi] for every z).
inline double to_range(const FreeParameter& f, double z) {
  return f.lo + (f.hi - f.lo) * (1 + std::sin(z)) / 2;
}

/// A coordinate z whose value is v (v clamped into [lo, hi]; z in [−π/2, π/2]).
inline double from_range(const FreeParameter& f, double v) {
  const double u = std::clamp(2 * (v - f.lo) / (f.hi - f.lo) - 1, -1.0, 1.0);
  return std::asin(u);
}

/// Stage 2's parameters: the losses, on stage 1's robot, with their default ranges (the
/// committed file writes them in [stage2.ranges]). Rolling friction switches the contacts
/// to condim 6, where it acts.
using Stage2 = std::array<FreeParameter, 4>;
inline const Stage2 kStage2{{
    {"servo_kd", "N m s/rad", 0.05, 1.0, "servo_kd",
     [](w3::Params& p, double v, const w3::Params&) { p.servo_kd = v; },
     [](const w3::Params& p, const w3::Params&) { return p.servo_kd; }},
    {"rolling_friction", "m", 0.0, 0.003, "rolling_friction contact_condim",
     [](w3::Params& p, double v, const w3::Params&) {
       p.contact_condim = 6;
       p.rolling_friction = v;
     },
     [](const w3::Params& p, const w3::Params&) {
       return p.contact_condim == 6 ? p.rolling_friction : 0.0;
     }},
    {"hip_damping", "N m s/rad", 0.0, 0.1, "hip_damping",
     [](w3::Params& p, double v, const w3::Params&) { p.hip_damping = v; },
     [](const w3::Params& p, const w3::Params&) { return p.hip_damping; }},
    {"sole_time_constant", "s", 0.002, 0.02, "sole_time_constant",
     [](w3::Params& p, double v, const w3::Params&) { p.sole_time_constant = v; },
     [](const w3::Params& p, const w3::Params&) { return p.sole_time_constant; }},
}};

/// `base` with each of `free` set from its coordinate in z (z.size() == free.size()).
inline w3::Params robot_at(const w3::Params& base, std::span<const FreeParameter> free,
                           std::span<const double> z) {
  w3::Params p = base;
  for (std::size_t i = 0; i < free.size(); ++i) free[i].set(p, to_range(free[i], z[i]), base);
  return p;
}

}  // namespace gaitlab::experiments::calibration
