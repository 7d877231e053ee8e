#pragma once
/// Value iteration on the step-to-step map of the actuated compass gait (issue 14's second
/// baseline; thesis 2.4.2 on the discrete map instead of the flow): the step angle is changed
/// per step by an action u from a finite set, chosen at each heel strike from the post-impact
/// state s = (θst, θ̇st, θ̇sw) on a grid about the gait,
///
///   J(s) ← min_u [ g(s⁺, u) + γ J(s⁺) ],   s⁺ = P(s, u),
///
/// with g = Σ_k ((s⁺_k − s*_k)/w_k)² + c_u (u/u_max)² (w the grid's half widths) and a step
/// that falls, or lands outside the grid, ending the walk at cost `fall_cost`. J between nodes
/// is multilinear. Each successor is simulated once (a table of stencils); the sweeps are then
/// table look-ups, as in control::ValueIteration.
#include <vector>

#include <Eigen/Core>

#include "gaitlab/control/grid.h"
#include "gaitlab/models/compass_gait/step_lqr.h"
#include "gaitlab/parallel/process_group.h"

namespace gaitlab::models {

/// Settings of the step-map value iteration.
struct StepValueIterationOptions {
  Eigen::Vector3d half_width{0.08, 0.4, 0.8};  // grid box s* ± w (θst [rad], rates [rad/s])
  int points = 9;                              // nodes per axis, >= 2
  std::vector<double> actions{-0.04, -0.02, 0.0, 0.02, 0.04};  // u [rad], non-empty
  double action_weight = 0.1;                                  // c_u, >= 0
  double fall_cost = 100;                                      // > 0
  double discount = 0.9;                                       // γ, (0, 1)
  double tolerance = 1e-9;                                     // on max |ΔJ| per sweep, > 0
  int max_sweeps = 10000;                                      // >= 1
  int threads = 1;                                             // for the successor table
};

/// The converged values and greedy actions, per grid node.
struct StepValueIteration {
  control::StateGrid<3> grid;
  Eigen::Vector3d gait = Eigen::Vector3d::Zero();
  std::vector<double> actions{};
  std::vector<double> value{};  // J per node
  std::vector<int> greedy{};    // index into actions per node
  int sweeps = 0;
  bool converged = false;
  long long successors = 0;  // steps simulated for the table
  long long terminal = 0;    // of which fell or left the grid
  StepValueIterationOptions options{};
  std::vector<analysis::ActuatedCompassGaitMap<OscillatorSwingController>> maps{};  // per action

  /// The stage cost g(s⁺, u) plus γ J(s⁺) of one step to s⁺ (J multilinear; outside the grid
  /// fall_cost).
  double backup(const Eigen::Vector3d& next, double u) const;
  /// The greedy policy with one step of look-ahead: at s, each action's step is simulated and
  /// the one with the least backup taken (fall_cost for a fall); ties go to the smallest |u|.
  StepPolicy policy() const;
};

/// Tabulates the successors of every node under every action (closed loop `p` with the phase
/// restarted at each impact, as in design_step_lqr) about the gait s*, and iterates. The table's
/// nodes are shared between the ranks of `group` (parallel/distributed_map.h) and their
/// vi.threads threads; the result is the same at any thread and rank count.
/// Throws std::invalid_argument on invalid options.
StepValueIteration solve_step_value_iteration(
    const CompassGait& robot, const OscillatorSwingController::Params& p,
    const CompassGaitActuators& actuators, const sim::SimulationOptions& options,
    const Eigen::Vector3d& gait, const StepValueIterationOptions& vi,
    const parallel::AnyProcessGroup& group = parallel::SingleProcess{});

}  // namespace gaitlab::models
