#pragma once
/// The actuated compass gait's step-to-step map and the figures of merit of a controlled gait
/// (issue 14, item 2): cost of transport, basin volume, survival on rough terrain (a random
/// slope per step) and the largest push recovered. Written against any CompassGaitController,
/// so the passive gait (ZeroTorque) is measured by the same code as the controlled ones.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "gaitlab/analysis/basin.h"
#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/analysis/return_map.h"
#include "gaitlab/models/compass_gait/actuated.h"
#include "gaitlab/parallel/parallel_for.h"

namespace gaitlab::analysis {

/// The step-to-step map of the actuated compass gait on its post-impact section.
template <models::CompassGaitController C>
using ActuatedCompassGaitMap =
    ReturnMap<models::ActuatedCompassGait<C>, ActuatedCompassGaitSection<C>>;

/// The map of model m simulated with `options` (t_final bounds one step).
template <models::CompassGaitController C>
ActuatedCompassGaitMap<C> actuated_map(const models::ActuatedCompassGait<C>& m,
                                       const sim::SimulationOptions& options) {
  return ActuatedCompassGaitMap<C>(m, ActuatedCompassGaitSection<C>(m), options);
}

/// One step from the section point c: the mechanical cost of transport, positive actuator work
/// over weight × distance walked (horizontal) [1], and the net work [J]; NaN when c falls.
struct StepWork {
  double cost_of_transport = NAN;
  double net_work = NAN;       // [J]
  double positive_work = NAN;  // [J]
  double distance = NAN;       // horizontal [m]
};
template <models::CompassGaitController C>
StepWork step_work(const ActuatedCompassGaitMap<C>& map, const Eigen::Vector4d& c) {
  const auto& m = map.model();
  const auto run = sim::simulate(m, map.section().lift(c), 0.0, map.options(),
                                 sim::GuardStop{models::CompassGait::kHeelStrike, 1});
  StepWork w;
  if (run.status != sim::Status::kStopConditionMet) return w;
  const double weight = (m.robot.p.hip_mass + 2 * m.robot.p.leg_mass) * m.robot.p.gravity;
  w.net_work = run.x.work();
  w.positive_work = run.x.positive_work();
  w.distance = run.x.foot() * std::cos(m.robot.p.slope);
  w.cost_of_transport = w.positive_work / (weight * w.distance);
  return w;
}

/// A basin of the controlled gait: a 3-D grid of post-impact robot states (θst, θ̇st, θ̇sw)
/// with the oscillator started at phase `phase`, each walked until within `tolerance`
/// (max-norm, all four coordinates) of the gait (label 0), a fall (kDidNotReturn) or
/// max_steps (kUndecided).
struct ActuatedBasinOptions {
  Eigen::Vector3d lower{-0.6, 0.0, -2.0};  // the grid's box (CompassGaitBasinOptions's)
  Eigen::Vector3d upper{0.0, 3.0, 4.0};
  int points = 24;  // per axis, >= 2
  int max_steps = 60;
  double tolerance = 1e-2;
  double phase = 0;  // ψ at the start [steps]
};
struct ActuatedBasin {
  BasinResult result;
  double fraction = 0;  // of grid points with label 0
  double volume = 0;    // fraction × the box's volume [rad³/s²]
};
template <models::CompassGaitController C, parallel::ProcessGroup Group = parallel::SingleProcess>
ActuatedBasin actuated_basin(const ActuatedCompassGaitMap<C>& map, const Eigen::Vector4d& gait,
                             const ActuatedBasinOptions& o, int threads, const Group& group = {}) {
  Grid grid;
  for (int k = 0; k < 3; ++k) grid.axes.push_back({o.lower[k], o.upper[k], o.points});
  const std::vector<Eigen::Vector4d> attractors{gait};
  ActuatedBasin b;
  b.result = basin_sweep(
      grid,
      [&](const Eigen::VectorXd& p) {
        return classify_by_iteration(map, Eigen::Vector4d(p[0], p[1], p[2], o.phase),
                                     std::span<const Eigen::Vector4d>(attractors), o.max_steps,
                                     o.tolerance);
      },
      threads, [](std::size_t) {}, group);
  b.fraction = b.result.fraction(0);
  double box = 1;
  for (int k = 0; k < 3; ++k) box *= o.upper[k] - o.lower[k];
  b.volume = b.fraction * box;
  return b;
}

/// Walking on rough ground: every step's slope drawn from γ + σ·N(0, 1) (the ground a polyline
/// with a kink at each foothold; the controller keeps planning for the nominal γ), from the
/// gait, for `steps` steps. Returns the fraction of `trials` walks that never fell. Trial k
/// uses the seed's k-th stream, so the result is the same at any thread count; with a process
/// group of several ranks each walks its block of the trials, and every rank gets the fraction.
struct RoughGroundOptions {
  double sigma = 0.01;  // σ [rad], >= 0
  int steps = 50;
  int trials = 20;
  std::uint64_t seed = 1;
};
template <models::CompassGaitController C, parallel::ProcessGroup Group = parallel::SingleProcess>
double rough_ground_survival(const ActuatedCompassGaitMap<C>& map, const Eigen::Vector4d& gait,
                             const RoughGroundOptions& o, int threads, const Group& group = {}) {
  const auto n = static_cast<std::size_t>(o.trials);
  const parallel::Block mine = parallel::block_of(n, group.rank(), group.size());
  const auto walked = parallel::parallel_map(mine.size(), threads, [&](std::size_t i) {
    const std::size_t k = mine.begin + i;
    std::mt19937_64 rng(o.seed + 0x9E3779B97F4A7C15ULL * (k + 1));
    std::normal_distribution<double> noise(0.0, 1.0);
    const double nominal = map.model().robot.p.slope;
    double previous = nominal;  // the slope the last heel strike happened on
    Eigen::Vector4d c = gait;
    for (int n = 0; n < o.steps; ++n) {
      const double slope = std::clamp(nominal + o.sigma * noise(rng), -0.5, 0.5);
      auto model = map.model();
      model.robot = models::CompassGait([&] {
        auto p = model.robot.p;
        p.slope = slope;
        return p;
      }());
      ActuatedCompassGaitSection<C> section(model);
      section.slope = previous;
      const auto r = ActuatedCompassGaitMap<C>(model, section, map.options())(c);
      if (!r.returned) return 0;
      c = r.next;
      previous = slope;
    }
    return 1;
  });
  const std::vector<int> survived =
      group.size() == 1 ? walked : group.all_gather(std::span<const int>(walked), n);
  double total = 0;
  for (int s : survived) total += s;
  return o.trials > 0 ? total / o.trials : 0.0;
}

/// The largest horizontal impulse at the hip [N·s], applied just after heel strike at the gait,
/// from which the walker comes back to the gait within max_steps (tolerance as for basins):
/// by bisection on [0, max_impulse] in `direction` (+1 forward, −1 backward), to `resolution`.
/// The impulse P changes the rates by H⁻¹(l cos θst · P, 0) (the hip's velocity Jacobian).
struct PushOptions {
  double max_impulse = 40;   // [N·s]
  double resolution = 0.05;  // [N·s]
  int max_steps = 60;
  double tolerance = 1e-2;
};
template <models::CompassGaitController C>
double largest_push(const ActuatedCompassGaitMap<C>& map, const Eigen::Vector4d& gait,
                    double direction, const PushOptions& o) {
  const auto& robot = map.model().robot;
  const auto pushed = [&](double impulse) {
    const auto x = map.section().lift(gait);
    const auto d = robot.swing_terms(x.robot());
    const Eigen::Vector2d dq = models::CompassGait::accelerations(
        {d.h11, d.h12, d.h22, 0, 0},
        Eigen::Vector2d(robot.p.leg_length * std::cos(x.stance()) * direction * impulse, 0));
    Eigen::Vector4d c = gait;
    c[1] += dq[0];
    c[2] += dq[1];
    return c;
  };
  const std::vector<Eigen::Vector4d> attractors{gait};
  const auto recovers = [&](double impulse) {
    return classify_by_iteration(map, pushed(impulse), std::span<const Eigen::Vector4d>(attractors),
                                 o.max_steps, o.tolerance) == 0;
  };
  if (!recovers(0)) return 0;
  if (recovers(o.max_impulse)) return o.max_impulse;
  double lo = 0, hi = o.max_impulse;
  while (hi - lo > o.resolution) {
    const double mid = 0.5 * (lo + hi);
    (recovers(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace gaitlab::analysis
