#pragma once
/// An owned MuJoCo simulation state (mjData) for one Model; one per thread.
#include <memory>

#include <mujoco/mujoco.h>

#include "gaitlab/mujoco/model.h"

namespace gaitlab::mujoco {

/// RAII owner of an mjData made for `model`, which must outlive it. Movable, not copyable.
class Data {
 public:
  explicit Data(const Model& model) : model_(model.get()), data_(mj_makeData(model.get())) {}

  mjData* get() { return data_.get(); }
  const mjData* get() const { return data_.get(); }
  mjData* operator->() { return data_.get(); }
  const mjData* operator->() const { return data_.get(); }
  const mjModel* model() const { return model_; }

  /// One physics step of the model's timestep (mj_step).
  void step() { mj_step(model_, data_.get()); }
  /// Positions-dependent quantities only (mj_kinematics + mj_comPos), for poses.
  void kinematics() {
    mj_kinematics(model_, data_.get());
    mj_comPos(model_, data_.get());
  }
  /// Full forward dynamics without integrating (mj_forward).
  void forward() { mj_forward(model_, data_.get()); }
  /// Back to the model's default state (qpos0, zero velocity, time 0).
  void reset() { mj_resetData(model_, data_.get()); }

 private:
  struct Deleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  const mjModel* model_;
  std::unique_ptr<mjData, Deleter> data_;
};

}  // namespace gaitlab::mujoco
