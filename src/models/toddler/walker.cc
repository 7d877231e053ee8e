#include "gaitlab/models/toddler/walker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/models/toddler/mjcf.h"

namespace gaitlab::models::walker3d {

Walker::Walker(const Params& p)
    : params_(p), model_(mujoco::Model::from_xml_string(make_mjcf(p))), data_(model_) {
  const mjModel* m = model_.get();
  root_ = mujoco::joint(m, "root");
  hip_ = mujoco::joint(m, "hip");
  sole_geom_ = {mujoco::require_id(m, mjOBJ_GEOM, "left_sole"),
                mujoco::require_id(m, mjOBJ_GEOM, "right_sole")};
  if (p.actuated) {
    const char* names[4] = {"left_ankle_roll", "right_ankle_roll", "left_ankle_pitch",
                            "right_ankle_pitch"};
    for (int k = 0; k < 4; ++k) {
      ankle_[k] = mujoco::joint(m, names[k]);
      actuator_[k] = mujoco::actuator(m, names[k]);
    }
    has_computer_ = p.computer_mass > 0;
    hobby_ = p.servo_model == ServoModel::hobby;
    servo_.fill(HobbyServo(p.hobby_servo));
    if (has_computer_) body_pitch_ = mujoco::joint(m, "body_pitch");
  }
  reset(0);
}

void Walker::reset(double roll, double roll_rate, double yaw) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  for (HobbyServo& s : servo_) s.reset(0, 0);
  // The frontal arc's centre is on the midline, Rf above the ground; rolling without slipping
  // keeps it at height Rf and moves it by −Rf·roll. The root frame's origin is the hip midpoint,
  // hip_height − Rf above the centre in the body frame: p = c + R (0, 0, hip_height − Rf).
  // Beyond the outer edge's roll θe the robot has pivoted on the edge: the pose at θe turned by
  // roll − θe about the edge's line (there the contact is the edge).
  const double rf = params_.frontal_radius, hh = params_.hip_height;
  const double cr = std::cos(roll), sr = std::sin(roll), cy = std::cos(yaw), sy = std::sin(yaw);
  const double lever = hh - rf;
  double* q = d->qpos + root_.qpos;
  double rx, ry, rz;  // p − k, the contact point k to the hip, in the world
  const double edge = params_.outer_edge_roll();
  if (std::abs(roll) <= edge) {
    const double lateral_roll = -rf * roll;  // the contact rolls along the ground
    q[0] = -sy * lateral_roll + sy * sr * lever;
    q[1] = cy * lateral_roll - cy * sr * lever;
    q[2] = rf + cr * lever + 2e-4;  // a small gap, closed in the first milliseconds
    rx = sy * sr * lever;
    ry = -cy * sr * lever;
    rz = cr * lever + rf;
  } else {
    const double at = std::copysign(edge, roll), turn = roll - at;
    const double contact = -rf * at;
    const double y = -std::sin(at) * lever, z = rf + std::cos(at) * lever;  // hip − edge at θe
    const double dy = std::cos(turn) * y - std::sin(turn) * z,
                 dz = std::sin(turn) * y + std::cos(turn) * z;
    q[0] = -sy * (contact + dy);
    q[1] = cy * (contact + dy);
    q[2] = dz + 2e-4;
    rx = -sy * dy;
    ry = cy * dy;
    rz = dz;
  }
  // Quaternion of Rz(yaw) Rx(roll).
  const double hr = roll / 2, hy = yaw / 2;
  q[3] = std::cos(hy) * std::cos(hr);
  q[4] = std::cos(hy) * std::sin(hr);
  q[5] = std::sin(hy) * std::sin(hr);
  q[6] = std::sin(hy) * std::cos(hr);
  // Turning about the contact point k without slipping: v = ω × (p − k),
  // ω = roll_rate Rz(yaw) x̂.
  double* v = d->qvel + root_.dof;
  const double wx = roll_rate * cy, wy = roll_rate * sy;
  v[0] = wy * rz;
  v[1] = -wx * rz;
  v[2] = wx * ry - wy * rx;
  // The free joint's angular velocity is in the body frame: Rᵀ ω_world = roll_rate x̂.
  v[3] = roll_rate;
  v[4] = 0;
  v[5] = 0;
  mj_forward(m, d);
}

