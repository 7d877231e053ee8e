// The foot solid of thesis 4.5: its surface, a watertight outward mesh, and its volume.
#include "gaitlab/models/curved_foot/foot_surface.h"

#include <cmath>

#include <gtest/gtest.h>

namespace gaitlab::models {
namespace {

TEST(FootSurface, HeightIsTheThesisSurface) {
  const FootSurface f({.frontal_radius = 0.5, .sagittal_radius = 0.2});
  EXPECT_DOUBLE_EQ(f.height(0, 0), 0.0);
  EXPECT_NEAR(f.height(0.03, 0), std::sqrt(0.25 - 0.0009) - 0.5, 1e-15);
  EXPECT_NEAR(f.height(0.01, -0.05), std::sqrt(0.25 - 1e-4) - 0.5 + std::sqrt(0.04 - 0.0025) - 0.2,
              1e-15);
  EXPECT_LT(f.height(0.02, 0.04), f.height(0.01, 0.02));  // curls up away from the centre
}

TEST(FootSurface, MeshIsClosedOrientedAndCountsAsDocumented) {
  const FootSurface f({.cells_x = 7, .cells_y = 11});
  const auto m = f.mesh();
  EXPECT_EQ(m.vertices.size(), 2u * 8 * 12);
  EXPECT_EQ(m.triangles.size(), 4u * 7 * 11 + 4u * (7 + 11));
  EXPECT_TRUE(util::is_closed_and_oriented(m));
  // Every face points out: the sole's normals down, the back's up.
  EXPECT_LT(m.normal(0)[2], 0);  // the first cell's back triangles come first, facing down
  EXPECT_LT(m.normal(1)[2], 0);
  EXPECT_GT(m.normal(2)[2], 0);  // then its sole triangles, facing up (the foot as milled)
  EXPECT_GT(m.normal(3)[2], 0);
}

TEST(FootSurface, BrokenMeshIsNotClosed) {
  const FootSurface f({.cells_x = 3, .cells_y = 3});
  auto m = f.mesh();
  m.triangles.pop_back();
  EXPECT_FALSE(util::is_closed_and_oriented(m));
  m = f.mesh();
  std::swap(m.triangles[0][1], m.triangles[0][2]);  // one face flipped
  EXPECT_FALSE(util::is_closed_and_oriented(m));
}

TEST(FootSurface, EnclosedVolumeConvergesToTheIntegralOfTheSurface) {
  FootSurface::Params p{.frontal_radius = 0.3,
                        .sagittal_radius = 0.12,
                        .half_width = 0.04,
                        .half_length = 0.08,
                        .back_depth = 0.04};
  double previous_error = 1;
  for (int cells : {4, 16, 64}) {
    p.cells_x = cells;
    p.cells_y = 2 * cells;
    const FootSurface f(p);
    const double v = util::enclosed_volume(f.mesh());
    EXPECT_GT(v, 0);
    const double error = std::abs(v / f.volume() - 1);
    EXPECT_LT(error, previous_error / 8);  // second order in the cell size (×4 cells: /16)
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-4);
}

TEST(FootSurface, InvalidParametersNameTheParameter) {
  auto message = [](FootSurface::Params p) {
    try {
      FootSurface f(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({.sagittal_radius = 0.05}).find("sagittal_radius"), std::string::npos);
  EXPECT_NE(message({.frontal_radius = 0.01}).find("frontal_radius"), std::string::npos);
  EXPECT_NE(message({.back_depth = 0.0}).find("back_depth"), std::string::npos);
  EXPECT_NE(message({.cells_x = 0}).find("cells_x"), std::string::npos);
}

}  // namespace
}  // namespace gaitlab::models
