#pragma once
/// Binary STL output of a triangle mesh (the format CAM tools and simulators such as MuJoCo
/// load): an 80-byte header, a little-endian uint32 triangle count, then per triangle the
/// normal and three vertices as 12 float32 and a zero uint16 — 84 + 50·n bytes in all.
/// Written here rather than taken from a library: none of the Debian-packaged ones we use
/// writes STL, and the format is these few lines.
#include <filesystem>
#include <string>
#include <string_view>

#include "gaitlab/util/triangle_mesh.h"

namespace gaitlab::io {

/// The binary STL bytes of `mesh`, coordinates multiplied by `scale` (e.g. 1000 for metres
/// to millimetres). `header` is truncated or space-padded to 80 bytes and must not begin with
/// "solid" (readers take that for ASCII STL): std::invalid_argument otherwise.
std::string binary_stl(const util::TriangleMesh& mesh, std::string_view header, double scale = 1.0);

/// Writes binary_stl(mesh, header, scale) to `path` atomically (a temporary file and a
/// rename). Throws std::runtime_error naming the path on failure.
void write_binary_stl(const std::filesystem::path& path, const util::TriangleMesh& mesh,
                      std::string_view header, double scale = 1.0);

}  // namespace gaitlab::io
