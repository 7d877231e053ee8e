#include <algorithm>
#include <vector>

#include "gaitlab/analysis/fixed_point.h"

namespace gaitlab::analysis {

Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXd& a) {
  if (a.size() == 0) return {};
  Eigen::EigenSolver<Eigen::MatrixXd> solver(a, /*computeEigenvectors=*/false);
  std::vector<std::complex<double>> v(solver.eigenvalues().data(),
                                      solver.eigenvalues().data() + a.rows());
  std::sort(v.begin(), v.end(), [](const auto& p, const auto& q) {
    const double mp = std::abs(p), mq = std::abs(q);
    if (mp != mq) return mp > mq;
    if (p.real() != q.real()) return p.real() > q.real();
    return p.imag() > q.imag();
  });
  Eigen::VectorXcd out(a.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i) out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

}  // namespace gaitlab::analysis
