#include "gaitlab/io/animation.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gaitlab::io {

void Animation::add_frame(double time, std::vector<Pose> frame) {
  times.push_back(time);
  poses.push_back(std::move(frame));
}

namespace {

const char* kind_name(AnimationShape::Kind kind) {
  switch (kind) {
    case AnimationShape::Kind::kBox:
      return "box";
    case AnimationShape::Kind::kSphere:
      return "sphere";
    case AnimationShape::Kind::kCapsule:
      return "capsule";
    case AnimationShape::Kind::kCylinder:
      return "cylinder";
    case AnimationShape::Kind::kMesh:
      return "mesh";
  }
  return "box";
}

}  // namespace

nlohmann::json Animation::to_json() const {
  if (poses.size() != times.size()) {
    throw std::invalid_argument("animation: poses has " + std::to_string(poses.size()) +
                                " frames but times has " + std::to_string(times.size()));
  }
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1]))) {
      throw std::invalid_argument(
          "animation: times must be finite and strictly increasing (frame " + std::to_string(k) +
          ")");
    }
    if (poses[k].size() != bodies.size()) {
      throw std::invalid_argument("animation: frame " + std::to_string(k) + " has " +
                                  std::to_string(poses[k].size()) + " poses for " +
                                  std::to_string(bodies.size()) + " bodies");
    }
  }
  for (const auto& trace : traces) {
    if (trace.values.size() != times.size()) {
      throw std::invalid_argument("animation: trace '" + trace.name + "' has " +
                                  std::to_string(trace.values.size()) + " values for " +
                                  std::to_string(times.size()) + " frames");
    }
  }
  nlohmann::json json;
  json["format"] = "gaitlab-animation";
  json["version"] = 1;
  json["title"] = title;
  json["ramp_slope"] = ramp_slope;
  json["bodies"] = nlohmann::json::array();
  for (const auto& body : bodies) {
    nlohmann::json b;
    b["name"] = body.name;
    b["shapes"] = nlohmann::json::array();
    for (const auto& shape : body.shapes) {
      nlohmann::json s;
      s["kind"] = kind_name(shape.kind);
      s["size"] = shape.size;
      s["position"] = shape.position;
      s["orientation"] = shape.orientation;
      s["rgba"] = shape.rgba;
      if (shape.kind == AnimationShape::Kind::kMesh) {
        s["vertices"] = shape.vertices;
        s["faces"] = shape.faces;
      }
      b["shapes"].push_back(std::move(s));
    }
    json["bodies"].push_back(std::move(b));
  }
  json["times"] = times;
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& frame : poses) {
    nlohmann::json f = nlohmann::json::array();
    for (const auto& pose : frame) {
      f.push_back({pose.position[0], pose.position[1], pose.position[2], pose.orientation[0],
                   pose.orientation[1], pose.orientation[2], pose.orientation[3]});
    }
    frames.push_back(std::move(f));
  }
  json["poses"] = std::move(frames);
  json["traces"] = nlohmann::json::array();
  for (const auto& trace : traces) {
    json["traces"].push_back({{"name", trace.name}, {"values", trace.values}});
  }
  return json;
}

std::array<double, 4> axis_angle(double x, double y, double z, double angle) {
  const double n = std::sqrt(x * x + y * y + z * z);
  if (!(n > 0)) throw std::invalid_argument("axis_angle: the axis must be non-zero");
  const double s = std::sin(angle / 2) / n;
  return {std::cos(angle / 2), x * s, y * s, z * s};
}

}  // namespace gaitlab::io
