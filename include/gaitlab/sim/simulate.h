#pragma once
/// The hybrid simulator: integrates a model's continuous dynamics, locates guard crossings on
/// the dense output to a set time tolerance, applies resets, and reports (never crashes on)
/// Zeno chatter, step-size underflow, non-finite states and exhausted budgets.
///
/// simulate() is a template over the model, so the model's derivative inlines into the
/// stepper; the loop is allocation-free unless a trajectory or the event log is recorded.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "gaitlab/sim/dop853.h"
#include "gaitlab/sim/dopri5.h"
#include "gaitlab/sim/hybrid_model.h"
#include "gaitlab/sim/rk4.h"
#include "gaitlab/sim/root_find.h"
#include "gaitlab/sim/step_control.h"
#include "gaitlab/sim/taylor.h"

namespace gaitlab::sim {

/// The integration method.
enum class Method {
  kDormandPrince45,   // adaptive (or fixed-step) 5th order with 4th-order dense output
  kRungeKutta4,       // fixed-step 4th order with cubic Hermite dense output
  kDormandPrince853,  // adaptive (or fixed-step) 8th order (Hairer's DOP853), 7th-order dense
  kTaylor,            // Taylor series of order p from the model's jet (sim/taylor.h; models with
                      // taylor_jet only), its own step each step, dense output of full order
};

/// Each method's name, as configs ([integrator] method) and the Python package spell it.
inline constexpr std::array<std::pair<std::string_view, Method>, 4> kMethodNames{{
    {"dopri5", Method::kDormandPrince45},
    {"dop853", Method::kDormandPrince853},
    {"taylor", Method::kTaylor},
    {"rk4", Method::kRungeKutta4},
}};

/// The method called `name` in kMethodNames, or nullopt.
constexpr std::optional<Method> method_named(std::string_view name) {
  for (const auto& [n, m] : kMethodNames) {
    if (n == name) return m;
  }
  return std::nullopt;
}

/// How a run ended.
enum class Status {
  kReachedFinalTime,      // t reached options.t_final
  kStopConditionMet,      // the requested section crossing / guard occurrence happened
  kTerminatedByModel,     // a reset returned ResetAction::kTerminate (e.g. a fall)
  kZenoChatter,           // too many events in a vanishing time interval
  kStepSizeUnderflow,     // the adaptive step fell below the minimum step
  kNonFiniteState,        // the state or its derivative became NaN or infinite
  kEventBudgetExhausted,  // options.events.max_events events happened
  kStepBudgetExhausted,   // options.max_steps steps were taken
};

/// A short name for a status, e.g. "zeno-chatter".
std::string_view to_string(Status s);

/// True for the statuses that mean the run ended as asked (final time, stop, model's end).
constexpr bool is_normal_end(Status s) {
  return s == Status::kReachedFinalTime || s == Status::kStopConditionMet ||
         s == Status::kTerminatedByModel;
}

/// Integrator settings. Tolerances apply per component: |err_i| <= atol + rtol·|x_i|.
struct IntegratorOptions {
  Method method = Method::kDormandPrince45;
  bool adaptive = true;     // kRungeKutta4 cannot adapt (it has no error estimate)
  double rtol = 1e-10;      // relative tolerance, > 0
  double atol = 1e-10;      // absolute tolerance, > 0
  double initial_step = 0;  // first step [time]; 0 picks one from the dynamics (not kTaylor's)
  double max_step = std::numeric_limits<double>::infinity();  // [time]
  double min_step = 1e-14;   // adaptive steps below max(min_step, 16·eps·|t|) underflow
  double fixed_step = 1e-3;  // step of the fixed-step mode [time]
  int taylor_order = 0;      // kTaylor's order, in [2, 32]; 0 picks it from min(rtol, atol)
};

/// Event location and chatter detection.
struct EventOptions {
  double time_tolerance = 1e-10;  // width of the final bracket around each crossing [time]
  int zeno_events = 10;           // this many events within zeno_window is Zeno, in [2, 256]
  double zeno_window = 1e-6;      // [time]
  std::int64_t max_events = 10'000'000;
};

/// What a run records of its trajectory.
enum class Sampling {
  kNone,       // nothing: the fastest, for return maps and sweeps
  kEveryStep,  // each accepted step's end, plus both sides of every event
  kInterval,   // every sample_interval via dense output, plus both sides of every event
};

/// All settings of one run.
struct SimulationOptions {
  double t_final = 10;  // [time]
  IntegratorOptions integrator;
  EventOptions events;
  std::int64_t max_steps = 100'000'000;
  Sampling sampling = Sampling::kNone;
  double sample_interval = 1e-2;  // [time], for Sampling::kInterval
  bool record_events = true;      // keep the event log (cheap unless events are many)
};

/// Index used in the event log for a crossing of the stop surface rather than a model guard.
inline constexpr int kStopSurface = -1;

/// One located event: its time, which guard (or kStopSurface), the state just before and just
/// after (equal for a surface crossing, which has no reset).
template <class State>
struct EventRecord {
  double t;
  int guard;
  State before;
  State after;
};

/// A sampled trajectory: times and states, in order (times may repeat at an event).
template <class State>
struct Trajectory {
  std::vector<double> t;
  std::vector<State> x;
};

/// The outcome of a run: how it ended, where (t, x), the samples, the events, and counters.
template <class State>
struct SimulationResult {
  Status status = Status::kReachedFinalTime;
  double t = 0;
  State x;
  Trajectory<State> trajectory;
  std::vector<EventRecord<State>> events;
  std::int64_t event_count = 0;  // all events, also when the log is not recorded
  std::int64_t steps = 0;        // accepted steps
  std::int64_t rejected_steps = 0;
  std::int64_t derivative_evaluations = 0;
};

/// Run until options.t_final (or a model termination / failure).
struct NoStop {};

/// Stop at the `count`-th crossing of a surface s(t, x) = 0 in `direction`; the run ends on
/// the surface (within the event time tolerance). Used for Poincaré sections.
template <class Surface>
struct SurfaceStop {
  Surface surface;  // callable: double(double t, const State& x)
  Crossing direction = Crossing::kRising;
  int count = 1;
};
template <class Surface>
SurfaceStop(Surface, Crossing, int) -> SurfaceStop<Surface>;

/// Stop right after the reset of the `count`-th event of model guard `guard` (e.g. the
/// post-impact section of a walker).
struct GuardStop {
  int guard = 0;
  int count = 1;
};

namespace detail {

template <class T>
struct IsSurfaceStop : std::false_type {};
template <class S>
struct IsSurfaceStop<SurfaceStop<S>> : std::true_type {};

template <class Stop>
int stop_count(const Stop& stop) {
  if constexpr (IsSurfaceStop<Stop>::value) {
    return stop.count;
  } else {
    return 1;
  }
}

/// The step-size controller's constants for a stepper, Hairer's defaults for each method:
/// DOPRI5 (dopri5.f) a PI controller with beta = 0.04, err^(1/5 − 0.75·beta), the step
/// growing at most 10× and shrinking at most 5×; DOP853 (dop853.f) beta = 0, err^(1/8),
/// growing at most 6× and shrinking at most 3×. Both exponents start from 1/kOrder: both
/// error norms scale like h^kOrder (for DOP853's combined 5th/3rd-order estimate see
/// Dop853::attempt).
template <class Stepper>
struct StepControl {
  static constexpr bool kEighth = Stepper::kOrder == 8;
  static constexpr double kBeta = kEighth ? 0.0 : 0.04;
  static constexpr double kExpo = 1.0 / Stepper::kOrder - kBeta * 0.75;
  static constexpr double kMinFactor = kEighth ? 1.0 / 6 : 0.1;      // h / h_new, accepted
  static constexpr double kMaxFactor = kEighth ? 1.0 / 0.333 : 5.0;  // h / h_new
};

/// Stepper traits, false unless the stepper declares them (sim/taylor.h does): it gives each
/// step itself, from next_step(), instead of the PI controller below; its dense output is of
/// full order, so the state at an event is read from it rather than from a re-step.
template <class Stepper>
consteval bool selects_own_step() {
  if constexpr (requires { Stepper::kSelectsOwnStep; }) {
    return Stepper::kSelectsOwnStep;
  } else {
    return false;
  }
}
template <class Stepper>
consteval bool dense_is_full_order() {
  if constexpr (requires { Stepper::kDenseIsFullOrder; }) {
    return Stepper::kDenseIsFullOrder;
  } else {
    return false;
  }
}

template <ContinuousModel M, class Stepper, class Stop>
SimulationResult<typename M::State> run(const M& model, const typename M::State& x0, double t0,
                                        const SimulationOptions& opt, const Stop& stop) {
  using State = typename M::State;
  constexpr std::size_t K = guard_count<M>();
  constexpr bool kSurface = IsSurfaceStop<Stop>::value;
  constexpr bool kGuardStop = std::is_same_v<Stop, GuardStop>;
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  constexpr bool kSelfStepping = selects_own_step<Stepper>();

  SimulationResult<State> r;
  const IntegratorOptions& io = opt.integrator;
  const bool adaptive = Stepper::kHasErrorEstimate && io.adaptive;
  Stepper stepper;
  if constexpr (kSelfStepping) stepper.set_order(io.taylor_order);

  double t = t0;
  State x = x0;
  State f = model.derivative(t, x);
  r.derivative_evaluations = 1;
  auto eval_guards = [&](double tt, const State& xx) {
    if constexpr (K > 0) {
      return model.guards(tt, xx);
    } else {
      return std::array<double, 0>{};
    }
  };
  auto eval_surface = [&](double tt, const State& xx) {
    if constexpr (kSurface) {
      return static_cast<double>(stop.surface(tt, xx));
    } else {
      return 0.0;
    }
  };
  std::array<double, K> g = eval_guards(t, x);
  double s = eval_surface(t, x);
  int stop_hits = 0;

  // Ring buffer of recent event times for Zeno detection.
  std::array<double, 256> recent{};
  const int zeno_n = std::clamp(opt.events.zeno_events, 2, 256);
  std::int64_t ring_pos = 0;

  auto record = [&](double tt, const State& xx) {
    r.trajectory.t.push_back(tt);
    r.trajectory.x.push_back(xx);
  };
  double next_sample = t0;
  const bool interval_sampling = opt.sampling == Sampling::kInterval && opt.sample_interval > 0;
  if (opt.sampling != Sampling::kNone) {
    record(t, x);
    next_sample = t0 + opt.sample_interval;
  }
  // Samples on (t_begin, t_end] from the dense output of the current step.
  auto sample_dense = [&](double t_end) {
    if (!interval_sampling) return;
    while (next_sample <= t_end) {
      record(next_sample, stepper.dense(next_sample));
      next_sample += opt.sample_interval;
    }
  };
  auto finish = [&](Status status) {
    if constexpr (requires { stepper.dense_evaluations(); }) {
      r.derivative_evaluations += stepper.dense_evaluations();
    }
    r.status = status;
    r.t = t;
    r.x = x;
    return r;
  };
  if (!x.allFinite() || !f.allFinite()) return finish(Status::kNonFiniteState);

  double h;
  if (!adaptive) {
    h = io.fixed_step;
  } else if constexpr (kSelfStepping) {
    h = 0;  // every step comes from next_step(), at the top of the loop
  } else if (io.initial_step > 0) {
    h = io.initial_step;
  } else {
    // Hairer's starting step: h such that an explicit Euler step changes x by ~tol.
    const State scale = (io.atol + io.rtol * x.cwiseAbs().array()).matrix();
    const double d0 = std::sqrt((x.array() / scale.array()).square().mean());
    const double d1 = std::sqrt((f.array() / scale.array()).square().mean());
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, io.max_step);
    const State f1 = model.derivative(t + h0, State(x + h0 * f));
    ++r.derivative_evaluations;
    const double d2 = std::sqrt((((f1 - f).array() / scale.array()).square().mean())) / h0;
    const double dmax = std::max(d1, d2);
    const double h1 =
        dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 1.0 / Stepper::kOrder);
    h = std::min({100 * h0, h1, io.max_step});
  }
  constexpr double kLogErrFloor = -13.287712379549449;  // log2(1e-4), Hairer's floor of facold
  double log_err_old = kLogErrFloor;                    // PI controller memory: log2(facold)
  bool last_rejected = false;
  int nonfinite_attempts = 0;
  // The size of the last attempt if it was rejected while a model guard crossed over it, by at
  // most the event time tolerance; else 0. See the underflow check below.
  double rejected_across_guard = 0;

