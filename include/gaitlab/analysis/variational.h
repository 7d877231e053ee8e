#pragma once
/// Jacobians of a model's flow and of its return map (thesis 3.4's Floquet multipliers) by
/// integrating the variational equations alongside the state, instead of differencing whole
/// simulations (fixed_point.h's jacobian()).
///
/// Between events the sensitivity Φ(t) = ∂x(t)/∂x0 obeys Φ' = (∂f/∂x) Φ, Φ(t0) = I. At each
/// reset Φ jumps by the saltation matrix, Φ⁺ = S Φ⁻ (saltation.h), and the gradient of that
/// event's time, τΦ⁻, is kept. At the end of a run:
///  - at a fixed final time, the Jacobian is Φ;
///  - just after the reset that stops a run (sim::GuardStop), it is Φ + f⁺ (τΦ⁻): the end
///    time moves with x0;
///  - on a stop surface s(t, x) = 0 (sim::SurfaceStop), it is (I + f τ_s) Φ with
///    τ_s = −(∂s/∂x) / ((∂s/∂x) f + ∂s/∂t), the projection along the flow onto the surface.
/// The return map's Jacobian in section coordinates is then
/// DP = ∂project/∂x · (that Jacobian) · ∂lift/∂c.
///
/// The augmented state (x, Φ, τΦ⁻) is one fixed-size Eigen vector of N + N² + N components,
/// integrated by the ordinary simulator with its error control, event location and resets:
/// allocation-free. Accuracy: with analytic partials (model_derivatives.h) the Jacobian is
/// as accurate as the integration, ~rtol relative; with central-difference partials each
/// partial carries ~4e-11 relative error, and DP typically ~1e-9–1e-10. Cost per stage: one
/// f and one ∂f/∂x (2N + 1 evaluations of f when differenced) and an N × N product; the
/// error control also sees Φ, which may take more steps than the state alone.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "gaitlab/analysis/model_derivatives.h"
#include "gaitlab/analysis/poincare_section.h"
#include "gaitlab/analysis/return_map.h"
#include "gaitlab/analysis/saltation.h"
#include "gaitlab/sim/hybrid_model.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::analysis {

namespace detail {

/// The guard directions of the augmented model: those of M if it is hybrid, none otherwise.
template <class M, bool = sim::HybridModel<M>>
struct VariationalGuards {};
template <class M>
struct VariationalGuards<M, true> {
  static constexpr auto kGuardDirections = M::kGuardDirections;
};

}  // namespace detail

/// A model augmented with its variational equations: state (x, vec Φ, τΦ⁻), x' = f(t, x),
/// Φ' = (∂f/∂x) Φ, and at each reset x ← R(x), Φ ← S Φ, τΦ⁻ ← τ Φ (see the file comment).
/// A HybridModel when M is one (same guards and directions), else a ContinuousModel.
template <sim::ContinuousModel M>
struct VariationalModel : detail::VariationalGuards<M> {
  using BaseState = typename M::State;
  static constexpr int N = sim::kStateDim<BaseState>;
  using Matrix = StateMatrix<BaseState>;
  using Row = StateRow<BaseState>;
  using State = Eigen::Matrix<double, N + N * N + N, 1>;

  M model;

  /// The augmented state at x with Φ = I and τΦ⁻ = 0.
  static State initial(const BaseState& x) {
    State z;
    z.template head<N>() = x;
    sensitivity(z).setIdentity();
    z.template tail<N>().setZero();
    return z;
  }
  static BaseState state(const State& z) { return BaseState(z.template head<N>()); }
  /// Φ, stored column-major after x.
  static Eigen::Map<const Matrix> sensitivity(const State& z) {
    return Eigen::Map<const Matrix>(z.data() + N);
  }
  static Eigen::Map<Matrix> sensitivity(State& z) { return Eigen::Map<Matrix>(z.data() + N); }
  /// τΦ⁻ of the latest event, ∂t_event/∂x0 [time/state] (zero before the first event).
  static Row event_time_gradient(const State& z) { return z.template tail<N>().transpose(); }

