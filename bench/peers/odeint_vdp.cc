// The Boost.Odeint peer: what a strong C++ user writes for a Van der Pol return map without
// gaitlab. std::array state, a lambda right-hand side the compiler inlines, Odeint's
// dense-output Dormand–Prince 5(4) (make_dense_output), and bisection on the dense output for
// the crossing. No allocation per step; no event log.
#include "peers/odeint_vdp.h"

#include <array>
#include <cmath>
#include <limits>

#include <benchmark/benchmark.h>
#include <boost/numeric/odeint.hpp>

#include "vdp_setup.h"

namespace gaitlab::bench {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 2>;

inline OdeintReturn return_once(double mu, double v0, double tol) {
  const auto vdp = [mu](const State& s, State& ds, double /*t*/) {
    ds[0] = s[1];
    ds[1] = -mu * (s[0] * s[0] - 1) * s[1] - s[0];
  };
  auto stepper = odeint::make_dense_output(tol, tol, odeint::runge_kutta_dopri5<State>());
  // 1e-2 is about the step the 5th-order method wants at 1e-10; the controller adapts anyway.
  stepper.initialize(State{0.0, v0}, 0.0, 1e-2);
  OdeintReturn r{std::numeric_limits<double>::quiet_NaN(), 0, 0, 0};
  while (stepper.current_time() < kMaxReturnTime) {
    const auto [t0, t1] = stepper.do_step(vdp);
    ++r.steps;
    // Upward crossing of x = 0 within this step. The start, x = 0 exactly, is not "< 0", so
    // the departure from the section is not mistaken for a return.
    if (!(stepper.previous_state()[0] < 0 && stepper.current_state()[0] >= 0)) continue;
    double lo = t0, hi = t1;
    State x;
    while (hi - lo >= tol) {
      const double mid = 0.5 * (lo + hi);
      stepper.calc_state(mid, x);
      ++r.bisections;
      (x[0] < 0 ? lo : hi) = mid;
    }
    stepper.calc_state(hi, x);
    r.velocity = x[1];
    r.period = hi;
    return r;
  }
  return r;
}

void BM_OdeintVdpReturnMap(benchmark::State& state) {
  double steps = 0, bisections = 0;
  for (double v0 : kStarts) {
    const OdeintReturn r = return_once(kMu, v0, kTolerance);
    steps += r.steps;
    bisections += r.bisections;
  }
  for (auto _ : state) {
    for (double v0 : kStarts) {
      OdeintReturn r = return_once(kMu, v0, kTolerance);
      benchmark::DoNotOptimize(r);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kStarts.size()));
  const double n = kStarts.size();
  state.counters["return_velocity"] =
      return_once(kMu, kStarts[kFixedPointStart], kTolerance).velocity;
  state.counters["steps_per_return"] = steps / n;
  state.counters["dense_evals_per_return"] = bisections / n;
}
BENCHMARK(BM_OdeintVdpReturnMap)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

OdeintReturn odeint_vdp_return(double mu, double v0, double tol) {
  return return_once(mu, v0, tol);
}

}  // namespace gaitlab::bench
