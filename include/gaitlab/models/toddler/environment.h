#pragma once
/// The 3D walker as a controlled, noisy, disturbed system (thesis 5.2): physics advanced at the
/// model's timestep, a controller called at irregular intervals with a noisy state estimate
/// (eq. 5.3, x̂), random disturbance torques D(t) (eq. 5.1), fall detection, and the return-map
/// crossings θ_roll = 0, θ̇_roll > 0 (5.2, 4.5). The controller sees only the estimate and the
/// time, so the same controller object could drive a physical robot.
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "gaitlab/models/toddler/walker.h"
#include "gaitlab/util/random.h"

namespace gaitlab::models::walker3d {

/// What a controller sees: the noisy estimate x̂ of the coordinates, at the time it is read.
using Estimate = Coordinates;

/// A controller: (x̂, t) → ankle set-points (eq. 5.3). Called at every control tick.
class Controller {
 public:
  virtual ~Controller() = default;
  /// The set-points to hold until the next tick, from estimate `x` at time `t` [s].
  virtual AnkleCommand command(const Estimate& x, double t) = 0;
  /// Called by Environment::reset: forget any internal state (e.g. an oscillator's phase).
  virtual void reset() {}
};

/// How the interval between control ticks is drawn.
struct ControlTiming {
  enum class Kind { kFixed, kUniform };
  Kind kind = Kind::kUniform;
  double mean = 0.01;     // [s], > 0 and >= timestep (kFixed: the interval)
  double spread = 0.004;  // kUniform: interval uniform in mean ± spread [s], in [0, mean)
};

/// The environment's settings (beyond the walker's Params).
struct EnvironmentOptions {
  ControlTiming timing;
  double angle_noise = 0.002;       // std of the sensor noise on every estimated angle [rad], >= 0
  double rate_noise = 0.02;         // std on every estimated rate [rad/s], >= 0
  double disturbance_torque = 0.0;  // std of each component of D(t) on the root body [N m]
  double disturbance_interval = 0.1;  // D(t) is piecewise constant over this interval [s], > 0
  double fall_roll = 0.7;             // |roll| beyond this [rad] is a fall, > 0
  double fall_pitch = 1.0;            // |left leg pitch| beyond this [rad] is a fall, > 0
  /// Throws std::invalid_argument naming the field and its range (timestep from the model).
  void validate(double timestep) const;
};

/// One crossing of the return map's section θ_roll = 0 with θ̇_roll > 0, interpolated
/// linearly between physics steps (true state, not the estimate).
struct SectionCrossing {
  Coordinates at;
  /// The section state of 4.5/5.3: passive (7): yaw, left/right pitch and the rates of yaw,
  /// left/right pitch and roll; Toddler (9): the same plus body pitch and its rate.
  Eigen::VectorXd state;
};

/// The walker with its control loop. Randomness from Rng(seed, stream): reproducible.
class Environment {
 public:
  Environment(const Params& p, const EnvironmentOptions& options, std::uint64_t seed,
              std::uint64_t stream = 0);

  /// Resets the robot (Walker::reset), the controller's clock, the disturbance, the crossing
  /// record and the fall flag. The controller's reset() is called by run().
  void reset(double roll, double roll_rate = 0, double yaw = 0);

  /// Advances the physics by `duration` [s] (rounded to whole steps) under `controller`
  /// (nullptr: servos hold zero). Stops early on a fall. `observer`, if set, is called after
  /// every physics step with the true coordinates. Returns false if the robot fell.
  bool run(double duration, Controller* controller,
           const std::function<void(const Coordinates&)>& observer = {});

  /// One control tick under an external command, for a controller that lives outside the
  /// loop (a Python policy, a robot's middleware): holds `command` from now, advances the
  /// physics to the next control tick (the same loop as run(): same disturbances, crossings and
  /// fall detection, and the same draws in the same order, so a controller returning the same
  /// commands gives the same trajectory through either), and returns the noisy estimate the
  /// controller sees at that tick. After a fall it steps nothing and returns the estimate.
  Estimate control_step(const AnkleCommand& command);

  /// Restarts the random stream (sensor noise, tick intervals, D(t)) at Rng(seed, stream);
  /// call before reset() to begin a reproducible episode without recompiling the model.
  void reseed(std::uint64_t seed, std::uint64_t stream = 0) { rng_ = Rng(seed, stream); }

  /// True when the control loop is due to run at the current physics step.
  bool control_due() const;

  /// The noisy estimate of the current state (draws noise).
  Estimate estimate();

  /// True coordinates now.
  Coordinates coordinates() const { return walker_.coordinates(); }

  bool fallen() const { return fallen_; }
  const std::vector<SectionCrossing>& crossings() const { return crossings_; }
  /// Footfalls so far: sign changes of the roll (each transfer of support).
  int footfalls() const { return footfalls_; }
  /// Footfalls after a half cycle in which the swing sole left the ground (one sole touching,
  /// the other not): steps with foot clearance, "the minimal definition of walking" (5.7).
  /// A rocking whose feet never leave the ground (a standing robot jostled by D(t)) adds none.
  int clear_steps() const { return clear_steps_; }
  Walker& walker() { return walker_; }
  const EnvironmentOptions& options() const { return options_; }
  /// Set the controller to be reset at the start of the next run() call.
  void reset_controller_next_run() { controller_needs_reset_ = true; }

  /// The state of a run in progress, for a checkpoint: the walker's (Walker::state_to_json),
  /// the loop's clocks, the held disturbance and the step and crossing detectors; not the random
  /// stream (reseed() it after restoring) nor the record of crossings (empty after restoring).
  nlohmann::json state_to_json() const;
  /// Restores state_to_json()'s output into an environment of the same Params and options.
  /// Throws std::runtime_error or nlohmann::json::exception on a damaged state.
  void state_from_json(const nlohmann::json& j);

  /// The return map's state at a crossing (SectionCrossing::state's order and size).
  static Eigen::VectorXd section_state(const Coordinates& c, bool actuated);
  /// The name of component i of section_state ("yaw", ..., "body_pitch_rate"), i in [0, 9).
  static const char* section_component_name(int i);

 private:
  double draw_interval();
  void redraw_disturbance();
  /// One physics step of the loop: D(t), the step, footfalls, crossings, the fall check.
  /// Returns false on a fall.
  bool physics_step(const std::function<void(const Coordinates&)>& observer);

  Walker walker_;
  EnvironmentOptions options_;
  Rng rng_;
  double next_control_ = 0, next_disturbance_ = 0;
  std::array<double, 3> disturbance_{0, 0, 0};
  int root_body_ = -1;
  bool fallen_ = false;
  bool controller_needs_reset_ = true;
  int footfalls_ = 0;
  int clear_steps_ = 0;
  bool swing_cleared_ = false;  // a sole has left the ground since the last footfall
  double last_roll_sign_ = 0;
  bool section_armed_ = false;
  std::vector<SectionCrossing> crossings_;
  Coordinates previous_;
};

}  // namespace gaitlab::models::walker3d
