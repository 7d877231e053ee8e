#include "gaitlab/models/hopper/outputs.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gaitlab/io/config.h"
#include "gaitlab/io/json_numbers.h"

namespace gaitlab::experiments {

io::CsvTable hopper_trajectory_table(const HopperTask& task, const HopperTrace& tr) {
  io::CsvTable t{{"t", "foot_x", "foot_z", "leg_angle", "body_angle", "leg_length", "hip_x",
                  "hip_z", "body_x", "body_z", "phase", "cost"},
                 {}};
  const auto& traj = tr.result.trajectory;
  for (std::size_t i = 0; i < traj.t.size(); ++i) {
    const auto& x = traj.x[i];
    const auto s = x.plant();
    const auto pts = task.hopper().points(s);
    t.add_row({traj.t[i], s.foot_x(), s.foot_z(), s.leg_angle(), s.body_angle(), s.leg_length(),
               pts.hip.x(), pts.hip.y(), pts.body_com.x(), pts.body_com.y(),
               static_cast<double>(x.phase()), x.cost()});
  }
  return t;
}

io::Animation hopper_animation(const HopperTask& task, const HopperTrace& tr,
                               const std::string& title, std::array<double, 4> body_rgba) {
  using Kind = io::AnimationShape::Kind;
  auto shape = [](Kind kind, std::array<double, 3> size, std::array<double, 3> position,
                  std::array<double, 4> rgba) {
    io::AnimationShape sh;
    sh.kind = kind;
    sh.size = size;
    sh.position = position;
    sh.rgba = rgba;
    return sh;
  };
  io::Animation a;
  a.title = title;
  const double l2 = task.hopper().parameters().hip_to_body_com;
  a.bodies = {
      {"leg-lower", {shape(Kind::kCapsule, {0.03, 0.3, 0}, {0, 0, 0.3}, {0.25, 0.25, 0.3, 1})}},
      {"leg-upper", {shape(Kind::kCylinder, {0.05, 0.3, 0}, {0, 0, -0.3}, {0.45, 0.45, 0.5, 1})}},
      {"body",
       {shape(Kind::kBox, {0.35, 0.12, 0.15}, {0, 0, l2}, body_rgba),
        shape(Kind::kSphere, {0.07, 0, 0}, {0, 0, 0}, body_rgba)}}};
  io::Animation::Trace phi{"body angle (rad)", {}}, theta{"leg angle (rad)", {}},
      foot{"foot height (m)", {}}, leg{"leg length (m)", {}};
  double last = -1;
  const auto& traj = tr.result.trajectory;
  for (std::size_t i = 0; i < traj.t.size(); ++i) {
    if (traj.t[i] <= last) continue;
    last = traj.t[i];
    const auto s = traj.x[i].plant();
    const auto pts = task.hopper().points(s);
    const auto leg_q = io::axis_angle(0, 1, 0, s.leg_angle());
    a.add_frame(traj.t[i],
                {io::Pose{{pts.foot.x(), 0, pts.foot.y()}, leg_q},
                 io::Pose{{pts.hip.x(), 0, pts.hip.y()}, leg_q},
                 io::Pose{{pts.hip.x(), 0, pts.hip.y()}, io::axis_angle(0, 1, 0, s.body_angle())}});
    phi.values.push_back(s.body_angle());
    theta.values.push_back(s.leg_angle());
    foot.values.push_back(s.foot_z());
    leg.values.push_back(s.leg_length());
  }
  a.traces = {phi, theta, foot, leg};
  return a;
}

HopperWeights read_hopper_weights(const std::string& source, const std::filesystem::path& path,
                                  const models::HopperNetwork& base) {
  const std::string where = source + ": key 'weights': " + path.string();
  std::ifstream in(path);
  if (!in) throw io::ConfigError(where + ": cannot open (a weights.json written by hopper-search)");
  std::stringstream text;
  text << in.rdbuf();
  return parse_hopper_weights(text.str(), where, base);
}

HopperWeights parse_hopper_weights(std::string_view text, const std::string& where,
                                   const models::HopperNetwork& base) {
  HopperWeights f;
  f.network = base;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    f.network.hidden = io::json_integer<int>(j.at("hidden"), "hidden");
    if (j.contains("torque_scale")) f.network.torque_scale = j["torque_scale"].get<double>();
    if (j.value("plant", std::string()) != kHopperPlantVersion) {
      throw std::runtime_error(
          std::string("it was not trained on this hopper plant (\"plant\": \"") +
          kHopperPlantVersion +
          "\" is missing or differs: e.g. a file from before the leg stop "
          "moved with the set-point); re-run hopper-search");
    }
    if (j.contains("force_scale")) f.network.force_scale = j["force_scale"].get<double>();
    f.weights = j.at("weights").get<std::vector<double>>();
  } catch (const std::exception& e) {
    throw io::ConfigError(where + " is not a hopper-search weights file: " + e.what());
  }
  try {
    f.network.validate();
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(where + ": " + e.what());
  }
  if (f.weights.size() != f.network.parameter_count()) {
    throw io::ConfigError(where + " has " + std::to_string(f.weights.size()) +
                          " weights; hidden = " + std::to_string(f.network.hidden) + " needs " +
                          std::to_string(f.network.parameter_count()));
  }
  for (const double w : f.weights) {
    if (!std::isfinite(w)) throw io::ConfigError(where + ": a weight is not finite");
  }
  return f;
}

}  // namespace gaitlab::experiments
