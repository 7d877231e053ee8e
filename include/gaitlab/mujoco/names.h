#pragma once
/// Named lookup of MuJoCo objects: a missing name throws, naming the kind and the name.
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

namespace gaitlab::mujoco {

/// The id of the object of type `type` called `name`; throws std::invalid_argument if absent.
inline int require_id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw std::invalid_argument(std::string("MuJoCo model has no ") + mju_type2Str(type) +
                                " named '" + name + "'");
  }
  return id;
}

/// A hinge or slide joint's addresses in qpos and qvel.
struct JointRef {
  int id = -1;
  int qpos = -1;  // index into d->qpos
  int dof = -1;   // index into d->qvel
};

/// The joint called `name`; throws std::invalid_argument if absent.
inline JointRef joint(const mjModel* m, const std::string& name) {
  const int id = require_id(m, mjOBJ_JOINT, name);
  return {id, m->jnt_qposadr[id], m->jnt_dofadr[id]};
}

/// The index into d->ctrl of the actuator called `name`; throws std::invalid_argument if absent.
inline int actuator(const mjModel* m, const std::string& name) {
  return require_id(m, mjOBJ_ACTUATOR, name);
}

}  // namespace gaitlab::mujoco
