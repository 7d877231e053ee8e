// A basin sweep (thesis Figs. 4-4, 6-4) of the Van der Pol limit cycle on 1 and 2 threads:
// 500 × 500 initial conditions (x, ẋ) in [-3, 3]², each simulated to its first rising
// crossing of x = 0 and then mapped twice more; a point is in the basin (label 0) when its
// third return velocity is within 0.1 of the fixed point. Deterministic and cheap per point;
// the measured quantity is the thread speed-up. GAITLAB_BENCH_QUICK=1 sweeps 100 × 100.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include <benchmark/benchmark.h>

#include "gaitlab/analysis/basin.h"
#include "gaitlab/analysis/poincare_section.h"
#include "gaitlab/analysis/return_map.h"
#include "gaitlab/models/van_der_pol/van_der_pol.h"
#include "vdp_setup.h"

namespace gaitlab::bench {
namespace {

using models::VanDerPol;
using State = VanDerPol::State;

int grid_side() {
  const char* quick = std::getenv("GAITLAB_BENCH_QUICK");
  return quick && *quick && std::strcmp(quick, "0") != 0 ? 100 : 500;
}

void BM_BasinSweepVdp(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const int side = grid_side();
  sim::SimulationOptions o;
  o.t_final = kMaxReturnTime;
  o.integrator.rtol = kTolerance;
  o.integrator.atol = kTolerance;
  o.events.time_tolerance = kTolerance;
  const analysis::ReturnMap map(
      VanDerPol({kMu}), analysis::HyperplaneSection<State>{0, 0.0, sim::Crossing::kRising}, o);
  const auto classify = [&map](const Eigen::VectorXd& p) {
    auto r = map.from_state(State(p[0], p[1]));
    for (int k = 1; k < 3 && r.returned; ++k) r = map(r.next);
    if (!r.returned) return analysis::kDidNotReturn;
    return std::abs(r.next[0] - kFixedPointVelocity) <= 0.1 ? 0 : analysis::kUndecided;
  };
  const analysis::Grid grid{{{-3, 3, side}, {-3, 3, side}}};

  // CPU time of the whole process (every thread) against wall time: the share of `threads`
  // cores the sweep actually got, so a run on a busy machine shows itself.
  const auto process_cpu = [] {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  double in_basin = 0, cpu = 0, wall = 0;
  for (auto _ : state) {
    const double cpu0 = process_cpu();
    const auto wall0 = std::chrono::steady_clock::now();
    const analysis::BasinResult result = analysis::basin_sweep(grid, classify, threads);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    cpu += process_cpu() - cpu0;
    in_basin = result.fraction(0);
    benchmark::DoNotOptimize(result.labels.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(grid.size()));
  state.counters["points"] = static_cast<double>(grid.size());
  state.counters["fraction_in_basin"] = in_basin;
  state.counters["sweep_threads"] = threads;
  state.counters["core_share"] = wall > 0 ? cpu / (wall * threads) : 0;
}
BENCHMARK(BM_BasinSweepVdp)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gaitlab::bench
