#pragma once
/// The model concepts every simulator, analysis and learner in gaitlab is written against.
///
/// A ContinuousModel has a fixed-size State and `State derivative(double t, const State& x)`.
/// A HybridModel adds guards (event functions) with a crossing direction, declared together
/// with their resets (impact maps):
///
///   static constexpr std::array<sim::Crossing, K> kGuardDirections{...};
///   std::array<double, K> guards(double t, const State& x) const;   // all guard values
///   sim::Reset<State> reset(int guard, double t, const State& x) const;
///
/// Guard i fires when its value crosses zero in direction kGuardDirections[i]; the simulator
/// then replaces the state by reset(i, t, x).state, or ends the run when the reset asks to.
/// Models with smooth contact (a ground spring) need no guards and are plain ContinuousModels.
#include <array>
#include <concepts>
#include <cstddef>
#include <type_traits>

#include "gaitlab/sim/state.h"

namespace gaitlab::sim {

/// Direction in which a guard's value must cross zero for its event to fire.
enum class Crossing {
  kRising,   // from negative to non-negative
  kFalling,  // from positive to non-positive
  kEither,
};

/// What the simulator does after a reset.
enum class ResetAction {
  kContinue,   // integrate on from the reset state
  kTerminate,  // end the run here (e.g. the walker fell); the run reports kTerminatedByModel
};

/// The result of a reset map: the new state, and whether to go on.
template <class State>
struct Reset {
  State state;
  ResetAction action = ResetAction::kContinue;
};

/// A system with continuous dynamics x' = f(t, x) on a fixed-size state.
template <class M>
concept ContinuousModel = requires(const M& m, double t, const typename M::State& x) {
  typename M::State;
  requires M::State::ColsAtCompileTime == 1;
  requires M::State::RowsAtCompileTime >
  0;
  { m.derivative(t, x) } -> std::convertible_to<typename M::State>;
};

/// A continuous model with guards and resets (see the file comment).
template <class M>
concept HybridModel = ContinuousModel<M> &&
    requires(const M& m, double t, const typename M::State& x, int i) {
  { M::kGuardDirections.size() } -> std::convertible_to<std::size_t>;
  { m.guards(t, x) } -> std::same_as<std::array<double, M::kGuardDirections.size()>>;
  { m.reset(i, t, x) } -> std::convertible_to<Reset<typename M::State>>;
};

/// Number of guards of a model: zero for a purely continuous one.
template <class M>
consteval std::size_t guard_count() {
  if constexpr (HybridModel<M>) {
    return M::kGuardDirections.size();
  } else {
    return 0;
  }
}

/// True when a guard value moving from `before` to `after` is a crossing in direction `d`.
/// A value that starts exactly at zero has not crossed: this keeps an event that a reset leaves
/// on its own guard from firing again at once.
constexpr bool crosses(double before, double after, Crossing d) {
  const bool rising = before < 0 && after >= 0;
  const bool falling = before > 0 && after <= 0;
  switch (d) {
    case Crossing::kRising:
      return rising;
    case Crossing::kFalling:
      return falling;
    case Crossing::kEither:
      return rising || falling;
  }
  return false;
}

}  // namespace gaitlab::sim
