// Planar hopper (thesis 6.1–6.4) benchmarks: rollouts (5 s or until a fall) from the drops of
// 6.4 per second, with w = 0 (plain Raibert) and a random small w (the 302-weight network), at
// 1 and 2 threads; fixed-step RK4 at the thesis's 1e-4 s step; and the same hopper in MuJoCo
// (peers/hopper_mujoco.cc) on one core at several steps. Accuracy counters compare each with a
// tight reference (our Dormand–Prince at 1e-10): the fraction of drops whose fall / no-fall
// outcome differs, and the mean error of the rollout's duration (the fall time) [s].
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "gaitlab/models/hopper/outputs.h"
#include "gaitlab/models/hopper/task.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/sim/simulate.h"
#include "gaitlab/util/random.h"
#include "peers/hopper_mujoco.h"

namespace {

using gaitlab::experiments::HopperInitialCondition;
using gaitlab::experiments::HopperRollout;
using gaitlab::experiments::HopperTask;
using gaitlab::experiments::HopperTaskOptions;

constexpr std::size_t kDrops = 1000;  // drops per benchmark iteration (thesis 6.4, seed 1)
constexpr std::size_t kAccuracyDrops = 200;

const std::vector<HopperInitialCondition>& drops() {
  static const auto d = HopperTask().sample_initial_conditions(kDrops, 1);
  return d;
}

// Reference outcomes of the first kAccuracyDrops drops at tolerance 1e-10.
const std::vector<HopperRollout>& reference() {
  static const auto r = [] {
    HopperTaskOptions o;
    o.tolerance = 1e-10;
    o.event_tolerance = 1e-10;
    o.max_steps = 10'000'000;
    const HopperTask t(o);
    std::vector<HopperRollout> out;
    for (std::size_t k = 0; k < kAccuracyDrops; ++k) out.push_back(t.rollout({}, drops()[k]));
    return out;
  }();
  return r;
}

template <class Outcome>
void accuracy_counters(benchmark::State& state, const std::vector<Outcome>& got) {
  const auto& ref = reference();
  double differ = 0, err = 0;
  for (std::size_t k = 0; k < kAccuracyDrops; ++k) {
    differ += got[k].fell != ref[k].fell;
    err += std::abs(got[k].duration - ref[k].duration);
  }
  state.counters["outcome_differs"] = differ / kAccuracyDrops;
  state.counters["duration_err_s"] = err / kAccuracyDrops;
}

std::vector<double> small_weights(std::size_t n) {
  gaitlab::Rng rng(7, 0);
  std::vector<double> w(n);
  for (double& v : w) v = 0.05 * rng.normal();
  return w;
}

// The weights hopper-search committed (experiments/data/hopper-weights.json): the network as
// the figures run it, whose rollouts mostly last the whole horizon.
std::vector<double> committed_weights(const HopperTask& task) {
  return gaitlab::experiments::read_hopper_weights(
             "bench", GAITLAB_SOURCE_DIR "/experiments/data/hopper-weights.json",
             task.options().network)
      .weights;
}

// range(0): threads; range(1): 0 for w = 0, 1 for a random small w (N(0, 0.05²) weights), 2 for
// the committed weights.
void BM_HopperRollouts(benchmark::State& state) {
  const HopperTask task;
  const int threads = static_cast<int>(state.range(0));
  const std::vector<double> w = state.range(1) == 2   ? committed_weights(task)
                                : state.range(1) == 1 ? small_weights(task.parameter_count())
                                                      : std::vector<double>{};
  const auto& ics = drops();
  std::vector<HopperRollout> out(ics.size());
  for (auto _ : state) {
    gaitlab::parallel::parallel_for(
        ics.size(), threads, [&](std::size_t k) { out[k] = task.rollout(w, ics[k]); }, 8);
    benchmark::DoNotOptimize(out.data());
  }
  double steps = 0, fell = 0, budget = 0;
  for (const auto& r : out) {
    steps += static_cast<double>(r.steps);
    fell += r.fell;
    budget += r.budget_hit;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(ics.size()));
  state.counters["steps_per_rollout"] = steps / ics.size();
  state.counters["fell"] = fell / ics.size();
  state.counters["budget_hits"] = budget;
  if (state.range(1) == 0) accuracy_counters(state, out);
}
BENCHMARK(BM_HopperRollouts)
    ->ArgsProduct({{1, 2}, {0, 1, 2}})
    ->ArgNames({"threads", "w"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One thread, w = 0, Dormand–Prince at tolerance 10^−range(0): the accuracy / speed trade-off.
void BM_HopperRolloutsTolerance(benchmark::State& state) {
  HopperTaskOptions o;
  o.tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
  const HopperTask task(o);
  const auto& ics = drops();
  std::vector<HopperRollout> out(kAccuracyDrops);
  for (auto _ : state) {
    for (std::size_t k = 0; k < kAccuracyDrops; ++k) out[k] = task.rollout({}, ics[k]);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(kAccuracyDrops));
  accuracy_counters(state, out);
}
BENCHMARK(BM_HopperRolloutsTolerance)
    ->DenseRange(3, 6)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Fixed-step RK4 (events still located on its dense output) at step range(0)·1e-4 s (1e-4 s is
// the step the thesis's footnote quotes), on one thread.
void BM_HopperRolloutsRk4(benchmark::State& state) {
  const double h = 1e-4 * static_cast<double>(state.range(0));
  HopperTaskOptions o;
  o.method = gaitlab::sim::Method::kRungeKutta4;
  o.fixed_step = h;
  o.max_steps = 10'000'000;
  const HopperTask task(o);
  const auto& ics = drops();
  std::vector<HopperRollout> out(kAccuracyDrops);
  for (auto _ : state) {
    for (std::size_t k = 0; k < kAccuracyDrops; ++k) out[k] = task.rollout({}, ics[k]);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(kAccuracyDrops));
  state.counters["step_s"] = h;
  accuracy_counters(state, out);
}
BENCHMARK(BM_HopperRolloutsRk4)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same hopper in MuJoCo 2.2.2 (RK4, step range(0)·1e-5 s), one core.
void BM_HopperMujoco(benchmark::State& state) {
  const HopperTask task;
  const double dt = 1e-5 * static_cast<double>(state.range(0));
  gaitlab::bench::MujocoHopper mj(task, dt);
  const auto& ics = drops();
  std::vector<gaitlab::bench::MujocoHopperRollout> out(kAccuracyDrops);
  for (auto _ : state) {
    for (std::size_t k = 0; k < kAccuracyDrops; ++k) out[k] = mj.rollout(ics[k]);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(kAccuracyDrops));
  state.counters["step_s"] = dt;
  accuracy_counters(state, out);
}
BENCHMARK(BM_HopperMujoco)
    ->Arg(10)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(300)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
