// Issue 6 (robot half): simulated seconds per CPU second ("× real time") of Toddler with its
// ankle servos on one core — through gaitlab's Environment (control loop at ~100 Hz with
// irregular intervals, sensor noise, D(t), crossing detection, a controller) and as raw
// mj_step on the same compiled model (our overhead over MuJoCo); the passive walker beside.
// `mujoco-testspeed` on the MJCF from `gaitlab model toddler` is the outside reference.
#include <benchmark/benchmark.h>

#include "gaitlab/models/toddler/controllers.h"
#include "gaitlab/models/toddler/environment.h"

namespace {

using namespace gaitlab;
using models::walker3d::Environment;
using models::walker3d::EnvironmentOptions;

constexpr double kSeconds = 10;  // simulated per iteration [s]

// Toddler walking down 0.03 rad; range(0) = noslip iterations (the model's default is 10),
// range(1) = 1 with a small feed-forward oscillator in the loop, 0 with the servos at zero;
// range(2) = 1 with the hobby-servo model (hobby_servo.h) in place of MuJoCo's PD actuator.
void BM_ToddlerEnvironment(benchmark::State& state) {
  auto p = models::walker3d::toddler();
  p.noslip_iterations = static_cast<int>(state.range(0));
  if (state.range(2)) p.servo_model = models::walker3d::ServoModel::hobby;
  EnvironmentOptions o;
  o.disturbance_torque = 0.01;
  Environment env(p, o, 1);
  control::FeedForwardController ff({0.02, 0.9, 0});
  for (auto _ : state) {
    env.reset(0.1);
    benchmark::DoNotOptimize(env.run(kSeconds, state.range(1) ? &ff : nullptr));
  }
  state.counters["x_real_time"] =
      benchmark::Counter(kSeconds * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ToddlerEnvironment)
    ->Args({10, 0, 0})
    ->Args({10, 1, 0})
    ->Args({0, 0, 0})
    ->Args({10, 1, 1})
    ->Unit(benchmark::kMillisecond);

// The same model, servos holding zero, raw mj_step only.
void BM_ToddlerRawMujoco(benchmark::State& state) {
  auto p = models::walker3d::toddler();
  p.noslip_iterations = static_cast<int>(state.range(0));
  models::walker3d::Walker w(p);
  const long steps = static_cast<long>(kSeconds / p.timestep);
  for (auto _ : state) {
    w.reset(0.1);
    mjData* d = w.data().get();
    for (long k = 0; k < steps; ++k) mj_step(w.model().get(), d);
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  state.counters["x_real_time"] =
      benchmark::Counter(kSeconds * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ToddlerRawMujoco)->Arg(10)->Arg(0)->Unit(benchmark::kMillisecond);

// The passive walker of 4.5 (7 DOF + arms, no servos) down 0.027 rad through Environment.
void BM_PassiveWalkerEnvironment(benchmark::State& state) {
  const auto p = models::walker3d::passive_walker();
  EnvironmentOptions o;
  Environment env(p, o, 1);
  for (auto _ : state) {
    env.reset(0.1);
    benchmark::DoNotOptimize(env.run(kSeconds, nullptr));
  }
  state.counters["x_real_time"] =
      benchmark::Counter(kSeconds * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PassiveWalkerEnvironment)->Unit(benchmark::kMillisecond);

}  // namespace
