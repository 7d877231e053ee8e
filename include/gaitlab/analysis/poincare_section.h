#pragma once
/// Poincaré sections (thesis 3.4): where a return map samples a trajectory, and the section's
/// own coordinates.
///
/// A section type S provides Coords (a fixed-size vector), project(x) -> Coords and
/// lift(c) -> State, and one of two ways to be crossed:
///  - a surface: `static constexpr SectionKind kKind = SectionKind::kSurface;`,
///    `double value(double t, const State&) const` and `sim::Crossing direction`;
///  - a model event: `kKind = SectionKind::kAfterGuard` and `int guard`, the map sampled just
///    after that guard's reset (the step-to-step map at heel strike, McGeer 1990).
#include <concepts>

#include <Eigen/Core>

#include "gaitlab/sim/hybrid_model.h"

namespace gaitlab::analysis {

/// How a section is crossed.
enum class SectionKind { kSurface, kAfterGuard };

/// A section for states of type State (see the file comment).
template <class S, class State>
concept Section = requires(const S& s, const State& x, const typename S::Coords& c) {
  typename S::Coords;
  { S::kKind } -> std::convertible_to<SectionKind>;
  { s.project(x) } -> std::convertible_to<typename S::Coords>;
  { s.lift(c) } -> std::convertible_to<State>;
};

/// The hyperplane x[axis] = offset of an N-dimensional state space, crossed in `direction`;
/// its coordinates are the other N − 1 components, in order.
/// Example: Van der Pol's section x = 0 with ẋ > 0 is {axis 0, offset 0, kRising}.
template <class State>
struct HyperplaneSection {
  static constexpr SectionKind kKind = SectionKind::kSurface;
  static constexpr int kStateDim = State::RowsAtCompileTime;
  static_assert(kStateDim >= 2, "a hyperplane section needs a state of dimension >= 2");
  using Coords = Eigen::Matrix<double, kStateDim - 1, 1>;

  int axis = 0;       // in [0, N)
  double offset = 0;  // the plane's position on that axis
  sim::Crossing direction = sim::Crossing::kRising;

  double value(double /*t*/, const State& x) const { return x[axis] - offset; }
  Coords project(const State& x) const {
    Coords c;
    for (int i = 0, k = 0; i < kStateDim; ++i) {
      if (i != axis) c[k++] = x[i];
    }
    return c;
  }
  State lift(const Coords& c) const {
    State x;
    for (int i = 0, k = 0; i < kStateDim; ++i) x[i] = i == axis ? offset : c[k++];
    return x;
  }
  /// ∂value/∂x: the unit row along the axis (for the variational Jacobians, variational.h).
  Eigen::Matrix<double, 1, kStateDim> gradient(double /*t*/, const State& /*x*/) const {
    return Eigen::Matrix<double, 1, kStateDim>::Unit(axis);
  }
  /// ∂project/∂x: the identity with the axis's column removed.
  Eigen::Matrix<double, kStateDim - 1, kStateDim> project_jacobian(const State& /*x*/) const {
    return lift_jacobian(Coords::Zero()).transpose();
  }
  /// ∂lift/∂c: the identity with the axis's row inserted, zero.
  Eigen::Matrix<double, kStateDim, kStateDim - 1> lift_jacobian(const Coords& /*c*/) const {
    Eigen::Matrix<double, kStateDim, kStateDim - 1> d =
        Eigen::Matrix<double, kStateDim, kStateDim - 1>::Zero();
    for (int i = 0, k = 0; i < kStateDim; ++i) {
      if (i != axis) d(i, k++) = 1;
    }
    return d;
  }
};

}  // namespace gaitlab::analysis
