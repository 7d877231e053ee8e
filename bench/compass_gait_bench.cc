// Compass gait (thesis 4.2) benchmarks: steps simulated per second at tolerance 1e-10 with
// heel strike located to 1e-10 (against the Boost.Odeint peer in peers/compass_gait_odeint.cc
// and the scipy peer peers/compass_gait_scipy.py), a 400 × 400 basin slice at 1 and 2
// threads, and the 200-slope continuation of the period-one gait.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "gaitlab/analysis/basin.h"
#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/experiments/fig4_6.h"
#include "gaitlab/models/compass_gait/compass_gait.h"
#include "gaitlab/models/compass_gait/step_map.h"

namespace {

using gaitlab::analysis::CompassGaitMap;
using gaitlab::analysis::CompassGaitSection;
using gaitlab::models::CompassGait;

// The period-one gait at 3° (fixed point of the post-impact map, tests/models).
const Eigen::Vector3d kFixedPoint(-0.218669, 1.092384, 0.377374);

gaitlab::sim::SimulationOptions options_1e10() {
  gaitlab::sim::SimulationOptions o;
  o.t_final = 1e6;
  o.integrator.rtol = o.integrator.atol = 1e-10;
  o.events.time_tolerance = 1e-10;
  o.record_events = false;
  return o;
}

}  // namespace

/// Time of the `steps`-th heel strike from the 3° gait, simulated at tolerance 1e-13: the
/// reference for the accuracy counter of the step benchmarks (also the Odeint peer's).
double compass_gait_reference_strike_time(int steps) {
  const CompassGait walker;
  auto o = options_1e10();
  o.integrator.rtol = o.integrator.atol = 1e-13;
  o.events.time_tolerance = 1e-13;
  const auto run =
      gaitlab::sim::simulate(walker, CompassGaitSection(walker).lift(kFixedPoint), 0.0, o,
                             gaitlab::sim::GuardStop{CompassGait::kHeelStrike, steps});
  return run.t;
}

namespace {

// Walks range(0) heel strikes in one run from the gait at tolerance 10^−range(1) (rtol, atol
// and event time): steps per second is the figure; the counters give the integrator steps per
// walking step and the error of the last strike time against a 1e-13 reference.
void BM_CompassGaitSteps(benchmark::State& state) {
  const CompassGait walker;
  const CompassGaitSection section(walker);
  const int steps = static_cast<int>(state.range(0));
  auto o = options_1e10();
  const double tol = std::pow(10.0, -static_cast<double>(state.range(1)));
  o.integrator.rtol = o.integrator.atol = o.events.time_tolerance = tol;
  std::int64_t done = 0, integrator_steps = 0;
  double last_time = 0;
  for (auto _ : state) {
    const auto run =
        gaitlab::sim::simulate(walker, section.lift(kFixedPoint), 0.0, o,
                               gaitlab::sim::GuardStop{CompassGait::kHeelStrike, steps});
    if (run.status != gaitlab::sim::Status::kStopConditionMet) state.SkipWithError("fell");
    benchmark::DoNotOptimize(run.x);
    done += run.event_count;
    integrator_steps += run.steps;
    last_time = run.t;
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(done), benchmark::Counter::kIsRate);
  state.counters["accepted_steps_per_step"] = static_cast<double>(integrator_steps) / done;
  state.counters["strike_time_error"] =
      std::abs(last_time - compass_gait_reference_strike_time(steps));
}
BENCHMARK(BM_CompassGaitSteps)->Args({100, 10})->Args({100, 11})->Unit(benchmark::kMillisecond);

// The 400 × 400 basin slice of fig4-6 (θst = θst*, θ̇st and θ̇sw ± 1.2 rad/s, 60 steps at
// most, converged within 1e-4), on 1 and 2 threads.
void BM_CompassGaitBasin400(benchmark::State& state) {
  const CompassGait walker;
  auto o = options_1e10();
  o.t_final = 5;
  const CompassGaitMap map(walker, CompassGaitSection(walker), o);
  const auto fp = gaitlab::analysis::find_fixed_point(map, kFixedPoint, {.tolerance = 1e-9});
  const std::vector<Eigen::Vector3d> fixed{fp.x};
  const gaitlab::analysis::Grid grid{
      {gaitlab::analysis::GridAxis{fp.x[1] - 1.2, fp.x[1] + 1.2, 400},
       gaitlab::analysis::GridAxis{fp.x[2] - 1.2, fp.x[2] + 1.2, 400}}};
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto basin = gaitlab::analysis::basin_sweep(
        grid,
        [&](const Eigen::VectorXd& v) {
          return gaitlab::analysis::classify_by_iteration(map, Eigen::Vector3d(fp.x[0], v[0], v[1]),
                                                          fixed, 60, 1e-4);
        },
        threads);
    benchmark::DoNotOptimize(basin.labels.data());
    state.counters["walking_fraction"] = basin.fraction(0);
  }
}
BENCHMARK(BM_CompassGaitBasin400)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// The period-one branch over 200 slopes in [2°, 5.4°], continued from 3°.
void BM_CompassGaitContinuation200(benchmark::State& state) {
  constexpr double kDeg = std::numbers::pi / 180;
  std::vector<double> slopes(200);
  int start = 0;
  for (int k = 0; k < 200; ++k) {
    slopes[static_cast<std::size_t>(k)] = (2.0 + 3.4 * k / 199) * kDeg;
    if (std::abs(slopes[static_cast<std::size_t>(k)] - 3 * kDeg) <
        std::abs(slopes[static_cast<std::size_t>(start)] - 3 * kDeg)) {
      start = k;
    }
  }
  auto o = options_1e10();
  o.t_final = 5;
  for (auto _ : state) {
    const auto branch = gaitlab::experiments::continue_period_one(CompassGait::Params{}, slopes,
                                                                  start, kFixedPoint, o, 1e-9);
    int converged = 0;
    for (const auto& b : branch) converged += b.converged;
    state.counters["converged"] = converged;
  }
}
BENCHMARK(BM_CompassGaitContinuation200)->Iterations(3)->Unit(benchmark::kSecond);

}  // namespace
