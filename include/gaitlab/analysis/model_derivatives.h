#pragma once
/// First partial derivatives of a model's dynamics, guards and resets, and of a Poincaré
/// section's surface, projection and lift: what the variational equations (variational.h)
/// and the saltation matrix (saltation.h) need.
///
/// Each comes from an optional method when the model or section has one (analytic, exact to
/// rounding), else from central differences:
///
///   model.jacobian(t, x)              ∂f/∂x, N × N
///   model.guard_gradient(i, t, x)     ∂g_i/∂x, 1 × N
///   model.reset_jacobian(i, t, x)     ∂R_i/∂x, N × N
///   section.gradient(t, x)            ∂s/∂x, 1 × N (a surface section or stop surface)
///   section.project_jacobian(x)       ∂project/∂x, K × N
///   section.lift_jacobian(c)          ∂lift/∂c, N × K
///
/// Central differences use the step h_j = ε^(1/3)·max(1, |x_j|) ≈ 6.1e-6·max(1, |x_j|) (ε the
/// double's epsilon), which balances the truncation error h²|F'''|/6 against the rounding
/// error ε|F|/h: for a function and state of order one each partial has an error of about
/// ε^(2/3) ≈ 4e-11 relative, i.e. about 10 significant digits (fewer where F''' is large
/// compared with F, more for a linear F). Time partials (∂g/∂t, ∂R/∂t, ∂s/∂t) are always
/// central differences in t with h = ε^(1/3)·max(1, |t|); they are exactly zero for a
/// function that does not read t. The differenced function must be smooth within one step
/// of the point: a guard built with min() is, near its zero, as long as the other branch
/// is not also near zero there. A reset that terminates the run at a probe point but not at
/// the point itself gives a NaN column (a branch of the reset within one step of x: give
/// such a model a reset_jacobian).
#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>

#include <Eigen/Core>

#include "gaitlab/analysis/poincare_section.h"
#include "gaitlab/sim/hybrid_model.h"
#include "gaitlab/sim/state.h"

