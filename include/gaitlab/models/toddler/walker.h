#pragma once
/// A 3D walker compiled into MuJoCo (one Model, one Data): the named coordinates of eq. 5.1
/// read from the simulation, and resets to a chosen initial roll and roll rate.
#include <array>

#include <nlohmann/json_fwd.hpp>

#include "gaitlab/models/toddler/hobby_servo.h"
#include "gaitlab/models/toddler/params.h"
#include "gaitlab/mujoco/data.h"
#include "gaitlab/mujoco/model.h"
#include "gaitlab/mujoco/names.h"

namespace gaitlab::models::walker3d {

/// The state of eq. 5.1 (angles rad, rates rad/s, time s). Orientation of the left leg (the
/// root body) as yaw–pitch–roll, R = Rz(yaw) Ry(pitch) Rx(roll), in the ramp's frame.
struct Coordinates {
  double time = 0;
  double yaw = 0, left_pitch = 0, roll = 0;
  double yaw_rate = 0, left_pitch_rate = 0, roll_rate = 0;
  double right_pitch = 0, right_pitch_rate = 0;  // left_pitch + hip angle
  double body_pitch = 0, body_pitch_rate = 0;    // the computer's absolute pitch (Toddler)
  // Ankles (Toddler; zero for the passive walker): left roll, right roll, left pitch, right pitch.
  std::array<double, 4> ankle{0, 0, 0, 0};
  std::array<double, 4> ankle_rate{0, 0, 0, 0};
  double height = 0;         // the hip's midpoint above the ground [m]
  double forward = 0;        // the hip's midpoint along +x (downhill) [m]
  double lateral = 0;        // the hip's midpoint along +y [m]
  double forward_speed = 0;  // the hip's midpoint's velocity along the heading (yaw) [m/s]
};

/// Ankle set-points for the position servos [rad] (eq. 5.3's u, in this order of fields).
struct AnkleCommand {
  double left_roll = 0, right_roll = 0, left_pitch = 0, right_pitch = 0;
};

/// Owns a compiled walker. Not copyable (one per thread).
class Walker {
 public:
  /// Generates the MJCF of `p` and compiles it; throws on invalid parameters or a load error.
  explicit Walker(const Params& p);

  const Params& params() const { return params_; }
  const mujoco::Model& model() const { return model_; }
  mujoco::Data& data() { return data_; }
  const mujoco::Data& data() const { return data_; }

  /// Puts the robot upright-in-pitch, at rest except for the roll: rolled by `roll` [rad] about
  /// its foot's contact (the contact on the Rf arc, as in the frontal-plane model; beyond
  /// Params::outer_edge_roll(), pivoted on the foot's outer edge), turning at `roll_rate`
  /// [rad/s] about that contact without slipping, with `yaw` [rad]; servos at zero, time 0.
  void reset(double roll, double roll_rate = 0, double yaw = 0);

  /// The coordinates of eq. 5.1 at the current simulation state.
  Coordinates coordinates() const;

  /// Sets the servo set-points (Toddler; ignored for the passive walker), clamped to the
  /// joint range. The hobby servos sample them at their next PWM frame.
  void command(const AnkleCommand& u);

  /// One physics step; with hobby servos, their torques over the step first.
  void step() {
    if (hobby_) drive_servos();
    data_.step();
  }

  /// Tilts gravity to the ramp slope `slope` [rad] (what the MJCF's option sets), for a ground
  /// that changes under the walking robot; params().ramp_slope follows. Throws
  /// std::invalid_argument outside (−0.2, 0.2) rad.
  void set_ramp_slope(double slope);

  /// Takes over another walker's servo states (the same robot in a changed world).
  void copy_servo_states(const Walker& other) { servo_ = other.servo_; }

  /// The simulated time [s].
  double time() const { return data_->time; }

  /// Whether each sole (left, right) touches the ground: has a contact in MuJoCo's list of the
  /// last step (geometric distance at most 0; a sole pressed into the floor counts).
  std::array<bool, 2> soles_on_ground() const;

  /// The state of a run in progress (MuJoCo's time, qpos, qvel, act, qacc_warmstart, ctrl and
  /// xfrc_applied, and the hobby servos'), for a checkpoint: restoring it into a walker of the
  /// same Params continues the run bit for bit. Not the ramp slope (set_ramp_slope).
  nlohmann::json state_to_json() const;
  /// Restores state_to_json()'s output; throws std::runtime_error naming the field whose size
  /// does not match this model. Quantities derived by MuJoCo (positions of bodies, contacts)
  /// are stale until the next step(); coordinates() reads only qpos and qvel.
  void state_from_json(const nlohmann::json& j);

 private:
  Params params_;
  mujoco::Model model_;
  mujoco::Data data_;
  mujoco::JointRef root_, hip_, body_pitch_;
  std::array<mujoco::JointRef, 4> ankle_{};  // left roll, right roll, left pitch, right pitch
  std::array<int, 4> actuator_{-1, -1, -1, -1};
  std::array<int, 2> sole_geom_{-1, -1};  // left, right
  std::array<HobbyServo, 4> servo_;
  bool has_computer_ = false;
  bool hobby_ = false;  // servo_model = hobby on an actuated walker

  void drive_servos();
};

}  // namespace gaitlab::models::walker3d
