#pragma once
/// A triangle mesh (indexed vertices), with the checks a solid's boundary must pass: every edge
/// shared by exactly two triangles with opposite orientation (closed, consistently oriented),
/// and its enclosed volume by the divergence theorem.
#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gaitlab::util {

/// Triangles index `vertices`; a triangle's vertices run counter-clockwise seen from outside,
/// so its normal (b − a) × (c − a) points out of the solid.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  /// The outward unit normal of triangle t (zero for a degenerate triangle).
  Eigen::Vector3d normal(std::size_t t) const {
    const auto& tri = triangles[t];
    const Eigen::Vector3d n =
        (vertices[tri[1]] - vertices[tri[0]]).cross(vertices[tri[2]] - vertices[tri[0]]);
    const double len = n.norm();
    return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
  }
};

/// True when every directed edge a→b of the mesh occurs exactly once and its reverse b→a
/// exactly once: the mesh is closed (watertight, 2-manifold at its edges) and consistently
/// oriented.
inline bool is_closed_and_oriented(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return !mesh.triangles.empty();
}

/// Signed volume enclosed by a closed mesh, Σ a · (b × c) / 6: positive when the triangles
/// face outward.
inline double enclosed_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles) {
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return v / 6;
}

}  // namespace gaitlab::util
