// The MuJoCo-to-animation converter: bodies from geoms (meshes with faces), poses from
// kinematics, rotated from the ramp's frame into the animation's tilted-ground world.
#include <gtest/gtest.h>

#include <cmath>

#include "gaitlab/models/toddler/walker.h"
#include "gaitlab/mujoco/animation.h"

namespace gaitlab::mujoco {
namespace {

TEST(MujocoAnimation, BodiesShapesAndTiltedPoses) {
  auto p = models::walker3d::toddler();
  p.ramp_slope = 0.03;
  models::walker3d::Walker w(p);
  const mjModel* m = w.model().get();
  Data scratch(w.model());
  std::vector<double> q(w.data()->qpos, w.data()->qpos + m->nq);
  std::vector<double> q2 = q;
  q2[0] += 0.1;  // 10 cm down the ramp
  const io::Animation a = make_animation(m, scratch.get(), {0.0, 0.5}, {q, q2}, "t", 0.03);
  ASSERT_FALSE(a.bodies.empty());
  EXPECT_EQ(a.bodies[0].name, "left_leg");
  int meshes = 0;
  for (const auto& b : a.bodies) {
    for (const auto& s : b.shapes) {
      if (s.kind == io::AnimationShape::Kind::kMesh) {
        ++meshes;
        EXPECT_FALSE(s.faces.empty());
        EXPECT_FALSE(s.vertices.empty());
      }
    }
  }
  EXPECT_EQ(meshes, 2);
  // The root moved 0.1 m along the ramp: in the world that is (cos γ, 0, −sin γ) · 0.1.
  const auto& p0 = a.poses[0][0].position;
  const auto& p1 = a.poses[1][0].position;
  EXPECT_NEAR(p1[0] - p0[0], 0.1 * std::cos(0.03), 1e-12);
  EXPECT_NEAR(p1[2] - p0[2], -0.1 * std::sin(0.03), 1e-12);
  EXPECT_THROW(make_animation(m, scratch.get(), {0.0}, {{1.0, 2.0}}, "bad", 0),
               std::invalid_argument);
  EXPECT_NO_THROW(a.to_json());
}

}  // namespace
}  // namespace gaitlab::mujoco
