// Issue 4 (curved-foot half): steps of the curved-foot walker and half-periods of the frontal
// rocking simulated per second at tolerance 1e-10, one core; the Newton fixed point of the
// step map; a whole foot design (Rf and Rs for a target gait).
#include <benchmark/benchmark.h>

#include "gaitlab/models/curved_foot/foot_design.h"
#include "gaitlab/models/curved_foot/foot_surface.h"
#include "gaitlab/sim/simulate.h"

namespace {

using namespace gaitlab;

sim::SimulationOptions tolerance_1e10(double t_final) {
  sim::SimulationOptions o;
  o.t_final = t_final;
  o.integrator.rtol = o.integrator.atol = 1e-10;
  o.events.time_tolerance = 1e-10;
  o.record_events = false;
  return o;
}

void BM_CurvedFootSteps(benchmark::State& state) {
  const experiments::WalkerProperties w;
  const auto model = experiments::sagittal_model(w, 0.25, 0.027, 0.356);
  const auto gait = experiments::find_sagittal_gait(model);
  const experiments::CurvedFootStepSection section;
  const auto x0 = section.lift(gait.fixed_point.x);
  constexpr int kSteps = 100;
  const auto o = tolerance_1e10(1e9);
  for (auto _ : state) {
    const auto r =
        sim::simulate(model, x0, 0.0, o, sim::GuardStop{models::CurvedFoot::kStepGuard, kSteps});
    benchmark::DoNotOptimize(r.x);
  }
  state.counters["steps_per_s"] = benchmark::Counter(
      static_cast<double>(kSteps) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CurvedFootSteps)->Unit(benchmark::kMillisecond);

void BM_FrontalRockingImpacts(benchmark::State& state) {
  const auto model = experiments::frontal_model(experiments::WalkerProperties{}, 0.75);
  constexpr int kImpacts = 20;  // ~7 s of rocking from 0.15 rad; energy decays 3 % an impact
  const auto o = tolerance_1e10(1e9);
  for (auto _ : state) {
    const auto r = sim::simulate(model, models::FrontalPlane::State(0.15, 0.0), 0.0, o,
                                 sim::GuardStop{models::FrontalPlane::kImpactGuard, kImpacts});
    benchmark::DoNotOptimize(r.x);
  }
  state.counters["impacts_per_s"] = benchmark::Counter(
      static_cast<double>(kImpacts) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FrontalRockingImpacts)->Unit(benchmark::kMillisecond);

void BM_CurvedFootFixedPoint(benchmark::State& state) {
  const auto model =
      experiments::sagittal_model(experiments::WalkerProperties{}, 0.25, 0.027, 0.356);
  for (auto _ : state) {
    const auto g = experiments::find_sagittal_gait(model);
    benchmark::DoNotOptimize(g.step_length);
  }
}
BENCHMARK(BM_CurvedFootFixedPoint)->Unit(benchmark::kMillisecond);

void BM_DesignFeet(benchmark::State& state) {
  const experiments::WalkerProperties w;
  for (auto _ : state) {
    const auto d = experiments::design_feet(w, {.step_frequency = 1.4, .step_length = 0.065});
    benchmark::DoNotOptimize(d.rs);
  }
}
BENCHMARK(BM_DesignFeet)->Unit(benchmark::kMillisecond);

void BM_FootMesh(benchmark::State& state) {
  const models::FootSurface foot({.cells_x = 64, .cells_y = 128});
  for (auto _ : state) {
    const auto m = foot.mesh();
    benchmark::DoNotOptimize(m.triangles.data());
  }
}
BENCHMARK(BM_FootMesh)->Unit(benchmark::kMillisecond);

}  // namespace
