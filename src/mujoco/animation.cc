#include "gaitlab/mujoco/animation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gaitlab::mujoco {

namespace {

// The shape of geom g, or false for geoms that are not drawn (planes, height fields).
bool shape_of(const mjModel* m, int g, io::AnimationShape& s) {
  using Kind = io::AnimationShape::Kind;
  const mjtNum* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      s.kind = Kind::kBox;
      s.size = {size[0], size[1], size[2]};
      break;
    case mjGEOM_SPHERE:
      s.kind = Kind::kSphere;
      s.size = {size[0], 0, 0};
      break;
    case mjGEOM_CAPSULE:
      s.kind = Kind::kCapsule;
      s.size = {size[0], size[1], 0};
      break;
    case mjGEOM_CYLINDER:
      s.kind = Kind::kCylinder;
      s.size = {size[0], size[1], 0};
      break;
    case mjGEOM_MESH: {
      s.kind = Kind::kMesh;
      const int mesh = m->geom_dataid[g];
      const int v0 = m->mesh_vertadr[mesh], nv = m->mesh_vertnum[mesh];
      for (int k = 0; k < nv; ++k) {
        const float* v = m->mesh_vert + 3 * (v0 + k);
        s.vertices.push_back({v[0], v[1], v[2]});
      }
      const int f0 = m->mesh_faceadr[mesh], nf = m->mesh_facenum[mesh];
      for (int k = 0; k < nf; ++k) {
        const int* f = m->mesh_face + 3 * (f0 + k);
        s.faces.push_back({f[0], f[1], f[2]});
      }
      break;
    }
    default:
      return false;
  }
  for (int i = 0; i < 3; ++i) s.position[i] = m->geom_pos[3 * g + i];
  for (int i = 0; i < 4; ++i) s.orientation[i] = m->geom_quat[4 * g + i];
  for (int i = 0; i < 4; ++i) s.rgba[i] = m->geom_rgba[4 * g + i];
  return true;
}

}  // namespace

io::Animation make_animation(const mjModel* m, mjData* d, const std::vector<double>& times,
                             const std::vector<std::vector<double>>& frames,
                             const std::string& title, double ramp_slope) {
  if (times.size() != frames.size()) {
    throw std::invalid_argument("make_animation: times and frames differ in length");
  }
  io::Animation a;
  a.title = title;
  a.ramp_slope = ramp_slope;
  std::vector<int> bodies;
  for (int b = 1; b < m->nbody; ++b) {
    io::AnimationBody body;
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    body.name = name ? name : "body" + std::to_string(b);
    for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      io::AnimationShape s;
      if (shape_of(m, g, s)) body.shapes.push_back(std::move(s));
    }
    if (body.shapes.empty()) continue;
    bodies.push_back(b);
    a.bodies.push_back(std::move(body));
  }
  // World = Ry(γ) · ramp frame: the ramp's +x goes downhill.
  mjtNum tilt[4] = {std::cos(ramp_slope / 2), 0, std::sin(ramp_slope / 2), 0};
  mjtNum tilt_mat[9];
  mju_quat2Mat(tilt_mat, tilt);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (frames[k].size() != static_cast<std::size_t>(m->nq)) {
      throw std::invalid_argument("make_animation: frame " + std::to_string(k) + " has " +
                                  std::to_string(frames[k].size()) + " values, the model nq " +
                                  std::to_string(m->nq));
    }
    std::copy(frames[k].begin(), frames[k].end(), d->qpos);
    mj_kinematics(m, d);
    std::vector<io::Pose> poses;
    poses.reserve(bodies.size());
    for (int b : bodies) {
      io::Pose p;
      mjtNum pos[3], quat[4];
      mju_mulMatVec(pos, tilt_mat, d->xpos + 3 * b, 3, 3);
      mju_mulQuat(quat, tilt, d->xquat + 4 * b);
      p.position = {pos[0], pos[1], pos[2]};
      p.orientation = {quat[0], quat[1], quat[2], quat[3]};
      poses.push_back(p);
    }
    a.add_frame(times[k], std::move(poses));
  }
  return a;
}

}  // namespace gaitlab::mujoco
