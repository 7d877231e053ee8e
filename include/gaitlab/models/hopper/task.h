#pragma once
/// The hopper's policy-search task (thesis 6.3–6.4): rollouts of u = π_raibert(x) + π_w(x)
/// from the drop of 6.4, scored by C = ∫₀ᵀ (α g(x, u) − 1) dt with T the fall time or the
/// horizon (5 s), whichever comes first.
///
/// A rollout is deterministic (same weights and initial condition give the same result, bit
/// for bit, on any thread), const and thread-safe, and allocation-free in its integration
/// loop. It integrates the closed loop models::HopperLoop with Dormand–Prince 5(4) (or DOP853,
/// or fixed-step RK4: HopperTaskOptions::method), every contact, leg-stop and controller phase
/// switch located as an event; it ends at a fall, and its steps are bounded (max_steps) so
/// that contact chatter cannot make it crawl.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "gaitlab/models/hopper/closed_loop.h"
#include "gaitlab/models/hopper/hopper.h"
#include "gaitlab/models/hopper/raibert_controller.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::experiments {

/// A drop (thesis 6.4): body angle φ [rad], leg angle θ [rad], both absolute from the vertical,
/// and the height [m] of the whole robot's centre of mass, released at rest with the leg at its
/// rest length r_s0 and the COM at x = 0.
struct HopperInitialCondition {
  double body_angle = 0;
  double leg_angle = 0;
  double height = 2.5;
};

/// The outcome of one rollout.
struct HopperRollout {
  double cost = 0;          // C = ∫(α g − 1) dt up to `duration`
  double duration = 0;      // simulated time [s]: the horizon, or the fall time
  bool fell = false;        // the hip or the body's COM reached the ground
  bool budget_hit = false;  // ended by the step budget or an integrator failure (neither fell
                            // nor reached the horizon); its cost is the integral so far
  std::size_t steps = 0;    // accepted integrator steps
};

/// A rollout with its trajectory (sampled) and located events, for figures and animation.
struct HopperTrace {
  HopperRollout rollout;
  sim::SimulationResult<models::HopperLoop::State> result;
};

/// Everything a HopperTask is built from; all defaults are the thesis's / Raibert's.
struct HopperTaskOptions {
  models::HopperParameters hopper;
  models::RaibertGains gains;
  models::RaibertForm form = models::RaibertForm::kAutonomous;
  models::HopperCost cost;
  models::HopperNetwork network;  // π_w's shape and output scales
  double horizon = 5;             // T [s], > 0
  // The adaptive integrator's rtol = atol, in [1e-13, 1e-2]. At 1e-4 (Dormand–Prince), over
  // 400 drops of 6.4 against 1e-10: the same fall / no-fall outcome for all, cost error mean
  // 1.4e-3, max 0.05.
  double tolerance = 1e-4;
  double event_tolerance = 1e-9;  // event location [s], in [1e-13, 1e-3]
  // The integrator. Dormand–Prince 5(4), the default, is what every stored result ran;
  // kDormandPrince853 (Hairer's DOP853) adapts at the same `tolerance`; kRungeKutta4 has no
  // error estimate and needs fixed_step > 0. Events are located on each one's dense output.
  sim::Method method = sim::Method::kDormandPrince45;
  // 0: adaptive steps at `tolerance`; > 0: fixed steps of this size [s] (any method; the
  // tolerance is then unused). In [0, horizon].
  double fixed_step = 0;
  std::int64_t max_steps = 200000;  // step budget per rollout, >= 1
  double drop_height = 2.5;         // COM height of sample_initial_conditions' drops [m], > 0
};

/// The task policy search evaluates (see the file comment).
class HopperTask {
 public:
  /// Throws std::invalid_argument naming the first option out of range.
  explicit HopperTask(HopperTaskOptions options = {});

  const HopperTaskOptions& options() const { return options_; }
  const models::Hopper& hopper() const { return hopper_; }

  /// Number of weights of π_w (the thesis's 302 for 25 hidden units).
  std::size_t parameter_count() const { return options_.network.parameter_count(); }

  /// The plant state of drop `ic`: at rest, leg at r_s0, COM at (0, ic.height).
  models::Hopper::State initial_state(const HopperInitialCondition& ic) const;

  /// One rollout from `ic` with weights `w` (empty: the plain Raibert controller; otherwise
  /// parameter_count() values, else std::invalid_argument).
  HopperRollout rollout(std::span<const double> w, const HopperInitialCondition& ic) const;

  /// As rollout, recording the trajectory every `sample_interval` [s] (> 0) and the events,
  /// over `duration` [s] (0: the task's horizon).
  HopperTrace trace(std::span<const double> w, const HopperInitialCondition& ic,
                    double sample_interval, double duration = 0) const;

  /// n drops from thesis 6.4's distribution: φ ~ U[−π, π], φ − θ ~ U[−π/2 + 0.25, π/2 − 0.25],
  /// height = drop_height. Drop k depends only on (seed, k), not on n.
  std::vector<HopperInitialCondition> sample_initial_conditions(std::size_t n,
                                                                std::uint64_t seed) const;

  /// The closed loop with weights w (not copied: w must outlive it).
  models::HopperLoop loop(std::span<const double> w) const;
  /// The integrator settings of a rollout (no sampling, no event log).
  sim::SimulationOptions simulation_options() const;

 private:
  HopperTaskOptions options_;
  models::Hopper hopper_;
};

}  // namespace gaitlab::experiments
