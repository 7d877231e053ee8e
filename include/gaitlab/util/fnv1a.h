#pragma once
/// FNV-1a, 64 bit (Fowler, Noll & Vo): a fingerprint of bytes for checkpoints to recognise the
/// points and settings they were written with. Not cryptographic: it detects a change, not an
/// adversary. Written here because it is five lines and Debian has no header-only package of it.
#include <bit>
#include <cstdint>
#include <span>
#include <string_view>

namespace gaitlab::util {

inline constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ULL;
inline constexpr std::uint64_t kFnv1aPrime = 0x100000001b3ULL;

/// The hash of `text`, continuing from `h`.
constexpr std::uint64_t fnv1a(std::string_view text, std::uint64_t h = kFnv1aOffset) {
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnv1aPrime;
  }
  return h;
}

/// The hash of the bit patterns of `values`, each least significant byte first (the same on
/// every platform), continuing from `h`.
inline std::uint64_t fnv1a(std::span<const double> values, std::uint64_t h = kFnv1aOffset) {
  for (const double x : values) {
    std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    for (int b = 0; b < 8; ++b) {
      h ^= bits & 0xff;
      h *= kFnv1aPrime;
      bits >>= 8;
    }
  }
  return h;
}

}  // namespace gaitlab::util
