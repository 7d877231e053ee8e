// The AVX2/FMA build of the packed network (network_kernel.h), compiled with -mavx2 -mfma
// when GAITLAB_NETWORK_AVX2 is set. It holds no inline function another file could share, and
// its tanh is written here in intrinsics: libmvec's AVX2 tanh took a quarter of a rollout
// (perf, bench/README.md), and Eigen's vectorised exp cannot be used in this file without its
// templates' AVX2 instantiations becoming visible to the rest of the program.
#include <immintrin.h>

#include "gaitlab/models/hopper/network_kernel.h"

namespace gaitlab::models {
namespace {

/// exp(x) for x in [−40, 0], four at a time: x = k ln 2 + r with k = round(x / ln 2) and
/// |r| <= ln2 / 2 (Cody–Waite, ln 2 in two parts), e^r by its Taylor polynomial of degree 13
/// (truncation below 5e-18 relative), 2^k from the exponent bits.
__m256d exp_nonpositive(__m256d x) {
  const __m256d k = _mm256_round_pd(_mm256_mul_pd(x, _mm256_set1_pd(1.4426950408889634)),
                                    _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  __m256d r = _mm256_fnmadd_pd(k, _mm256_set1_pd(6.93147180369123816490e-01), x);
  r = _mm256_fnmadd_pd(k, _mm256_set1_pd(1.90821492927058770002e-10), r);
  constexpr double kInverseFactorials[] = {1.0 / 6227020800.0,
                                           1.0 / 479001600.0,
                                           1.0 / 39916800.0,
                                           1.0 / 3628800.0,
                                           1.0 / 362880.0,
                                           1.0 / 40320.0,
                                           1.0 / 5040.0,
                                           1.0 / 720.0,
                                           1.0 / 120.0,
                                           1.0 / 24.0,
                                           1.0 / 6.0,
                                           0.5,
                                           1.0,
                                           1.0};
  __m256d p = _mm256_set1_pd(kInverseFactorials[0]);
  for (int i = 1; i < 14; ++i) p = _mm256_fmadd_pd(p, r, _mm256_set1_pd(kInverseFactorials[i]));
  // 2^k for integral k in [−58, 0]: k + 1.5·2^52 holds k in its low mantissa bits.
  const __m256d magic = _mm256_set1_pd(6755399441055744.0);
  const __m256i ki =
      _mm256_sub_epi64(_mm256_castpd_si256(_mm256_add_pd(k, magic)), _mm256_castpd_si256(magic));
  const __m256i bits = _mm256_slli_epi64(_mm256_add_epi64(ki, _mm256_set1_epi64x(1023)), 52);
  return _mm256_mul_pd(p, _mm256_castsi256_pd(bits));
}

/// tanh(a) = sign(a) (1 − e)/(1 + e), e = exp(−2|a|), |a| clamped to 20 (where tanh rounds to
/// 1); NaN passes through the clamp (max/min return their second operand, a, for NaN).
__m256d tanh4(__m256d a) {
  const __m256d sign_bit = _mm256_set1_pd(-0.0);
  const __m256d sign = _mm256_and_pd(a, sign_bit);
  const __m256d magnitude = _mm256_min_pd(_mm256_set1_pd(20.0), _mm256_andnot_pd(sign_bit, a));
  const __m256d e = exp_nonpositive(_mm256_mul_pd(_mm256_set1_pd(-2.0), magnitude));
  const __m256d one = _mm256_set1_pd(1.0);
  return _mm256_or_pd(_mm256_div_pd(_mm256_sub_pd(one, e), _mm256_add_pd(one, e)), sign);
}

}  // namespace

void evaluate_packed_network_avx2(const PackedNetworkWeights& w, const double* in, double* y) {
  constexpr int kBlocks = PackedNetworkWeights::kUnits / 4;
  const int blocks = (w.hidden + 3) / 4;  // padded units add exactly 0: skip whole blocks
  __m256d y0 = _mm256_setzero_pd(), y1 = _mm256_setzero_pd();
  for (int b = 0; b < blocks && b < kBlocks; ++b) {
    __m256d a = _mm256_loadu_pd(w.b1 + 4 * b);
    for (int i = 0; i < PackedNetworkWeights::kInputs; ++i) {
      a = _mm256_fmadd_pd(_mm256_loadu_pd(w.w1[i] + 4 * b), _mm256_set1_pd(in[i]), a);
    }
    const __m256d z = tanh4(a);
    y0 = _mm256_fmadd_pd(_mm256_loadu_pd(w.w2[0] + 4 * b), z, y0);
    y1 = _mm256_fmadd_pd(_mm256_loadu_pd(w.w2[1] + 4 * b), z, y1);
  }
  alignas(32) double s0[4], s1[4];
  _mm256_store_pd(s0, y0);
  _mm256_store_pd(s1, y1);
  y[0] = w.b2[0] + ((s0[0] + s0[1]) + (s0[2] + s0[3]));
  y[1] = w.b2[1] + ((s1[0] + s1[1]) + (s1[2] + s1[3]));
}

}  // namespace gaitlab::models
