#pragma once
/// Foot design with the planar models of the curved-foot walker (thesis 4.3–4.5): the frontal
/// rocking sets the step period (a transfer of support every half period), the sagittal model
/// walking at that period sets the step length and speed; Rf is chosen for a target step
/// frequency and Rs for a target step length.
///
/// Conventions: "step frequency" is the thesis's — the frequency of the frontal rocking, one
/// full left-right cycle, i.e. two steps (4.4: "oscillate back and forth with the desired step
/// frequency of approximately 1.4 Hz"). The rocking frequency depends on its amplitude (the
/// inner edges make it nonlinear), so it is evaluated at a stated peak roll.
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/analysis/poincare_section.h"
#include "gaitlab/analysis/return_map.h"
#include "gaitlab/models/curved_foot/curved_foot.h"
#include "gaitlab/models/frontal_plane/frontal_plane.h"

namespace gaitlab::experiments {

/// The walker's mass properties and fixed geometry that the foot radii do not change.
struct WalkerProperties {
  double leg_mass = 1.2;           // each leg [kg], > 0
  double leg_inertia = 0.012;      // each leg about its COM, pitch axis [kg m²], >= 0
  double hip_mass = 0.5;           // at the hip [kg], >= 0
  double leg_length = 0.36;        // hip axis to sole [m], > 0
  double com_below_hip = 0.16;     // each leg's COM below the hip [m], in [0, leg_length]
  double roll_inertia = 0.04;      // whole walker about its COM, roll axis [kg m²], >= 0
  double inner_edge_angle = 0.03;  // φ of the frontal feet [rad] (thesis: 0.03 on Toddler)
  double gravity = 9.81;           // [m/s²]

  double total_mass() const { return 2 * leg_mass + hip_mass; }
  /// Height of the walker's COM above the soles when standing upright [m].
  double com_height() const {
    return (2 * leg_mass * (leg_length - com_below_hip) + hip_mass * leg_length) / total_mass();
  }
};

/// The frontal model of `w` with feet of radius Rf (a = Rf − COM height). Throws
/// std::invalid_argument when Rf is not above the COM (see FrontalPlane).
models::FrontalPlane frontal_model(const WalkerProperties& w, double rf);
/// The sagittal model of `w` with feet of radius Rs on `slope`, stepping every `step_period`.
models::CurvedFoot sagittal_model(const WalkerProperties& w, double rs, double slope,
                                  double step_period);

/// Full period [s] of the frontal rocking with peak roll `amplitude` [rad] (> 0): four times
/// the time from rest at θ = amplitude to the impact at θ = 0 (the continuous dynamics are
/// even in θ and time-reversible). Simulated to `tolerance`.
double rocking_period(const models::FrontalPlane& model, double amplitude,
                      double tolerance = 1e-10);

/// The post-impact Poincaré section of the curved-foot walker: sampled just after each
/// transfer of support; coordinates (θst, θsw, θ̇st, θ̇sw), the clock and contact set to 0.
struct CurvedFootStepSection {
  static constexpr analysis::SectionKind kKind = analysis::SectionKind::kAfterGuard;
  using Coords = Eigen::Vector4d;
  int guard = models::CurvedFoot::kStepGuard;
  Coords project(const models::CurvedFoot::State& x) const { return x.head<4>(); }
  models::CurvedFoot::State lift(const Coords& c) const {
    models::CurvedFoot::State x;
    x << c, 0.0, 0.0;
    return x;
  }
};

/// The steady gait of a curved-foot walker: its post-impact fixed point, multipliers, step
/// length (distance along the slope per step [m]) and speed [m/s].
struct SagittalGait {
  bool found = false;
  std::string message;  // why not, when !found
  analysis::FixedPoint<4> fixed_point;
  double step_length = 0;  // [m]
  double speed = 0;        // [m/s]
};

/// Walks `model` from rest with both legs vertical (thesis Fig. 4-8's start) for `settle_steps`
/// steps, then refines the fixed point of the step map by Newton's method.
SagittalGait find_sagittal_gait(const models::CurvedFoot& model, int settle_steps = 40,
                                double tolerance = 1e-10);

/// Targets of a foot design.
struct DesignTargets {
  double step_frequency = 1.4;   // frontal rocking frequency [Hz], > 0 (two steps per cycle)
  double step_length = 0.065;    // [m], > 0
  double slope = 0.027;          // [rad], in [0, π/4)
  double roll_amplitude = 0.08;  // peak roll at which the frequency is met [rad], > φ
};

/// A target that cannot be met: which one, and the nearest value that can.
class InfeasibleTarget : public std::runtime_error {
 public:
  InfeasibleTarget(std::string target, double requested, double nearest, std::string unit,
                   const std::string& why);
  const std::string& target() const { return target_; }
  double requested() const { return requested_; }
  double nearest_feasible() const { return nearest_; }

 private:
  std::string target_;
  double requested_, nearest_;
};

/// Search bounds of a design [m].
struct DesignBounds {
  double rf_max = 5.0;           // largest frontal radius considered
  double rs_min_fraction = 0.2;  // Rs searched in [rs_min_fraction, rs_max_fraction] · l
  double rs_max_fraction = 3.0;
  int rs_scan_points = 29;  // coarse scan of step length against Rs before bisection
};

/// The result of a design: the radii and the gait they predict.
struct FootDesign {
  double rf = 0, rs = 0;         // [m]
  double rocking_frequency = 0;  // achieved [Hz]
  double step_period = 0;        // half the rocking period [s]
  SagittalGait gait;             // at the achieved step period
};

/// Finds Rf (bisection on the simulated rocking frequency, which rises with Rf) and then Rs
/// (scan, then bisection on the simulated step length). Throws InfeasibleTarget naming the
/// target that cannot be met and the nearest feasible value; std::invalid_argument for bad
/// properties or targets.
FootDesign design_feet(const WalkerProperties& walker, const DesignTargets& targets,
                       const DesignBounds& bounds = {});

}  // namespace gaitlab::experiments
