#pragma once
/// The saltation matrix: how a perturbation of the state jumps through a guard-triggered
/// reset (Aizerman & Gantmacher 1958; Hiskens & Pai 2000, eq. 14; Burden, Revzen et al.'s
/// saltation-matrix tutorial). With f⁻ = f(t, x⁻), x⁺ = R(t, x⁻), f⁺ = f(t, x⁺) and g the
/// guard that fired at (t, x⁻),
///
///   S = ∂R/∂x + (f⁺ − ∂R/∂x f⁻ − ∂R/∂t) (∂g/∂x) / ((∂g/∂x) f⁻ + ∂g/∂t),
///
/// so that a perturbation δx⁻ just before the nominal event time becomes S δx⁻ just after
/// it (both at the same, nominal, time), and the event time itself moves by
///
///   δt = τ δx⁻,   τ = −(∂g/∂x) / ((∂g/∂x) f⁻ + ∂g/∂t).
///
/// The perturbation of the post-reset state at its own (moved) event time is then
/// (S + f⁺ τ) δx⁻. Both need transversality, (∂g/∂x) f⁻ + ∂g/∂t ≠ 0: at a grazing impact the
/// step map is not differentiable and S grows without bound.
#include <Eigen/Core>

#include "gaitlab/analysis/model_derivatives.h"
#include "gaitlab/sim/hybrid_model.h"

namespace gaitlab::analysis {

/// The saltation matrix S and the event time's gradient τ of one event (see the file
/// comment), with the guard's rate of change along the flow (its transversality).
template <class State>
struct Saltation {
  StateMatrix<State> matrix;      // S: fixed-time δx⁻ ↦ δx⁺
  StateRow<State> time_gradient;  // τ = ∂t_event/∂x⁻ [time/state]
  double guard_rate = 0;  // (∂g/∂x) f⁻ + ∂g/∂t [1/time], nonzero for a transversal event
};

/// The saltation of guard `guard`'s reset at (t, x⁻) with x⁺ = reset(guard, t, x⁻).state,
/// from the model's partial derivatives (model_derivatives.h: analytic or central
/// differences). x⁻ should be on the guard; it need not be exactly there, the error in S is
/// of the order of the distance.
template <sim::HybridModel M>
Saltation<typename M::State> saltation(const M& m, int guard, double t,
                                       const typename M::State& x_minus,
                                       const typename M::State& x_plus) {
  using State = typename M::State;
  using Vector = Eigen::Matrix<double, sim::kStateDim<State>, 1>;
  const Vector f_minus = m.derivative(t, x_minus);
  const Vector f_plus = m.derivative(t, x_plus);
  const StateMatrix<State> dr = reset_jacobian(m, guard, t, x_minus);
  const Vector dr_dt = reset_time_derivative(m, guard, t, x_minus);
  const StateRow<State> dg = guard_gradient(m, guard, t, x_minus);
  Saltation<State> s;
  s.guard_rate = (dg * f_minus).value() + guard_time_derivative(m, guard, t, x_minus);
  s.time_gradient = -dg / s.guard_rate;
  s.matrix = dr - (f_plus - dr * f_minus - dr_dt) * s.time_gradient;
  return s;
}

/// The saltation at (t, x⁻) with the reset evaluated here.
template <sim::HybridModel M>
Saltation<typename M::State> saltation(const M& m, int guard, double t,
                                       const typename M::State& x_minus) {
  return saltation(m, guard, t, x_minus, typename M::State(m.reset(guard, t, x_minus).state));
}

}  // namespace gaitlab::analysis
