#pragma once
// A model stripped of its analytic partial derivatives, so that the variational code
// (analysis/variational.h) falls back to central differences: for comparing the two.
#include "gaitlab/sim/hybrid_model.h"

namespace gaitlab::testing_support {

/// Forwards derivative, guards and reset of M, and none of jacobian and guard_gradient;
/// reset_jacobian only with kKeepResetJacobian (for a reset with a branch within a
/// difference step of the guard, like the compass gait's stumble test).
template <sim::HybridModel M, bool kKeepResetJacobian = false>
struct WithoutPartials {
  using State = typename M::State;
  static constexpr auto kGuardDirections = M::kGuardDirections;
  M model;

  State derivative(double t, const State& x) const { return model.derivative(t, x); }
  auto guards(double t, const State& x) const { return model.guards(t, x); }
  sim::Reset<State> reset(int i, double t, const State& x) const { return model.reset(i, t, x); }
  auto reset_jacobian(int i, double t, const State& x) const requires kKeepResetJacobian {
    return model.reset_jacobian(i, t, x);
  }
};

}  // namespace gaitlab::testing_support
