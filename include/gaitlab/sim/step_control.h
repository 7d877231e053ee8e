#pragma once
/// Step-size factors of the adaptive integrators, computed without libm.
///
/// A step-size factor needs three significant digits, not sixteen, but it sits on the critical
/// path from one step to the next: the next step cannot start until h is known, and std::log
/// plus std::exp there cost a third of a Van der Pol step (bench/README.md). These
/// approximations take the exponent from the bits and a short polynomial for the rest (no
/// division, no table): deterministic, so runs stay reproducible, and the error control itself
/// (a step is accepted when its error norm is <= 1) stays exact.
#include <bit>
#include <cstdint>

namespace gaitlab::sim {

/// log2(x) for finite x > 0 to 3.2e-5 absolute: the exponent from the bits plus a degree-5
/// Chebyshev fit of log2(m) for the mantissa m in [1, 2).
inline double approx_log2(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const auto exponent = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
  const double m =
      std::bit_cast<double>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL) - 1;
  const double p =
      3.190813095599321e-05 +
      m * (1.4412674171495812 +
           m * (-0.7057041576808947 +
                m * (0.40872174405544 + m * (-0.18772263532007344 + m * 0.04342890782636502))));
  return exponent + p;
}

/// 2^y for y in [−1000, 1000] (clamped) to 7.3e-6 relative: 2^floor(y) from the bits times a
/// degree-4 Chebyshev fit of 2^f for the fraction f in [0, 1).
inline double approx_exp2(double y) {
  y = y < -1000 ? -1000 : (y > 1000 ? 1000 : y);
  const auto whole = static_cast<std::int64_t>(y);
  const std::int64_t n = static_cast<double>(whole) > y ? whole - 1 : whole;  // floor(y)
  const double f = y - static_cast<double>(n);
  const double p =
      1.000007283253654 +
      f * (0.6929312891631659 +
           f * (0.24171026246623833 + f * (0.051666877436917016 + f * 0.01367653108503972)));
  return p * std::bit_cast<double>(static_cast<std::uint64_t>(n + 1023) << 52);
}

}  // namespace gaitlab::sim