  while (true) {
    const double remaining = opt.t_final - t;
    if (remaining <= 16 * kEps * std::max(1.0, std::abs(t)))
      return finish(Status::kReachedFinalTime);
    if (r.steps >= opt.max_steps) return finish(Status::kStepBudgetExhausted);
    if constexpr (kSelfStepping) {
      // The step from the jet at (t, x); after a non-finite trial the shrunk step below stays.
      if (adaptive && nonfinite_attempts == 0) {
        h = stepper.next_step(model, t, x, io.rtol, io.atol);
        if (!std::isfinite(h)) return finish(Status::kNonFiniteState);
      }
    }
    bool clipped = false;
    double h_try = std::min(h, io.max_step);
    if (h_try >= remaining) {
      h_try = remaining;
      clipped = true;
    }
    // A vector field that jumps across a guard (a damper's force at contact: the hopper's
    // ground) makes every attempt that straddles the guard fail its error test, however little
    // it overshoots, so the accepted steps creep up to the guard until the step underflows.
    // When the last attempt was rejected across a guard by no more than the event tolerance,
    // that attempt already locates the crossing to the tolerance: it is taken again, accepted
    // without the error test (its error is the jump times the overshoot, below the event
    // tolerance in time), and the event fires at its end. A run that does not reach the
    // underflow takes no such step.
    bool forced = false;
    if (adaptive && h_try < std::max(io.min_step, 16 * kEps * std::abs(t)) && !clipped) {
      if (!(rejected_across_guard > 0)) return finish(Status::kStepSizeUnderflow);
      h_try = std::min(rejected_across_guard, remaining);
      forced = true;
    }
    rejected_across_guard = 0;

    const double err_sq = stepper.attempt(model, t, x, f, h_try, io.rtol, io.atol);
    r.derivative_evaluations += Stepper::kStepEvaluations;
    const State& x1 = stepper.state();
    if (!std::isfinite(err_sq) || !x1.allFinite() || !stepper.derivative().allFinite()) {
      // A non-finite trial step may only mean the step was too large; shrink a few times
      // before concluding that the solution itself is non-finite.
      ++r.rejected_steps;
      if (!adaptive || ++nonfinite_attempts > 30) return finish(Status::kNonFiniteState);
      h = h_try * 0.1;
      last_rejected = true;
      continue;
    }
    nonfinite_attempts = 0;
    // A self-stepping stepper's step has err <= 1 by its construction: nothing to control.
    if (!kSelfStepping && adaptive) {
      // PI step-size control (Hairer's DOPRI5: beta = 0.04, safety 0.9, factors [0.2, 10];
      // DOP853: see StepControl) with a dead band: a step accepted with 0.3 <= err <= 1 keeps
      // h, like Boost.Odeint's controller does, so the common case puts no arithmetic between
      // one step's error and the next step's start. Elsewhere err^0.17 / err_old^0.04 (DP5)
      // is formed in base-2 logarithms with the libm-free approximations of step_control.h.
      using Control = StepControl<Stepper>;
      constexpr double kBeta = Control::kBeta, kSafe = 0.9, kExpo = Control::kExpo;
      // The band's lower edge sits below the controller's equilibrium, err ≈ 0.9^(1/0.13)
      // ≈ 0.44 for DP5 and 0.9^8 ≈ 0.43 for DOP853, so that steady stepping mostly stays
      // inside the band.
      constexpr double kDeadBandLowSq = 0.3 * 0.3;
      if (err_sq > 1 && !forced) {
        const double log_err = 0.5 * approx_log2(err_sq);
        ++r.rejected_steps;
        if constexpr (K > 0) {
          if (h_try <= opt.events.time_tolerance) {
            const std::array<double, K> g_end = eval_guards(t + h_try, x1);
            for (std::size_t i = 0; i < K; ++i) {
              if (crosses(g[i], g_end[i], M::kGuardDirections[i])) rejected_across_guard = h_try;
            }
          }
        }
        h = h_try / std::min(Control::kMaxFactor, approx_exp2(kExpo * log_err) / kSafe);
        last_rejected = true;
        continue;
      }
      double h_new = h_try;
      if (err_sq < kDeadBandLowSq) {
        const double log_err = 0.5 * approx_log2(std::max(err_sq, 1e-300));
        const double fac = std::clamp(approx_exp2(kExpo * log_err - kBeta * log_err_old) / kSafe,
                                      Control::kMinFactor, Control::kMaxFactor);
        h_new = h_try / fac;
        log_err_old = std::max(log_err, kLogErrFloor);
      } else {
        log_err_old = -0.5;  // log2 of the dead band's middle, err ≈ 0.7
      }
      if (last_rejected) h_new = std::min(h_new, h_try);
      last_rejected = false;
      h = clipped ? std::max(h, h_new) : h_new;
    }
    ++r.steps;
    const double t1 = t + h_try;

    // Event detection at the step's end: the earliest crossing wins.
    const std::array<double, K> g1 = eval_guards(t1, x1);
    const double s1 = eval_surface(t1, x1);
    int fired = -2;  // -2: none; kStopSurface: the stop surface; >= 0: a model guard
    double t_event = t1;
    // A guard that starts the step exactly at zero (left there by a reset, or the stop
    // surface after a logged crossing) takes its starting sign from a probe one time
    // tolerance into the step, so a departure and return within one step (a ball's whole
    // flight) is still found. A model guard already past its crossing at the probe fires
    // again there: a reset that leaves the state on its own guard is chatter, and the Zeno
    // detector reports it instead of letting the state fall through the guard.
    const double probe_dt = std::min(0.5 * h_try, std::max(opt.events.time_tolerance, 1e-15));
    auto try_candidate = [&](int id, double before, double after, Crossing dir, auto&& value_at) {
      double lo = t;
      if (before == 0) {
        lo = t + probe_dt;
        before = value_at(lo, stepper.dense(lo));
        if (id != kStopSurface && crosses(-before, before, dir)) {
          if (fired == -2 || lo < t_event) {
            fired = id;
            t_event = lo;
          }
          return;
        }
      }
      if (!crosses(before, after, dir)) return;
      const RootBracket rb = locate_root([&](double tt) { return value_at(tt, stepper.dense(tt)); },
                                         lo, t1, before, after, opt.events.time_tolerance);
      if (fired == -2 || rb.t < t_event) {
        fired = id;
        t_event = rb.t;
      }
    };
    if constexpr (K > 0) {
      for (std::size_t i = 0; i < K; ++i) {
        try_candidate(static_cast<int>(i), g[i], g1[i], M::kGuardDirections[i],
                      [&](double tt, const State& xx) { return model.guards(tt, xx)[i]; });
      }
    }
    if constexpr (kSurface) {
      try_candidate(kStopSurface, s, s1, stop.direction,
                    [&](double tt, const State& xx) { return eval_surface(tt, xx); });
    }

    if (fired == -2) {
      sample_dense(t1);
      t = t1;
      x = x1;
      f = stepper.derivative();
      g = g1;
      s = s1;
      if (opt.sampling == Sampling::kEveryStep) record(t, x);
      continue;
    }

    // An event at t_event in (t, t1]: re-step exactly to it for a full-order state there.
    sample_dense(std::nextafter(t_event, t));
    State x_event = x1;
    if (t_event < t1) {
      if constexpr (dense_is_full_order<Stepper>()) {
        x_event = stepper.dense(t_event);  // what a re-step to t_event would compute
      } else {
        Stepper exact;
        exact.attempt(model, t, x, f, t_event - t, io.rtol, io.atol);
        r.derivative_evaluations += Stepper::kStepEvaluations;
        x_event = exact.state();
      }
    }
    ++r.event_count;
    recent[ring_pos % zeno_n] = t_event;
    ++ring_pos;
    const bool zeno = ring_pos >= zeno_n &&
                      t_event - recent[(ring_pos - zeno_n) % zeno_n] < opt.events.zeno_window;

    if (fired == kStopSurface) {
      if (opt.record_events) r.events.push_back({t_event, kStopSurface, x_event, x_event});
      if (++stop_hits >= stop_count(stop)) {
        t = t_event;
        x = x_event;
        if (opt.sampling != Sampling::kNone) record(t, x);
        return finish(Status::kStopConditionMet);
      }
      // Not yet the requested crossing: go on from the event, on the surface.
      t = t_event;
      x = x_event;
      f = model.derivative(t, x);
      ++r.derivative_evaluations;
      g = eval_guards(t, x);
      s = 0;  // on the surface: the crossing just logged must not fire again
      if (opt.sampling != Sampling::kNone) record(t, x);
    } else if constexpr (K > 0) {
      const Reset<State> reset = model.reset(fired, t_event, x_event);
      if (opt.record_events) r.events.push_back({t_event, fired, x_event, reset.state});
      if (opt.sampling != Sampling::kNone) {
        record(t_event, x_event);
        record(t_event, reset.state);
      }
      t = t_event;
      x = reset.state;
      if (reset.action == ResetAction::kTerminate) return finish(Status::kTerminatedByModel);
      if (!x.allFinite()) return finish(Status::kNonFiniteState);
      f = model.derivative(t, x);
      ++r.derivative_evaluations;
      g = eval_guards(t, x);
      s = eval_surface(t, x);
      if constexpr (kGuardStop) {
        if (fired == stop.guard && ++stop_hits >= stop.count) {
          return finish(Status::kStopConditionMet);
        }
      }
    }
    if (interval_sampling) next_sample = std::max(next_sample, t);
    if (zeno) return finish(Status::kZenoChatter);
    if (r.event_count >= opt.events.max_events) return finish(Status::kEventBudgetExhausted);
  }
}

}  // namespace detail

