#pragma once
/// A simulated trajectory as a scene the viewer can play: rigid bodies made of primitive or
/// mesh shapes, a pose of every body at every frame time, and named state traces drawn under
/// the 3D view. Written into a run folder as `animation.json` (see to_json for the format);
/// `gaitlab animate` and the report turn it into a self-contained HTML page.
///
/// Coordinates: right-handed, metres, z up, x the direction of travel; a 2D model lives in the
/// x–z plane (y = 0). The ground is the plane through the origin tilted down along +x by
/// `ramp_slope` (rad); poses are in that world frame (not the ramp's).
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitlab::io {

/// One shape of a body, placed in the body's frame. Sizes follow MuJoCo's geom conventions.
struct AnimationShape {
  enum class Kind { kBox, kSphere, kCapsule, kCylinder, kMesh };
  Kind kind = Kind::kBox;
  /// kBox: half-extents (x, y, z); kSphere: radius; kCapsule / kCylinder: radius and
  /// half-length along the shape's z axis; kMesh: unused. Metres.
  std::array<double, 3> size{0, 0, 0};
  std::array<double, 3> position{0, 0, 0};        // in the body frame, m
  std::array<double, 4> orientation{1, 0, 0, 0};  // unit quaternion (w, x, y, z), body frame
  std::array<double, 4> rgba{0.6, 0.6, 0.65, 1};
  std::vector<std::array<float, 3>> vertices;  // kMesh only, m, in the shape frame
  std::vector<std::array<int, 3>> faces;       // kMesh only, counter-clockwise from outside
};

/// A rigid body: a name and its shapes.
struct AnimationBody {
  std::string name;
  std::vector<AnimationShape> shapes;
};

/// The pose of a body: position (m) and unit quaternion (w, x, y, z) in the world frame.
struct Pose {
  std::array<double, 3> position{0, 0, 0};
  std::array<double, 4> orientation{1, 0, 0, 0};
};

/// A whole animation. Invariants (checked by to_json, which throws std::invalid_argument):
/// times strictly increasing; poses.size() == times.size(); every poses[k] has bodies.size()
/// entries; every trace has times.size() values.
struct Animation {
  std::string title;
  double ramp_slope = 0;  // rad, ground tilted down along +x
  std::vector<AnimationBody> bodies;
  std::vector<double> times;             // s
  std::vector<std::vector<Pose>> poses;  // [frame][body]
  struct Trace {
    std::string name;  // with its unit, e.g. "roll (rad)"
    std::vector<double> values;
  };
  std::vector<Trace> traces;

  /// Appends a frame; `frame` has one pose per body.
  void add_frame(double time, std::vector<Pose> frame);

  /// {"format": "gaitlab-animation", "version": 1, "title", "ramp_slope", "bodies": [{"name",
  /// "shapes": [{"kind": "box"|"sphere"|"capsule"|"cylinder"|"mesh", "size", "position",
  /// "orientation", "rgba", ["vertices", "faces"]}]}], "times": [...], "poses": [[[px, py, pz,
  /// qw, qx, qy, qz] per body] per frame], "traces": [{"name", "values"}]}.
  nlohmann::json to_json() const;
};

/// A quaternion (w, x, y, z) for a rotation by `angle` (rad) about the unit axis (x, y, z).
std::array<double, 4> axis_angle(double x, double y, double z, double angle);

}  // namespace gaitlab::io