namespace gaitlab::analysis {

/// An N × N matrix for states of type State (e.g. ∂f/∂x, a flow Jacobian).
template <class State>
using StateMatrix = Eigen::Matrix<double, sim::kStateDim<State>, sim::kStateDim<State>>;
/// A 1 × N row for states of type State (a gradient, e.g. ∂g/∂x).
template <class State>
using StateRow = Eigen::Matrix<double, 1, sim::kStateDim<State>>;

/// ε^(1/3) for doubles: the relative step of every central difference in this file.
inline constexpr double kCentralDifferenceStep = 6.0554544523933395e-06;

/// A model with an analytic ∂f/∂x: model.jacobian(t, x) -> N × N matrix.
template <class M>
concept HasStateJacobian = sim::ContinuousModel<M> &&
    requires(const M& m, double t, const typename M::State& x) {
  { m.jacobian(t, x) } -> std::convertible_to<StateMatrix<typename M::State>>;
};

/// A hybrid model with analytic guard gradients: model.guard_gradient(i, t, x) -> 1 × N.
template <class M>
concept HasGuardGradient = sim::HybridModel<M> &&
    requires(const M& m, int i, double t, const typename M::State& x) {
  { m.guard_gradient(i, t, x) } -> std::convertible_to<StateRow<typename M::State>>;
};

/// A hybrid model with analytic reset Jacobians: model.reset_jacobian(i, t, x) -> N × N.
template <class M>
concept HasResetJacobian = sim::HybridModel<M> &&
    requires(const M& m, int i, double t, const typename M::State& x) {
  { m.reset_jacobian(i, t, x) } -> std::convertible_to<StateMatrix<typename M::State>>;
};

namespace detail {

/// The central-difference step for a coordinate of value v.
inline double difference_step(double v) {
  return kCentralDifferenceStep * std::max(1.0, std::abs(v));
}

/// Central differences of fn: Eigen::Matrix<double, R, 1>(const X&) at x, one column per
/// component of x; each column divided by the step actually taken (x_j + h) − (x_j − h).
template <int R, class X, class F>
Eigen::Matrix<double, R, X::RowsAtCompileTime> central_differences(const F& fn, const X& x) {
  Eigen::Matrix<double, R, X::RowsAtCompileTime> d;
  for (int j = 0; j < X::RowsAtCompileTime; ++j) {
    const double h = difference_step(x[j]);
    X plus = x, minus = x;
    plus[j] += h;
    minus[j] -= h;
    d.col(j) = (fn(plus) - fn(minus)) / (plus[j] - minus[j]);
  }
  return d;
}

/// The central difference in time of fn: R(double t) at t (R a double or an Eigen vector;
/// evaluated here, so that no expression outlives the values it refers to).
template <class F>
auto time_difference(const F& fn, double t) {
  using R = decltype(fn(t));
  const double h = difference_step(t);
  const double plus = t + h, minus = t - h;
  return R((fn(plus) - fn(minus)) / (plus - minus));
}

}  // namespace detail

/// ∂f/∂x at (t, x) [1/time]: the model's jacobian(t, x) if it has one, else central
/// differences of derivative() (2N evaluations).
template <sim::ContinuousModel M>
StateMatrix<typename M::State> state_jacobian(const M& m, double t, const typename M::State& x) {
  using State = typename M::State;
  if constexpr (HasStateJacobian<M>) {
    return m.jacobian(t, x);
  } else {
    using Vector = Eigen::Matrix<double, sim::kStateDim<State>, 1>;
    return detail::central_differences<sim::kStateDim<State>>(
        [&](const Vector& y) { return Vector(m.derivative(t, State(y))); }, Vector(x));
  }
}

/// ∂g_i/∂x at (t, x): the model's guard_gradient if it has one, else central differences.
template <sim::HybridModel M>
StateRow<typename M::State> guard_gradient(const M& m, int i, double t,
                                           const typename M::State& x) {
  using State = typename M::State;
  if constexpr (HasGuardGradient<M>) {
    return m.guard_gradient(i, t, x);
  } else {
    using Vector = Eigen::Matrix<double, sim::kStateDim<State>, 1>;
    const auto g = [&](const Vector& y) {
      return Eigen::Matrix<double, 1, 1>(m.guards(t, State(y))[static_cast<std::size_t>(i)]);
    };
    return detail::central_differences<1>(g, Vector(x));
  }
}

/// ∂g_i/∂t at (t, x) [1/time], by a central difference in t (exactly 0 if g_i ignores t).
template <sim::HybridModel M>
double guard_time_derivative(const M& m, int i, double t, const typename M::State& x) {
  return detail::time_difference(
      [&](double s) { return m.guards(s, x)[static_cast<std::size_t>(i)]; }, t);
}

/// ∂R_i/∂x at (t, x): the model's reset_jacobian if it has one, else central differences of
/// reset(i, t, ·).state (a column is NaN where a probe terminates and x does not).
template <sim::HybridModel M>
StateMatrix<typename M::State> reset_jacobian(const M& m, int i, double t,
                                              const typename M::State& x) {
  using State = typename M::State;
  if constexpr (HasResetJacobian<M>) {
    return m.reset_jacobian(i, t, x);
  } else {
    using Vector = Eigen::Matrix<double, sim::kStateDim<State>, 1>;
    const bool continues = m.reset(i, t, x).action == sim::ResetAction::kContinue;
    const auto r = [&](const Vector& y) {
      const sim::Reset<State> out = m.reset(i, t, State(y));
      if (continues && out.action != sim::ResetAction::kContinue) {
        return Vector(Vector::Constant(std::numeric_limits<double>::quiet_NaN()));
      }
      return Vector(out.state);
    };
    return detail::central_differences<sim::kStateDim<State>>(r, Vector(x));
  }
}

/// ∂R_i/∂t at (t, x) [state/time], by a central difference in t (exactly 0 if R_i ignores t).
template <sim::HybridModel M>
typename M::State reset_time_derivative(const M& m, int i, double t, const typename M::State& x) {
  using State = typename M::State;
  return State(detail::time_difference(
      [&](double s) {
        return Eigen::Matrix<double, sim::kStateDim<State>, 1>(m.reset(i, s, x).state);
      },
      t));
}

/// A surface with an analytic gradient: surface.gradient(t, x) -> 1 × N.
template <class S, class State>
concept HasSurfaceGradient = requires(const S& s, double t, const State& x) {
  { s.gradient(t, x) } -> std::convertible_to<StateRow<State>>;
};

namespace detail {

/// The value s(t, x) of a surface: a section's value(t, x), or a callable's s(t, x) (a
/// sim::SurfaceStop's surface).
template <class State, class S>
double surface_value(const S& s, double t, const State& x) {
  if constexpr (requires { s.value(t, x); }) {
    return static_cast<double>(s.value(t, x));
  } else {
    return static_cast<double>(s(t, x));
  }
}

}  // namespace detail

/// ∂s/∂x of a surface s(t, x) = 0 (a surface section, or a callable): its gradient() if it
/// has one, else central differences of its value.
template <class State, class S>
StateRow<State> surface_gradient(const S& s, double t, const State& x) {
  if constexpr (HasSurfaceGradient<S, State>) {
    return s.gradient(t, x);
  } else {
    using Vector = Eigen::Matrix<double, sim::kStateDim<State>, 1>;
    const auto v = [&](const Vector& y) {
      return Eigen::Matrix<double, 1, 1>(detail::surface_value(s, t, State(y)));
    };
    return detail::central_differences<1>(v, Vector(x));
  }
}

/// ∂s/∂t of a surface's value [1/time], by a central difference in t.
template <class State, class S>
double surface_time_derivative(const S& s, double t, const State& x) {
  return detail::time_difference([&](double u) { return detail::surface_value(s, u, x); }, t);
}

/// A section with an analytic projection Jacobian: section.project_jacobian(x) -> K × N.
template <class S, class State>
concept HasProjectJacobian = Section<S, State> && requires(const S& s, const State& x) {
  {
    s.project_jacobian(x)
    } -> std::convertible_to<
        Eigen::Matrix<double, S::Coords::RowsAtCompileTime, sim::kStateDim<State>>>;
};

/// A section with an analytic lift Jacobian: section.lift_jacobian(c) -> N × K.
template <class S, class State>
concept HasLiftJacobian = Section<S, State> && requires(const S& s, const typename S::Coords& c) {
  {
    s.lift_jacobian(c)
    } -> std::convertible_to<
        Eigen::Matrix<double, sim::kStateDim<State>, S::Coords::RowsAtCompileTime>>;
};

/// ∂project/∂x at x (K × N): the section's project_jacobian if it has one, else central
/// differences of project().
template <class State, Section<State> S>
Eigen::Matrix<double, S::Coords::RowsAtCompileTime, sim::kStateDim<State>> project_jacobian(
    const S& s, const State& x) {
  if constexpr (HasProjectJacobian<S, State>) {
    return s.project_jacobian(x);
  } else {
    using Vector = Eigen::Matrix<double, sim::kStateDim<State>, 1>;
    using Coords = typename S::Coords;
    return detail::central_differences<Coords::RowsAtCompileTime>(
        [&](const Vector& y) { return Coords(s.project(State(y))); }, Vector(x));
  }
}

/// ∂lift/∂c at c (N × K): the section's lift_jacobian if it has one, else central
/// differences of lift().
template <class State, Section<State> S>
Eigen::Matrix<double, sim::kStateDim<State>, S::Coords::RowsAtCompileTime> lift_jacobian(
    const S& s, const typename S::Coords& c) {
  if constexpr (HasLiftJacobian<S, State>) {
    return s.lift_jacobian(c);
  } else {
    using Vector = Eigen::Matrix<double, sim::kStateDim<State>, 1>;
    using Coords = typename S::Coords;
    return detail::central_differences<sim::kStateDim<State>>(
        [&](const Coords& d) { return Vector(s.lift(d)); }, c);
  }
}

}  // namespace gaitlab::analysis
