#include "gaitlab/io/stl.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "gaitlab/io/results.h"

namespace gaitlab::io {
namespace {

static_assert(std::endian::native == std::endian::little,
              "binary STL is little-endian; this writer copies native bytes");

void put_float(std::string& out, double v) {
  const float f = static_cast<float>(v);
  char bytes[4];
  std::memcpy(bytes, &f, 4);
  out.append(bytes, 4);
}

}  // namespace

std::string binary_stl(const util::TriangleMesh& mesh, std::string_view header, double scale) {
  if (header.substr(0, 5) == "solid") {
    throw std::invalid_argument("binary_stl: header must not begin with \"solid\"");
  }
  if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("binary_stl: more than 2^32 - 1 triangles");
  }
  std::string out(header.substr(0, 80));
  out.resize(80, ' ');
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  char bytes[4];
  std::memcpy(bytes, &count, 4);
  out.append(bytes, 4);
  out.reserve(84 + 50 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d n = mesh.normal(t);
    for (int k = 0; k < 3; ++k) put_float(out, n[k]);
    for (const std::uint32_t v : mesh.triangles[t]) {
      for (int k = 0; k < 3; ++k) put_float(out, scale * mesh.vertices[v][k]);
    }
    out.append(2, '\0');
  }
  return out;
}

void write_binary_stl(const std::filesystem::path& path, const util::TriangleMesh& mesh,
                      std::string_view header, double scale) {
  write_file_atomically(path, binary_stl(mesh, header, scale));
}

}  // namespace gaitlab::io