  State derivative(double t, const State& z) const {
    const BaseState x = state(z);
    State dz;
    dz.template head<N>() = model.derivative(t, x);
    Eigen::Map<Matrix>(dz.data() + N) = state_jacobian(model, t, x) * sensitivity(z);
    dz.template tail<N>().setZero();
    return dz;
  }

  std::array<double, sim::guard_count<M>()> guards(
      double t, const State& z) const requires sim::HybridModel<M> {
    return model.guards(t, state(z));
  }

  /// The model's reset with the saltation jump of Φ; a terminating reset leaves Φ as it is.
  sim::Reset<State> reset(int guard, double t, const State& z) const requires sim::HybridModel<M> {
    const BaseState x = state(z);
    const sim::Reset<BaseState> r = model.reset(guard, t, x);
    sim::Reset<State> out{z, r.action};
    out.state.template head<N>() = r.state;
    if (r.action != sim::ResetAction::kContinue) return out;
    const Saltation<BaseState> s = saltation(model, guard, t, x, BaseState(r.state));
    const Matrix phi = sensitivity(z);
    sensitivity(out.state) = s.matrix * phi;
    out.state.template tail<N>() = (s.time_gradient * phi).transpose();
    return out;
  }
};

/// The end of a run with its sensitivities: how it ended, where, and the Jacobians of the end
/// state and end time with respect to x0 (see the file comment for which end).
template <class State>
struct FlowJacobian {
  sim::Status status = sim::Status::kReachedFinalTime;
  double t = 0;                                              // end time [time]
  State x;                                                   // end state
  StateMatrix<State> jacobian = StateMatrix<State>::Zero();  // ∂x_end/∂x0
  StateRow<State> time_gradient = StateRow<State>::Zero();   // ∂t_end/∂x0 (0 at a fixed end)
  std::int64_t events = 0;
};

namespace detail {

template <class T>
struct IsGuardStop : std::false_type {};
template <>
struct IsGuardStop<sim::GuardStop> : std::true_type {};

}  // namespace detail

/// Simulates `model` from (t0, x0) as sim::simulate would (same options and stop; no samples
/// or event log are kept) with the variational equations, and returns the end state with
/// ∂x_end/∂x0 and ∂t_end/∂x0. The run must end normally for the Jacobians to mean anything.
/// A SurfaceStop's surface may also provide gradient(t, x) (model_derivatives.h).
template <sim::ContinuousModel M, class Stop = sim::NoStop>
FlowJacobian<typename M::State> flow_jacobian(const M& model, const typename M::State& x0,
                                              double t0, const sim::SimulationOptions& options,
                                              const Stop& stop = {}) {
  using State = typename M::State;
  using V = VariationalModel<M>;
  using Vector = Eigen::Matrix<double, V::N, 1>;
  const V augmented{{}, model};
  sim::SimulationOptions o = options;
  o.sampling = sim::Sampling::kNone;
  o.record_events = false;
  FlowJacobian<State> out;
  sim::SimulationResult<typename V::State> run;
  if constexpr (sim::detail::IsSurfaceStop<Stop>::value) {
    auto surface = [&stop](double t, const typename V::State& z) {
      return static_cast<double>(stop.surface(t, V::state(z)));
    };
    run = sim::simulate(augmented, V::initial(x0), t0, o,
                        sim::SurfaceStop<decltype(surface)>{surface, stop.direction, stop.count});
  } else {
    run = sim::simulate(augmented, V::initial(x0), t0, o, stop);
  }
  out.status = run.status;
  out.t = run.t;
  out.x = V::state(run.x);
  out.events = run.event_count;
  const StateMatrix<State> phi = V::sensitivity(run.x);
  out.jacobian = phi;
  if (run.status != sim::Status::kStopConditionMet) return out;
  if constexpr (sim::detail::IsSurfaceStop<Stop>::value) {
    // On the surface: the end time moves by τ_s Φ δx0 along the flow.
    const Vector f = model.derivative(out.t, out.x);
    const StateRow<State> ds = surface_gradient<State>(stop.surface, out.t, out.x);
    const double rate =
        (ds * f).value() + surface_time_derivative<State>(stop.surface, out.t, out.x);
    out.time_gradient = -(ds * phi) / rate;
    out.jacobian += f * out.time_gradient;
  } else if constexpr (detail::IsGuardStop<Stop>::value) {
    // Just after the stopping reset: its time moves by τΦ⁻ δx0, and the state with it along f⁺.
    const Vector f = model.derivative(out.t, out.x);
    out.time_gradient = V::event_time_gradient(run.x);
    out.jacobian += f * out.time_gradient;
  }
  return out;
}

