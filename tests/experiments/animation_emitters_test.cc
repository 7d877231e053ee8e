// The animations written by the planar walking experiments (fig4-3, fig4-6) are geometrically
// faithful to the simulated state: contacts on the ramp, legs of their length, frames in time.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/test_support.h"
#include "gaitlab/experiments/fig4_3.h"
#include "gaitlab/experiments/fig4_6.h"
#include "gaitlab/experiments/fig4_8.h"
#include "gaitlab/io/viewer.h"

namespace gaitlab::experiments {
namespace {

using testing_support::run_experiment_kept;

nlohmann::json read_animation(const std::filesystem::path& dir) {
  std::ifstream in(dir / "animation.json");
  return nlohmann::json::parse(in);
}

/// The world position of a point given in a body's frame, for a pose [p, q(w, x, y, z)] that
/// rotates about y only (the planar walkers): returns (x, z).
std::array<double, 2> world_xz(const nlohmann::json& pose, double bx, double bz) {
  const double w = pose[3], y = pose[5];
  const double angle = 2 * std::atan2(y, w);  // rotation about +y
  const double c = std::cos(angle), s = std::sin(angle);
  return {pose[0].get<double>() + c * bx + s * bz, pose[2].get<double>() - s * bx + c * bz};
}

/// Signed height of (x, z) above the ramp z = −x tan γ, measured along its normal.
double above_ramp(std::array<double, 2> p, double slope) {
  return p[0] * std::sin(slope) + p[1] * std::cos(slope);
}

TEST(WalkerAnimation, RimlessWheelRollsOnItsSpokeTips) {
  auto run = run_experiment_kept(&run_fig4_3, "fig4-3", "[trajectory]\nduration = 3.0\n");
  const auto a = read_animation(run.dir);
  ASSERT_NO_THROW(io::validate_animation_json(a));
  const double slope = a["ramp_slope"], l = 1.0;  // the default leg length
  ASSERT_EQ(a["bodies"].size(), 1u);
  const auto& shapes = a["bodies"][0]["shapes"];
  const std::size_t spokes = shapes.size() - 1;  // the last shape is the hub
  EXPECT_EQ(spokes, 8u);                         // α = π/8
  ASSERT_GT(a["times"].size(), 100u);
  double lowest_max = 0, highest_min = 1e9;
  for (const auto& frame : a["poses"]) {
    double lowest = 1e9;
    for (std::size_t i = 0; i < spokes; ++i) {
      // A spoke's tip: twice its centre (the capsule is centred halfway along the spoke).
      const double bx = 2 * shapes[i]["position"][0].get<double>();
      const double bz = 2 * shapes[i]["position"][2].get<double>();
      ASSERT_NEAR(std::hypot(bx, bz), l, 1e-12);
      lowest = std::min(lowest, above_ramp(world_xz(frame[0], bx, bz), slope));
    }
    lowest_max = std::max(lowest_max, std::abs(lowest));
    highest_min = std::min(highest_min, above_ramp({frame[0][0], frame[0][2]}, slope));
  }
  EXPECT_LT(lowest_max, 1e-9) << "the lowest spoke tip leaves the ramp";
  EXPECT_GT(highest_min, l * std::cos(std::numbers::pi / 8) - 1e-9);  // hub at least l cos α up
  const auto& last = a["poses"].back()[0];
  EXPECT_GT(last[0].get<double>(), 2.0) << "the wheel rolls downhill";
  std::filesystem::remove_all(run.dir);
}

TEST(WalkerAnimation, CompassGaitKeepsAStanceFootOnTheRamp) {
  auto run = run_experiment_kept(&run_fig4_6, "fig4-6",
                                 "[trajectory]\nsteps = 4\n[basin]\npoints = 4\nmax_steps = 4\n"
                                 "[bifurcation]\npoints = 3\nbrute_force_points = 3\n"
                                 "transient_steps = 4\nrecorded_steps = 2\n");
  const auto a = read_animation(run.dir);
  ASSERT_NO_THROW(io::validate_animation_json(a));
  const double slope = a["ramp_slope"];
  ASSERT_EQ(a["bodies"].size(), 3u);  // hip, left leg, right leg
  double worst = 0;
  for (const auto& frame : a["poses"]) {
    double nearest = 1e9;
    for (int leg = 1; leg <= 2; ++leg) {
      // The foot is a leg length (1 m by default) down the leg's −z axis.
      nearest = std::min(nearest, std::abs(above_ramp(world_xz(frame[leg], 0, -1.0), slope)));
      EXPECT_NEAR(frame[leg][0].get<double>(), frame[0][0].get<double>(), 1e-12);
    }
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 1e-9) << "no foot on the ramp in some frame";
  EXPECT_GT(a["poses"].back()[0][0].get<double>(), a["poses"][0][0][0].get<double>() + 0.5);
  std::filesystem::remove_all(run.dir);
}

TEST(WalkerAnimation, CurvedFootRollsOnItsStanceSole) {
  auto run = run_experiment_kept(&run_fig4_8, "fig4-8",
                                 "[gait]\nsteps = 20\n[rs_sweep]\npoints = 3\n[basin]\n"
                                 "points = 2\nsteps = 5\n");
  const auto a = read_animation(run.dir);
  ASSERT_NO_THROW(io::validate_animation_json(a));
  const double slope = a["ramp_slope"];
  const double l = 0.36, rs = 0.25;  // the defaults: leg length, sole radius [m]
  ASSERT_EQ(a["bodies"].size(), 3u);
  // The stance sole's arc centre, l − Rs down the leg from the hip, stays Rs above the ramp
  // (rolling without slipping keeps the contact below it).
  double worst = 0;
  for (const auto& frame : a["poses"]) {
    double nearest = 1e9;
    for (int leg = 1; leg <= 2; ++leg) {
      const double h = above_ramp(world_xz(frame[leg], 0, -(l - rs)), slope);
      nearest = std::min(nearest, std::abs(h - rs));
    }
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(a["poses"].back()[0][0].get<double>(), a["poses"][0][0][0].get<double>() + 0.3);
  std::filesystem::remove_all(run.dir);
}

}  // namespace
}  // namespace gaitlab::experiments
