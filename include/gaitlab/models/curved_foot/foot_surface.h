#pragma once
/// The sole of the curved-foot walker (thesis 4.5): the surface
///   z(x, y) = sqrt(Rf² − x²) − Rf + sqrt(Rs² − y²) − Rs,
/// x lateral (the frontal radius Rf), y fore-aft (the sagittal radius Rs). As the formula is
/// written (z <= 0, its maximum 0 at the centre) z points out of the sole: the foot as it is
/// milled, sole up. The closed solid a machinist can mill or a simulator can load (turned
/// over) is the sole on top, a flat back at z = −back_depth, and side walls around a
/// rectangular outline. Shared by `gaitlab design-feet` and the 3D walker's meshes.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/util/triangle_mesh.h"

namespace gaitlab::models {

/// The foot's surface and solid; lengths in metres.
struct FootSurface {
  struct Params {
    double frontal_radius = 0.75;   // Rf [m], > half_width
    double sagittal_radius = 0.25;  // Rs [m], > half_length
    double half_width = 0.03;       // outline |x| <= half_width [m], > 0
    double half_length = 0.06;      // outline |y| <= half_length [m], > 0
    double back_depth = 0.02;       // flat back at z = −back_depth [m], below the sole's
                                    // lowest point (the outline's corners)
    int cells_x = 40;               // grid cells across the width, in [1, 4096]
    int cells_y = 80;               // grid cells along the length, in [1, 4096]
  };

  Params p;

  /// Throws std::invalid_argument naming the parameter and its allowed range.
  explicit FootSurface(Params params) : p(params) {
    require_finite_parameter(p.half_width > 0, "FootSurface", "half_width", p.half_width,
                             "(0, inf) m");
    require_finite_parameter(p.half_length > 0, "FootSurface", "half_length", p.half_length,
                             "(0, inf) m");
    require_finite_parameter(p.frontal_radius > p.half_width, "FootSurface", "frontal_radius (Rf)",
                             p.frontal_radius, "(half_width, inf) m");
    require_finite_parameter(p.sagittal_radius > p.half_length, "FootSurface",
                             "sagittal_radius (Rs)", p.sagittal_radius, "(half_length, inf) m");
    require_finite_parameter(p.cells_x >= 1 && p.cells_x <= 4096, "FootSurface", "cells_x",
                             p.cells_x, "[1, 4096]");
    require_finite_parameter(p.cells_y >= 1 && p.cells_y <= 4096, "FootSurface", "cells_y",
                             p.cells_y, "[1, 4096]");
    const double corner = -height(p.half_width, p.half_length);
    // Built with append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    std::string range("(");
    range.append(std::to_string(corner))
        .append(", inf) m: below the sole at the outline's corners");
    require_finite_parameter(p.back_depth > corner, "FootSurface", "back_depth", p.back_depth,
                             range);
  }

  /// The sole's height z(x, y) [m] (thesis 4.5), for |x| <= Rf, |y| <= Rs.
  double height(double x, double y) const {
    const double rf = p.frontal_radius, rs = p.sagittal_radius;
    return std::sqrt(rf * rf - x * x) - rf + std::sqrt(rs * rs - y * y) - rs;
  }

  /// Exact volume of the solid [m³]: ∫∫ (z + back_depth) over the outline, with
  /// ∫_{-w}^{w} sqrt(R² − x²) dx = w sqrt(R² − w²) + R² asin(w/R).
  double volume() const {
    auto arc_integral = [](double r, double w) {
      return w * std::sqrt(r * r - w * w) + r * r * std::asin(w / r);
    };
    const double w = p.half_width, l = p.half_length;
    const double area = 4 * w * l;
    const double fx = arc_integral(p.frontal_radius, w) - 2 * w * p.frontal_radius;
    const double gy = arc_integral(p.sagittal_radius, l) - 2 * l * p.sagittal_radius;
    return area * p.back_depth + (2 * l * fx + 2 * w * gy);
  }

  /// The closed, outward-oriented mesh of the solid: (cells_x + 1)(cells_y + 1) vertices on
  /// the sole and as many on the back, 4·cells_x·cells_y + 4(cells_x + cells_y) triangles.
  util::TriangleMesh mesh() const {
    const int nx = p.cells_x + 1, ny = p.cells_y + 1;
    util::TriangleMesh m;
    m.vertices.reserve(2 * static_cast<std::size_t>(nx) * ny);
    for (int layer = 0; layer < 2; ++layer) {
      for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
          const double x = -p.half_width + 2 * p.half_width * i / p.cells_x;
          const double y = -p.half_length + 2 * p.half_length * j / p.cells_y;
          m.vertices.emplace_back(x, y, layer == 0 ? height(x, y) : -p.back_depth);
        }
      }
    }
    const auto sole = [&](int i, int j) { return static_cast<std::uint32_t>(j * nx + i); };
    const auto back = [&](int i, int j) {
      return static_cast<std::uint32_t>(nx * ny + j * nx + i);
    };
    // A quad a, b, c, d clockwise seen from outside (counter-clockwise seen from inside), as
    // two outward-facing triangles.
    const auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
      m.triangles.push_back({a, c, b});
      m.triangles.push_back({a, d, c});
    };
    for (int j = 0; j + 1 < ny; ++j) {
      for (int i = 0; i + 1 < nx; ++i) {
        quad(back(i, j), back(i + 1, j), back(i + 1, j + 1), back(i, j + 1));  // faces −z
        quad(sole(i, j), sole(i, j + 1), sole(i + 1, j + 1), sole(i + 1, j));  // faces +z
      }
    }
    const int ix = nx - 1, jy = ny - 1;
    for (int i = 0; i + 1 < nx; ++i) {
      quad(sole(i, 0), sole(i + 1, 0), back(i + 1, 0), back(i, 0));      // y = −l
      quad(sole(i + 1, jy), sole(i, jy), back(i, jy), back(i + 1, jy));  // y = +l
    }
    for (int j = 0; j + 1 < ny; ++j) {
      quad(sole(0, j + 1), sole(0, j), back(0, j), back(0, j + 1));      // x = −w
      quad(sole(ix, j), sole(ix, j + 1), back(ix, j + 1), back(ix, j));  // x = +w
    }
    return m;
  }
};

}  // namespace gaitlab::models