/// One application of a return map with its Jacobian in section coordinates (see
/// step_map_jacobian): the map's MapResult fields and DP, ∂period/∂c.
template <int K>
struct StepJacobian {
  bool returned = false;
  Eigen::Matrix<double, K, 1> next = Eigen::Matrix<double, K, 1>::Zero();
  double period = 0;  // [time]
  sim::Status status = sim::Status::kReachedFinalTime;
  Eigen::Matrix<double, K, K> jacobian = Eigen::Matrix<double, K, K>::Zero();  // DP = ∂next/∂c
  Eigen::Matrix<double, 1, K> period_gradient = Eigen::Matrix<double, 1, K>::Zero();  // [time]
};

/// The return map r(c) of `map` (return_map.h) with its Jacobian DP = ∂project/∂x · ∂x_end/∂x0
/// · ∂lift/∂c from the variational equations, simulated with the map's own options. Where the
/// map does not return, `returned` is false and the Jacobian is zero. `next` and `period`
/// agree with map(c) to the integration tolerance, not bit for bit: the error control also
/// sees Φ, so the steps differ.
template <sim::ContinuousModel M, Section<typename M::State> S>
StepJacobian<ReturnMap<M, S>::kDim> step_map_jacobian(const ReturnMap<M, S>& map,
                                                      const typename S::Coords& c) {
  using State = typename M::State;
  const S& section = map.section();
  const State x0 = section.lift(c);
  FlowJacobian<State> run;
  if constexpr (S::kKind == SectionKind::kSurface) {
    // The section as a stop surface, forwarding its gradient when it has one.
    struct Surface {
      const S* s;
      double operator()(double t, const State& x) const { return s->value(t, x); }
      StateRow<State> gradient(double t, const State& x) const {
        return surface_gradient<State>(*s, t, x);
      }
    };
    run = flow_jacobian(map.model(), x0, 0.0, map.options(),
                        sim::SurfaceStop<Surface>{Surface{&section}, section.direction, 1});
  } else {
    run = flow_jacobian(map.model(), x0, 0.0, map.options(), sim::GuardStop{section.guard, 1});
  }
  StepJacobian<ReturnMap<M, S>::kDim> r;
  r.status = run.status;
  r.period = run.t;
  r.returned = run.status == sim::Status::kStopConditionMet;
  if (!r.returned) return r;
  r.next = section.project(run.x);
  const auto lift = lift_jacobian<State>(section, c);
  r.jacobian = project_jacobian<State>(section, run.x) * run.jacobian * lift;
  r.period_gradient = run.time_gradient * lift;
  return r;
}

/// A ReturnMap whose jacobian(c) is the variational one (step_map_jacobian), so that
/// find_fixed_point and fixed_point.h's jacobian() use it instead of finite differences
/// (HasExactJacobian). Where the map does not return, the Jacobian is NaN.
template <sim::ContinuousModel M, Section<typename M::State> S>
class VariationalReturnMap {
 public:
  using Coords = typename S::Coords;
  static constexpr int kDim = Coords::RowsAtCompileTime;
  using Jacobian = Eigen::Matrix<double, kDim, kDim>;

  explicit VariationalReturnMap(ReturnMap<M, S> map) : map_(std::move(map)) {}

  MapResult<kDim> operator()(const Coords& c) const { return map_(c); }
  Jacobian jacobian(const Coords& c) const {
    const auto r = step_map_jacobian(map_, c);
    return r.returned ? r.jacobian : Jacobian::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  const ReturnMap<M, S>& map() const { return map_; }

 private:
  ReturnMap<M, S> map_;
};

}  // namespace gaitlab::analysis
