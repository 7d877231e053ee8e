#include "gaitlab/analysis/continuation.h"

#include <algorithm>
#include <cmath>

namespace gaitlab::analysis {

double most_negative_real_eigenvalue(const Eigen::VectorXcd& e) {
  double v = 0;
  for (int k = 0; k < e.size(); ++k) {
    if (std::abs(e[k].imag()) < 1e-9) v = std::min(v, e[k].real());
  }
  return v;
}

}  // namespace gaitlab::analysis
