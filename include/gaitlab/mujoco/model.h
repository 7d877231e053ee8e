#pragma once
/// An owned, compiled MuJoCo model (mjModel), loaded from an MJCF string or file. Loading
/// failures throw std::runtime_error carrying the MuJoCo compiler's own message.
#include <memory>
#include <string>
#include <string_view>

#include <mujoco/mujoco.h>

namespace gaitlab::mujoco {

/// RAII owner of an mjModel. Movable, not copyable; `get()` is never null.
class Model {
 public:
  /// Compiles MJCF text (no external files: meshes must be inline). Throws
  /// std::runtime_error("MuJoCo could not load the model: <compiler message>").
  static Model from_xml_string(std::string_view xml);
  /// Compiles an MJCF file. Throws std::runtime_error naming the file and MuJoCo's message.
  static Model from_file(const std::string& path);

  const mjModel* get() const { return model_.get(); }
  mjModel* get() { return model_.get(); }
  const mjModel* operator->() const { return model_.get(); }
  mjModel* operator->() { return model_.get(); }

  /// Timestep of the compiled model [s].
  double timestep() const { return model_->opt.timestep; }

 private:
  struct Deleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  explicit Model(mjModel* m) : model_(m) {}
  std::unique_ptr<mjModel, Deleter> model_;
};

}  // namespace gaitlab::mujoco
