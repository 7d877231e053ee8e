#pragma once
/// The one problem every contender in bench/ solves: the Van der Pol return map through the
/// section x = 0, ẋ > 0 (thesis 3.4, Fig. 3-2), μ = 0.2, at tolerance 1e-10, from the same
/// starts. bench/peers/scipy_vdp.py repeats these constants; keep the two in step.
#include <array>

namespace gaitlab::bench {

inline constexpr double kMu = 0.2;
/// Integration tolerances (rtol = atol) and the width of the final bracket around a crossing.
inline constexpr double kTolerance = 1e-10;
/// The limit cycle's crossing velocity for μ = 0.2 (Newton on our return map at tolerance
/// 1e-12; Odeint and scipy return it to within 2e-10).
inline constexpr double kFixedPointVelocity = 2.0070786528575;
/// Starting velocities on the section, x = 0: inside, on and outside the limit cycle. Each
/// benchmark iteration evaluates the return map once from each.
inline constexpr std::array<double, 5> kStarts{1.0, 1.5, kFixedPointVelocity, 2.5, 3.0};
/// Index of the fixed point in kStarts, whose return velocity the benchmarks report.
inline constexpr int kFixedPointStart = 2;
/// Longest time allowed for one return (a period is ≈ 6.3).
inline constexpr double kMaxReturnTime = 50;

}  // namespace gaitlab::bench
