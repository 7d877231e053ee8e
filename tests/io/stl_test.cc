// Binary STL: header, count, size, and the triangles read back.
#include "gaitlab/io/stl.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include <gtest/gtest.h>

#include "gaitlab/models/curved_foot/foot_surface.h"

namespace gaitlab::io {
namespace {

TEST(BinaryStl, HeaderCountSizeAndTrianglesAreCorrect) {
  const models::FootSurface f({.cells_x = 5, .cells_y = 6});
  const auto mesh = f.mesh();
  const std::string bytes = binary_stl(mesh, "gaitlab foot", 1000.0);
  ASSERT_EQ(bytes.size(), 84 + 50 * mesh.triangles.size());
  const std::string_view view(bytes);
  EXPECT_EQ(view.substr(0, 12), "gaitlab foot");
  EXPECT_EQ(view.substr(12, 68).find_first_not_of(' '), std::string_view::npos);
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  EXPECT_EQ(count, mesh.triangles.size());
  // The last triangle's normal and first vertex, in millimetres.
  const std::size_t t = mesh.triangles.size() - 1;
  float rec[12];
  std::memcpy(rec, bytes.data() + 84 + 50 * t, 48);
  const auto n = mesh.normal(t);
  const auto& v = mesh.vertices[mesh.triangles[t][0]];
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(rec[k], static_cast<float>(n[k]));
    EXPECT_FLOAT_EQ(rec[3 + k], static_cast<float>(1000 * v[k]));
  }
  EXPECT_EQ(bytes[84 + 50 * t + 48], '\0');
  EXPECT_EQ(bytes[84 + 50 * t + 49], '\0');
}

TEST(BinaryStl, FileIsWatertightByItsOwnVertexCoordinates) {
  // What a CAM tool sees: triangles as float coordinates only. Weld equal coordinates, then
  // every directed edge must occur once and its reverse once.
  const models::FootSurface f({.cells_x = 6, .cells_y = 9});
  const std::string bytes = binary_stl(f.mesh(), "foot", 1000.0);
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  std::map<std::array<float, 3>, std::uint32_t> ids;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::uint32_t t = 0; t < count; ++t) {
    float rec[12];
    std::memcpy(rec, bytes.data() + 84 + 50 * t, 48);
    std::array<std::uint32_t, 3> v;
    for (int k = 0; k < 3; ++k) {
      const std::array<float, 3> p{rec[3 + 3 * k], rec[4 + 3 * k], rec[5 + 3 * k]};
      v[k] = ids.emplace(p, static_cast<std::uint32_t>(ids.size())).first->second;
    }
    for (int k = 0; k < 3; ++k) ++edges[{v[k], v[(k + 1) % 3]}];
  }
  EXPECT_EQ(ids.size(), 2u * 7 * 10);
  for (const auto& [e, n] : edges) {
    ASSERT_EQ(n, 1);
    ASSERT_EQ(edges.count({e.second, e.first}), 1u);
  }
}

TEST(BinaryStl, RejectsAnAsciiLookingHeaderAndWritesAtomically) {
  const models::FootSurface f({.cells_x = 2, .cells_y = 2});
  EXPECT_THROW(binary_stl(f.mesh(), "solid foot"), std::invalid_argument);
  const auto dir =
      std::filesystem::temp_directory_path() / ("gaitlab-stl-test-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  write_binary_stl(dir / "foot.stl", f.mesh(), "foot");
  std::ifstream in(dir / "foot.stl", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), binary_stl(f.mesh(), "foot"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left beside it
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gaitlab::io
