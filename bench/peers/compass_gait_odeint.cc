// Peer: the compass gait walked with Boost.Odeint's dense-output Dormand–Prince 5(4) at
// tolerance 1e-10, heel strike found by bisection on the dense output to 1e-10 s, the same
// equations of motion and impact map (gaitlab::models::CompassGait). No event detection exists
// in Odeint, so this loop is what a careful user writes by hand.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include <boost/numeric/odeint.hpp>

#include "gaitlab/models/compass_gait/compass_gait.h"

/// Defined in bench/compass_gait_bench.cc: the 1e-13 reference time of the n-th heel strike.
double compass_gait_reference_strike_time(int steps);

namespace {

using gaitlab::models::CompassGait;
using OdeState = std::array<double, 5>;
namespace odeint = boost::numeric::odeint;

CompassGait::State to_model(const OdeState& s) {
  return CompassGait::State(s[0], s[1], s[2], s[3], s[4]);
}

struct Walk {
  int taken = 0;
  std::int64_t integrator_steps = 0;  // accepted steps (Odeint retries rejected ones inside)
  double t = 0;                       // time of the last heel strike [s]
};

// Walks `steps` heel strikes.
Walk walk_odeint(const CompassGait& walker, OdeState x, int steps) {
  auto rhs = [&](const OdeState& s, OdeState& ds, double t) {
    const auto d = walker.derivative(t, to_model(s));
    for (int i = 0; i < 5; ++i) ds[i] = d[i];
  };
  auto guard = [&](const OdeState& s) {
    return walker.guards(0, to_model(s))[CompassGait::kHeelStrike];
  };
  auto stepper = odeint::make_dense_output(1e-10, 1e-10, odeint::runge_kutta_dopri5<OdeState>());
  double t = 0;
  stepper.initialize(x, t, 1e-3);
  Walk w;
  int& taken = w.taken;
  double g_prev = guard(x);
  OdeState probe;
  while (taken < steps) {
    const auto [t0, t1] = stepper.do_step(rhs);
    ++w.integrator_steps;
    const double g1 = guard(stepper.current_state());
    if (!(g_prev < 0 && g1 >= 0)) {
      g_prev = g1;
      continue;
    }
    double lo = t0, hi = t1;  // bisection for the rising crossing to 1e-10 s
    while (hi - lo > 1e-10) {
      const double mid = 0.5 * (lo + hi);
      stepper.calc_state(mid, probe);
      (guard(probe) < 0 ? lo : hi) = mid;
    }
    stepper.calc_state(hi, probe);
    const auto after = walker.impact(to_model(probe));
    for (int i = 0; i < 5; ++i) x[i] = after[i];
    t = hi;
    stepper.initialize(x, t, 1e-3);
    g_prev = guard(x);
    ++taken;
    if (after.stance_rate() <= 0) break;  // fell backward: not expected from the gait
  }
  w.t = t;
  return w;
}

void BM_CompassGaitSteps_Odeint(benchmark::State& state) {
  const CompassGait walker;
  const int steps = static_cast<int>(state.range(0));
  const double th = -0.218669;
  const OdeState x0{th, 2 * walker.p.slope - th, 1.092384, 0.377374, 0.0};
  std::int64_t done = 0, integrator_steps = 0;
  double last_time = 0;
  for (auto _ : state) {
    const Walk w = walk_odeint(walker, x0, steps);
    if (w.taken != steps) state.SkipWithError("did not walk");
    done += w.taken;
    integrator_steps += w.integrator_steps;
    last_time = w.t;
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(done), benchmark::Counter::kIsRate);
  state.counters["accepted_steps_per_step"] = static_cast<double>(integrator_steps) / done;
  state.counters["strike_time_error"] =
      std::abs(last_time - compass_gait_reference_strike_time(steps));
}
BENCHMARK(BM_CompassGaitSteps_Odeint)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace
