// The C++ side of bench/python/python_overhead.py: the same work the Python script does through
// the bindings, timed in plain C++ (one JSON object on stdout).
//   10⁴ compass-gait step-map evaluations at points fp + 0.05·(sin 1.1i, sin 2.3i, sin 3.7i)
//   the hopper's mean cost over 20 drops (seed 1) of 8 weight vectors
//   w_jk = 0.01·(((31j + 17k) mod 101)/50 − 1) (exact in both languages, unlike a sine)
// at 1 and 2 threads (parallel_for over evaluations, as the bindings and SampledObjective do),
// each the best of `repeats` (argv[1], default 3) runs, as the Python side times them; the sum of
// the row means is printed to check that Python's cost_batch computed the same numbers.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/models/compass_gait/step_map.h"
#include "gaitlab/models/hopper/task.h"
#include "gaitlab/parallel/parallel_for.h"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
  using namespace gaitlab;
  const models::CompassGait walker;
  sim::SimulationOptions o;
  o.t_final = 3.0;
  const analysis::CompassGaitMap map(walker, analysis::CompassGaitSection(walker), o);
  const auto fp = analysis::find_fixed_point(map, Eigen::Vector3d(-0.22, 1.09, 0.38));
  constexpr int kPoints = 10000;
  std::vector<Eigen::Vector3d> points(kPoints);
  for (int i = 0; i < kPoints; ++i) {
    points[i] =
        fp.x + 0.05 * Eigen::Vector3d(std::sin(1.1 * i), std::sin(2.3 * i), std::sin(3.7 * i));
  }
  std::printf("{");
  for (int threads : {1, 2}) {
    std::vector<analysis::MapResult<3>> out(kPoints);
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      parallel::parallel_for(kPoints, threads, [&](std::size_t i) { out[i] = map(points[i]); });
      best = std::min(best, seconds_since(t0));
    }
    std::printf("\"compass_map_10k_s_%d\": %.6f, ", threads, best);
  }
  const experiments::HopperTask task;
  const auto drops = task.sample_initial_conditions(20, 1);
  const std::size_t n = task.parameter_count();
  std::vector<std::vector<double>> W(8, std::vector<double>(n));
  for (std::size_t j = 0; j < W.size(); ++j) {
    for (std::size_t k = 0; k < n; ++k)
      W[j][k] = 0.01 * (static_cast<double>((31 * j + 17 * k) % 101) / 50.0 - 1.0);
  }
  for (int threads : {1, 2}) {
    std::vector<double> costs(W.size() * drops.size());
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      parallel::parallel_for(costs.size(), threads, [&](std::size_t k) {
        costs[k] = task.rollout(W[k / drops.size()], drops[k % drops.size()]).cost;
      });
      best = std::min(best, seconds_since(t0));
    }
    double sum = 0;  // of the row means, each summed in drop order (as cost_batch does)
    for (std::size_t j = 0; j < W.size(); ++j) {
      double s = 0;
      for (std::size_t k = 0; k < drops.size(); ++k) s += costs[j * drops.size() + k];
      sum += s / static_cast<double>(drops.size());
    }
    std::printf("\"hopper_cost_batch_s_%d\": %.6f, \"hopper_cost_sum_%d\": %.17g%s", threads, best,
                threads, sum, threads == 1 ? ", " : "");
  }
  std::printf("}\n");
  return 0;
}
