#include "gaitlab/io/animation.h"

#include <cmath>

#include <gtest/gtest.h>

namespace gaitlab::io {
namespace {

Animation two_frames() {
  Animation a;
  a.title = "test";
  a.ramp_slope = 0.05;
  AnimationShape box;
  box.size = {0.1, 0.2, 0.3};
  a.bodies.push_back({"leg", {box}});
  a.add_frame(0.0, {Pose{}});
  a.add_frame(0.1, {Pose{{1, 0, 0}, axis_angle(0, 1, 0, 0.3)}});
  a.traces.push_back({"angle (rad)", {0.0, 0.3}});
  return a;
}

TEST(Animation, JsonCarriesEveryFrameAndBody) {
  const auto json = two_frames().to_json();
  EXPECT_EQ(json["format"], "gaitlab-animation");
  EXPECT_EQ(json["bodies"][0]["shapes"][0]["kind"], "box");
  ASSERT_EQ(json["poses"].size(), 2u);
  EXPECT_DOUBLE_EQ(json["poses"][1][0][0].get<double>(), 1.0);
  EXPECT_NEAR(json["poses"][1][0][3].get<double>(), std::cos(0.15), 1e-15);
  EXPECT_EQ(json["traces"][0]["values"].size(), 2u);
}

TEST(Animation, RejectsInconsistentFrames) {
  auto a = two_frames();
  a.times[1] = 0.0;
  EXPECT_THROW(a.to_json(), std::invalid_argument);
  a = two_frames();
  a.poses[1].push_back(Pose{});
  EXPECT_THROW(a.to_json(), std::invalid_argument);
  a = two_frames();
  a.traces[0].values.pop_back();
  EXPECT_THROW(a.to_json(), std::invalid_argument);
}

TEST(Animation, AxisAngleIsUnit) {
  const auto q = axis_angle(1, 2, 3, 1.1);
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-15);
  EXPECT_THROW(axis_angle(0, 0, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::io
