#pragma once
/// The compass gait's step-to-step map on its post-impact section (Goswami et al. 1996):
/// model-specific analysis over models::CompassGait, used unchanged by the generic tools.
#include <Eigen/Core>

#include "gaitlab/analysis/poincare_section.h"
#include "gaitlab/analysis/return_map.h"
#include "gaitlab/models/compass_gait/compass_gait.h"

namespace gaitlab::analysis {

/// The post-impact section of the compass gait (Goswami et al. 1996): just after heel strike,
/// where θsw = 2γ − θst, with coordinates (θst, θ̇st, θ̇sw); lift puts the stance foot at 0.
struct CompassGaitSection {
  static constexpr SectionKind kKind = SectionKind::kAfterGuard;
  using Coords = Eigen::Vector3d;
  int guard = models::CompassGait::kHeelStrike;
  double slope = 0;  // γ [rad]

  explicit CompassGaitSection(const models::CompassGait& g) : slope(g.p.slope) {}

  Coords project(const models::CompassGait::State& x) const {
    return {x.stance(), x.stance_rate(), x.swing_rate()};
  }
  models::CompassGait::State lift(const Coords& c) const {
    return models::CompassGait::State(c[0], 2 * slope - c[0], c[1], c[2], 0.0);
  }
  /// ∂project/∂x (3 × 5), exact.
  Eigen::Matrix<double, 3, 5> project_jacobian(const models::CompassGait::State& /*x*/) const {
    Eigen::Matrix<double, 3, 5> d = Eigen::Matrix<double, 3, 5>::Zero();
    d(0, 0) = d(1, 2) = d(2, 3) = 1;
    return d;
  }
  /// ∂lift/∂c (5 × 3), exact.
  Eigen::Matrix<double, 5, 3> lift_jacobian(const Coords& /*c*/) const {
    Eigen::Matrix<double, 5, 3> d = Eigen::Matrix<double, 5, 3>::Zero();
    d(0, 0) = d(2, 1) = d(3, 2) = 1;
    d(1, 0) = -1;
    return d;
  }
};

/// The simulated step-to-step map of the compass gait.
using CompassGaitMap = ReturnMap<models::CompassGait, CompassGaitSection>;

}  // namespace gaitlab::analysis
