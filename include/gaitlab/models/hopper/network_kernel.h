#pragma once
/// The hidden layer of the hopper's network π_w (thesis 6.3) on weights packed into fixed-size,
/// zero-padded arrays: y = b2 + W2 tanh(b1 + W1 in), in two builds chosen at run time.
/// - portable: one unit at a time with libm's tanh, in the order of HopperNetwork::operator(),
///   so its outputs equal that loop's bit for bit;
/// - AVX2/FMA (x86-64 CPUs that have both): four units per instruction with a tanh of its own
///   (network_kernel_avx2.cc; within 1e-15 of libm's), several times faster. Its rounding
///   differs from the portable build's (fused multiply–adds, its tanh), so rollouts agree across
///   thread and rank counts on one CPU type, not bit for bit between CPUs with and without AVX2.
/// On SSE2 alone a vectorised double tanh is no faster than libm's (measured for 32 values:
/// Eigen's packet exp 200 ns, SLEEF's 2-wide tanh 125–280 ns, libmvec's 146 ns, libm's 280 ns;
/// with AVX2, Eigen's exp-based tanh 42 ns), hence the two builds.
/// The kernel is plain C++ on raw arrays, without Eigen or the standard library's templates,
/// so that its AVX2 translation unit cannot lend an AVX2 instantiation to the rest.
#include <cstddef>

namespace gaitlab::models {

/// W1 (9 columns of kUnits), b1, W2 (2 rows of kUnits) and b2, units past `hidden` zero.
struct PackedNetworkWeights {
  static constexpr int kInputs = 9;
  static constexpr int kUnits = 32;  // the most hidden units the packed form holds
  int hidden = 0;                    // units in use, [1, kUnits]
  alignas(32) double w1[kInputs][kUnits] = {};
  alignas(32) double b1[kUnits] = {};
  alignas(32) double w2[2][kUnits] = {};
  double b2[2] = {};
};

/// y = b2 + W2 tanh(b1 + W1 in) with the build the CPU runs fastest (see the file comment).
void evaluate_packed_network(const PackedNetworkWeights& w, const double* in, double* y);
/// The portable build.
void evaluate_packed_network_portable(const PackedNetworkWeights& w, const double* in, double* y);
/// The AVX2/FMA build; call only where packed_network_avx2_available().
void evaluate_packed_network_avx2(const PackedNetworkWeights& w, const double* in, double* y);
/// Whether this binary has the AVX2 build and the CPU runs it.
bool packed_network_avx2_available();

}  // namespace gaitlab::models