Coordinates Walker::coordinates() const {
  const mjData* d = data_.get();
  Coordinates c;
  c.time = d->time;
  const double* q = d->qpos + root_.qpos;
  double rot[9];
  mju_quat2Mat(rot, q + 3);  // row-major
  const double r11 = rot[0], r21 = rot[3], r31 = rot[6], r32 = rot[7], r33 = rot[8];
  c.roll = std::atan2(r32, r33);
  c.left_pitch = std::asin(std::clamp(-r31, -1.0, 1.0));
  c.yaw = std::atan2(r21, r11);
  // Euler rates from the body-frame angular velocity (ZYX convention).
  const double* v = d->qvel + root_.dof;
  const double wx = v[3], wy = v[4], wz = v[5];
  const double sphi = std::sin(c.roll), cphi = std::cos(c.roll);
  const double cth = std::cos(c.left_pitch), tth = std::tan(c.left_pitch);
  c.roll_rate = wx + (wy * sphi + wz * cphi) * tth;
  c.left_pitch_rate = wy * cphi - wz * sphi;
  c.yaw_rate = (wy * sphi + wz * cphi) / cth;
  c.right_pitch = c.left_pitch + d->qpos[hip_.qpos];
  c.right_pitch_rate = c.left_pitch_rate + d->qvel[hip_.dof];
  if (has_computer_) {
    c.body_pitch = c.left_pitch + d->qpos[body_pitch_.qpos];
    c.body_pitch_rate = c.left_pitch_rate + d->qvel[body_pitch_.dof];
  } else {
    c.body_pitch = c.left_pitch;
    c.body_pitch_rate = c.left_pitch_rate;
  }
  if (params_.actuated) {
    for (int k = 0; k < 4; ++k) {
      c.ankle[k] = d->qpos[ankle_[k].qpos];
      c.ankle_rate[k] = d->qvel[ankle_[k].dof];
    }
  }
  c.forward = q[0];
  c.lateral = q[1];
  c.height = q[2];
  c.forward_speed = v[0] * std::cos(c.yaw) + v[1] * std::sin(c.yaw);
  return c;
}

void Walker::command(const AnkleCommand& u) {
  if (!params_.actuated) return;
  mjData* d = data_.get();
  const double r = params_.ankle_range;
  const double values[4] = {u.left_roll, u.right_roll, u.left_pitch, u.right_pitch};
  for (int k = 0; k < 4; ++k) {
    const double setpoint = std::clamp(values[k], -r, r);
    if (hobby_) {
      servo_[k].request(setpoint);
    } else {
      d->ctrl[actuator_[k]] = setpoint;
    }
  }
}

std::array<bool, 2> Walker::soles_on_ground() const {
  const mjData* d = data_.get();
  std::array<bool, 2> on{false, false};
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    for (int side = 0; side < 2; ++side) {
      if (c.dist <= 0 && (c.geom1 == sole_geom_[side] || c.geom2 == sole_geom_[side])) {
        on[side] = true;
      }
    }
  }
  return on;
}

void Walker::set_ramp_slope(double slope) {
  require_finite_parameter(slope > -0.2 && slope < 0.2, "walker3d", "ramp_slope", slope,
                           "(-0.2, 0.2) rad");
  params_.ramp_slope = slope;
  const std::array<double, 3> g = params_.tilted_gravity();
  std::copy(g.begin(), g.end(), model_->opt.gravity);
}

void Walker::drive_servos() {
  mjData* d = data_.get();
  const double dt = model_->opt.timestep;
  for (int k = 0; k < 4; ++k) {
    d->ctrl[actuator_[k]] =
        servo_[k].torque(d->time, d->qpos[ankle_[k].qpos], d->qvel[ankle_[k].dof], dt);
  }
}

namespace {

// The MuJoCo arrays of a run's state, by name, with their lengths in this model.
struct StateArray {
  const char* name;
  mjtNum* data;
  int size;
};

std::array<StateArray, 6> state_arrays(const mjModel* m, mjData* d) {
  return {{{"qpos", d->qpos, m->nq},
           {"qvel", d->qvel, m->nv},
           {"act", d->act, m->na},
           {"qacc_warmstart", d->qacc_warmstart, m->nv},
           {"ctrl", d->ctrl, m->nu},
           {"xfrc_applied", d->xfrc_applied, 6 * m->nbody}}};
}

}  // namespace

nlohmann::json Walker::state_to_json() const {
  nlohmann::json j;
  j["time"] = data_->time;
  // Read only: state_arrays serves the restore as well, so it hands out mutable pointers.
  for (const StateArray& a : state_arrays(model_.get(), const_cast<mjData*>(data_.get()))) {
    j[a.name] = std::vector<double>(a.data, a.data + a.size);
  }
  nlohmann::json servos = nlohmann::json::array();
  for (const HobbyServo& s : servo_) servos.push_back(s.state());
  j["servos"] = servos;
  return j;
}

void Walker::state_from_json(const nlohmann::json& j) {
  mjData* d = data_.get();
  for (const StateArray& a : state_arrays(model_.get(), d)) {
    const auto v = j.at(a.name).get<std::vector<double>>();
    if (static_cast<int>(v.size()) != a.size) {
      throw std::runtime_error(std::string("walker state: '") + a.name + "' has " +
                               std::to_string(v.size()) + " values; this model has " +
                               std::to_string(a.size));
    }
    std::copy(v.begin(), v.end(), a.data);
  }
  d->time = j.at("time").get<double>();
  const auto& servos = j.at("servos");
  if (!servos.is_array() || servos.size() != servo_.size()) {
    throw std::runtime_error("walker state: 'servos' must hold 4 servo states");
  }
  for (std::size_t k = 0; k < servo_.size(); ++k) {
    servo_[k].set_state(servos[k].get<std::array<double, HobbyServo::kStateSize>>());
  }
  // No mj_forward: the next mj_step computes everything from these inputs, as it would have in
  // the uninterrupted run (whose derived quantities are those of the step before).
}

}  // namespace gaitlab::models::walker3d
