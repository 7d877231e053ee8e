/// `gaitlab model toddler|passive --out FILE.xml`: writes the MJCF of a 3D walker (thesis 4.5,
/// 5.1), loadable by MuJoCo's own tools (mujoco-simulate, mujoco-testspeed).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "gaitlab/models/toddler/mjcf.h"
#include "gaitlab/mujoco/model.h"

namespace gaitlab::app {
namespace {

struct ModelArgs {
  std::string robot = "toddler";
  std::string out;
  std::optional<double> slope, rf, rs, timestep;
};

int execute_model(const ModelArgs& a) {
  models::walker3d::Params p =
      a.robot == "passive" ? models::walker3d::passive_walker() : models::walker3d::toddler();
  if (a.slope) p.ramp_slope = *a.slope;
  if (a.rf) p.frontal_radius = *a.rf;
  if (a.rs) p.sagittal_radius = *a.rs;
  if (a.timestep) p.timestep = *a.timestep;
  std::string xml;
  try {
    xml = models::walker3d::make_mjcf(p);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  mujoco::Model::from_xml_string(xml);  // never write a file MuJoCo would reject
  const std::filesystem::path out(a.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  // Written beside the target and renamed: nothing half-written on failure.
  const std::filesystem::path tmp = out.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << xml;
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, out);
  std::cout << "wrote " << out.string() << " (" << p.name << ", " << p.total_mass() << " kg, slope "
            << p.ramp_slope << " rad)\n";
  return kExitOk;
}

}  // namespace

Command add_model_command(CLI::App& parent) {
  auto args = std::make_shared<ModelArgs>();
  CLI::App* cmd = parent.add_subcommand(
      "model", "Write the MJCF of a 3D walker: Toddler (thesis 5.1) or the passive walker (4.5)");
  cmd->add_option("robot", args->robot, "toddler or passive")
      ->check(CLI::IsMember({"toddler", "passive"}))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "The MJCF file to write")->required();
  cmd->add_option("--slope", args->slope, "Ramp slope [rad], in (-0.2, 0.2)");
  cmd->add_option("--rf", args->rf, "Frontal foot radius Rf [m]");
  cmd->add_option("--rs", args->rs, "Sagittal foot radius Rs [m]");
  cmd->add_option("--timestep", args->timestep, "Physics timestep [s], in [1e-4, 5e-3]");
  return {cmd, [args] { return execute_model(*args); }};
}

}  // namespace gaitlab::app
