#pragma once
/// The control interface every solver and learner in gaitlab is written against (thesis 2.1):
/// a plant ẋ = f(t, x, u) with fixed-size state and input, a policy u = π(t, x), and their
/// closed loop, which is itself a sim::ContinuousModel and so runs through sim::simulate and
/// every analysis unchanged.
///
///   struct Plant {
///     struct State : sim::StateVector<N> { ... };
///     using Input = Eigen::Matrix<double, M, 1>;
///     State derivative(double t, const State& x, const Input& u) const;
///     // optional: the box of admissible inputs
///     Input input_min() const;  Input input_max() const;
///   };
#include <algorithm>
#include <cmath>
#include <concepts>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gaitlab/sim/hybrid_model.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::control {

/// A continuous-time plant with fixed-size State and Input: ẋ = f(t, x, u).
template <class P>
concept ControlledModel = requires(const P& p, double t, const typename P::State& x,
                                   const typename P::Input& u) {
  typename P::State;
  typename P::Input;
  requires P::State::ColsAtCompileTime == 1 && P::State::RowsAtCompileTime > 0;
  requires P::Input::ColsAtCompileTime == 1 && P::Input::RowsAtCompileTime > 0;
  { p.derivative(t, x, u) } -> std::convertible_to<typename P::State>;
};

/// A plant that declares a box of admissible inputs [input_min(), input_max()].
template <class P>
concept InputLimited = ControlledModel<P> && requires(const P& p) {
  { p.input_min() } -> std::convertible_to<typename P::Input>;
  { p.input_max() } -> std::convertible_to<typename P::Input>;
};

/// A (deterministic) policy for plant P: u = π(t, x).
template <class Pi, class P>
concept Policy = ControlledModel<P> &&
    requires(const Pi& pi, double t, const typename P::State& x) {
  { pi(t, x) } -> std::convertible_to<typename P::Input>;
};

/// Input dimension of a plant.
template <ControlledModel P>
inline constexpr int kInputDim = P::Input::RowsAtCompileTime;

/// u clipped to the plant's input box (unchanged for a plant without limits).
template <ControlledModel P>
typename P::Input saturate(const P& plant, const typename P::Input& u) {
  if constexpr (InputLimited<P>) {
    return u.cwiseMax(plant.input_min()).cwiseMin(plant.input_max());
  } else {
    return u;
  }
}

/// The closed loop ẋ = f(t, x, sat(π(t, x))): a sim::ContinuousModel. The policy is applied
/// continuously; for a controller that runs at discrete instants use simulate_sampled().
template <ControlledModel P, Policy<P> Pi>
struct ClosedLoop {
  using State = typename P::State;
  P plant;
  Pi policy;
  State derivative(double t, const State& x) const {
    return plant.derivative(t, x, saturate(plant, typename P::Input(policy(t, x))));
  }
};
template <class P, class Pi>
ClosedLoop(P, Pi) -> ClosedLoop<P, Pi>;

/// The plant with its input held at a constant u (zero-order hold over one control interval).
template <ControlledModel P>
struct HeldInput {
  using State = typename P::State;
  P plant;
  typename P::Input u;
  State derivative(double t, const State& x) const { return plant.derivative(t, x, u); }
};

/// A sampled-data closed-loop run: times, states at the sample instants, and the inputs held
/// over each interval (inputs.size() == states.size() − 1).
template <ControlledModel P>
struct SampledRun {
  std::vector<double> t;
  std::vector<typename P::State> x;
  std::vector<typename P::Input> u;
  sim::Status status = sim::Status::kReachedFinalTime;
};

/// Runs the policy as a digital controller: at t_k = t0 + k·dt it reads x_k, applies
/// sat(π(t_k, x_k)) held constant over [t_k, t_k + dt), and integrates the plant with
/// sim::simulate (options.t_final is ignored). Stops early on a failed integration.
/// dt > 0 [time], steps >= 0.
template <ControlledModel P, Policy<P> Pi>
SampledRun<P> simulate_sampled(const P& plant, const Pi& policy, const typename P::State& x0,
                               double t0, double dt, int steps,
                               sim::SimulationOptions options = {}) {
  if (!(dt > 0) || !std::isfinite(dt)) {
    throw std::invalid_argument("simulate_sampled: dt = " + std::to_string(dt) +
                                " is out of range; allowed (0, inf)");
  }
  if (steps < 0) {
    throw std::invalid_argument("simulate_sampled: steps = " + std::to_string(steps) +
                                " is out of range; allowed [0, inf)");
  }
  SampledRun<P> run;
  run.t.reserve(static_cast<std::size_t>(steps) + 1);
  run.x.reserve(static_cast<std::size_t>(steps) + 1);
  run.u.reserve(static_cast<std::size_t>(steps));
  run.t.push_back(t0);
  run.x.push_back(x0);
  options.sampling = sim::Sampling::kNone;
  options.record_events = false;
  for (int k = 0; k < steps; ++k) {
    const double tk = t0 + k * dt;
    const typename P::Input u = saturate(plant, typename P::Input(policy(tk, run.x.back())));
    options.t_final = t0 + (k + 1) * dt;
    const auto r = sim::simulate(HeldInput<P>{plant, u}, run.x.back(), tk, options);
    run.u.push_back(u);
    if (r.status != sim::Status::kReachedFinalTime) {
      run.status = r.status;
      return run;
    }
    run.t.push_back(options.t_final);
    run.x.push_back(r.x);
  }
  return run;
}

/// One explicit fourth-order Runge–Kutta step of the plant with u held over dt: the
/// discrete-time transition x_{n+1} = F(x_n, u_n) that value iteration and the learners use.
template <ControlledModel P>
typename P::State rk4_transition(const P& plant, double t, const typename P::State& x,
                                 const typename P::Input& u, double dt) {
  using S = typename P::State;
  const S k1 = plant.derivative(t, x, u);
  const S k2 = plant.derivative(t + dt / 2, S(x + (dt / 2) * k1), u);
  const S k3 = plant.derivative(t + dt / 2, S(x + (dt / 2) * k2), u);
  const S k4 = plant.derivative(t + dt, S(x + dt * k3), u);
  return S(x + (dt / 6) * (k1 + 2 * k2 + 2 * k3 + k4));
}

}  // namespace gaitlab::control
