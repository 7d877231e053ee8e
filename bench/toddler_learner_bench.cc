// The Toddler learner's cost per control tick (policy evaluation with the noise, crossing and
// halt detection) and per learning update (eqs. 5.10-5.13 at a crossing), on a synthetic
// rocking estimate: what the online learner adds to each step of the MuJoCo control loop.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "gaitlab/models/toddler/actor_critic.h"

namespace {

using gaitlab::control::ToddlerLearner;
using gaitlab::control::ToddlerLearnerParams;

void BM_ToddlerLearnerTick(benchmark::State& state) {
  ToddlerLearnerParams p;
  p.reset_period = 1e12;
  ToddlerLearner learner(p);
  learner.start_trial(0, 0.8);
  const double w = 2 * std::numbers::pi * 0.8;
  double t = 0;
  std::int64_t updates = 0;
  for (auto _ : state) {
    t += 0.01;
    const auto tick = learner.tick(t, 0.15 * std::sin(w * t), 0.15 * w * std::cos(w * t));
    updates += tick.update.has_value();
    benchmark::DoNotOptimize(tick.command);
  }
  state.counters["updates"] = static_cast<double>(updates);
}
BENCHMARK(BM_ToddlerLearnerTick);

void BM_ToddlerActorCriticUpdate(benchmark::State& state) {
  gaitlab::control::ToddlerActorCritic ac({});
  double x = 0.9;
  for (auto _ : state) {
    ac.start_step(x);
    benchmark::DoNotOptimize(ac.act(0.05, x));
    x = 0.9 + 0.1 * std::sin(x * 17);
    benchmark::DoNotOptimize(ac.finish_step(x, /*terminal=*/true));
  }
}
BENCHMARK(BM_ToddlerActorCriticUpdate);

}  // namespace
