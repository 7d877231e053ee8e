#include "gaitlab/models/hopper/network_kernel.h"

#include <cmath>

namespace gaitlab::models {

void evaluate_packed_network_portable(const PackedNetworkWeights& w, const double* in, double* y) {
  double y0 = w.b2[0], y1 = w.b2[1];
  for (int j = 0; j < w.hidden; ++j) {
    double a = w.b1[j];
    for (int i = 0; i < PackedNetworkWeights::kInputs; ++i) a += w.w1[i][j] * in[i];
    const double z = std::tanh(a);
    y0 += w.w2[0][j] * z;
    y1 += w.w2[1][j] * z;
  }
  y[0] = y0;
  y[1] = y1;
}

#ifdef GAITLAB_NETWORK_AVX2
bool packed_network_avx2_available() {
  static const bool available = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return available;
}
#else
bool packed_network_avx2_available() { return false; }
void evaluate_packed_network_avx2(const PackedNetworkWeights& w, const double* in, double* y) {
  evaluate_packed_network_portable(w, in, y);
}
#endif

void evaluate_packed_network(const PackedNetworkWeights& w, const double* in, double* y) {
  static const auto kernel = packed_network_avx2_available() ? &evaluate_packed_network_avx2
                                                             : &evaluate_packed_network_portable;
  kernel(w, in, y);
}

}  // namespace gaitlab::models