/// Simulates `model` from state x0 at time t0 under `options`, until the final time, the stop
/// condition (NoStop, SurfaceStop or GuardStop), a terminating reset, or a failure; see Status.
/// Throws std::invalid_argument for Method::kTaylor on a model without a Taylor jet
/// (TaylorModel) or with integrator.taylor_order outside {0} ∪ [2, 32].
template <ContinuousModel M, class Stop = NoStop>
SimulationResult<typename M::State> simulate(const M& model, const typename M::State& x0, double t0,
                                             const SimulationOptions& options,
                                             const Stop& stop = {}) {
  if (options.integrator.method == Method::kRungeKutta4) {
    return detail::run<M, Rk4<M>, Stop>(model, x0, t0, options, stop);
  }
  if (options.integrator.method == Method::kDormandPrince853) {
    return detail::run<M, Dop853<M>, Stop>(model, x0, t0, options, stop);
  }
  if (options.integrator.method == Method::kTaylor) {
    if constexpr (TaylorModel<M>) {
      const int p = options.integrator.taylor_order;
      if (p != 0 && (p < kMinTaylorOrder || p > kMaxTaylorOrder)) {
        throw std::invalid_argument("simulate: integrator.taylor_order = " + std::to_string(p) +
                                    " is out of range; allowed 0 (from the tolerance) or [" +
                                    std::to_string(kMinTaylorOrder) + ", " +
                                    std::to_string(kMaxTaylorOrder) + "]");
      }
      return detail::run<M, Taylor<M>, Stop>(model, x0, t0, options, stop);
    } else {
      throw std::invalid_argument(
          "simulate: integrator.method = kTaylor needs a model with a Taylor jet (taylor_jet, "
          "sim/taylor.h); this model has none");
    }
  }
  return detail::run<M, Dopri5<M>, Stop>(model, x0, t0, options, stop);
}

}  // namespace gaitlab::sim
