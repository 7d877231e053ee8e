// Evaluations of the hopper-search objective J(w) (thesis 6.4): one evaluation rolls out the
// hopper from every initial condition of a fixed sample of 75 drops, in parallel over the
// sample. Measured at 1 and 2 threads, at w = 0 (Raibert's controller alone) and at a small
// random w (the network active); the counter is rollouts per second. The MPI figures (1 and 2
// ranks) come from `mpirun ... gaitlab run` (bench/README.md, hopper-search section).
// GAITLAB_BENCH_QUICK=1 uses 16 drops.
#include <cstdlib>
#include <cstring>
#include <vector>

#include <benchmark/benchmark.h>

#include "gaitlab/models/hopper/task.h"
#include "gaitlab/optimization/sampled_objective.h"
#include "gaitlab/util/random.h"

namespace gaitlab::bench {
namespace {

std::size_t sample_size() {
  const char* quick = std::getenv("GAITLAB_BENCH_QUICK");
  return quick && *quick && std::strcmp(quick, "0") != 0 ? 16 : 75;
}

void BM_HopperObjective(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const bool network = state.range(1) != 0;
  const experiments::HopperTask task;
  const auto ics = task.sample_initial_conditions(sample_size(), 1);
  std::vector<double> w(task.parameter_count(), 0.0);
  if (network) {
    Rng rng(1, 0);
    for (double& x : w) x = 0.05 * rng.normal();
  }
  optimization::SampledObjective J(
      ics.size(),
      [&](std::span<const double> v, std::size_t i) { return task.rollout(v, ics[i]).cost; },
      threads);
  double cost = 0;
  for (auto _ : state) {
    cost = J(w);
    benchmark::DoNotOptimize(cost);
  }
  state.counters["rollouts_per_s"] =
      benchmark::Counter(static_cast<double>(J.simulations()), benchmark::Counter::kIsRate);
  state.counters["J"] = cost;
}
BENCHMARK(BM_HopperObjective)
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->ArgNames({"threads", "network"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace gaitlab::bench
