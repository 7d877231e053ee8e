// LQR solvers on random stabilisable systems of sizes 2..50 against scipy. The systems and
// scipy's solutions come from bench/peers/lqr_scipy.py through the file named by the
// environment variable GAITLAB_LQR_SYSTEMS; each benchmark reports our time per solve,
// scipy's (scipy_us), the relative difference ‖S − S_scipy‖_F / ‖S_scipy‖_F and our
// Riccati residual. Without the file, the benchmarks are skipped with a message.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gaitlab/control/lqr.h"

namespace {

struct System {
  std::string kind;
  int n = 0, m = 0;
  double scipy_seconds = 0;
  Eigen::MatrixXd A, B, Q, R, X;
};

Eigen::MatrixXd read_matrix(std::istream& in, int rows, int cols) {
  std::string line;
  std::getline(in, line);
  std::istringstream s(line);
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) s >> M(i, j);  // numpy ravel is row-major
  return M;
}

const std::vector<System>& systems() {
  static const std::vector<System> all = [] {
    std::vector<System> out;
    const char* path = std::getenv("GAITLAB_LQR_SYSTEMS");
    if (!path) return out;
    std::ifstream in(path);
    std::string header;
    while (std::getline(in, header)) {
      System sys;
      std::istringstream h(header);
      h >> sys.kind >> sys.n >> sys.m >> sys.scipy_seconds;
      sys.A = read_matrix(in, sys.n, sys.n);
      sys.B = read_matrix(in, sys.n, sys.m);
      sys.Q = read_matrix(in, sys.n, sys.n);
      sys.R = read_matrix(in, sys.m, sys.m);
      sys.X = read_matrix(in, sys.n, sys.n);
      out.push_back(std::move(sys));
    }
    return out;
  }();
  return all;
}

/// Arg: index of the system in the file (continuous and discrete alternate, sizes 2..50).
void BM_RiccatiVsScipy(benchmark::State& state) {
  const auto& all = systems();
  const auto k = static_cast<std::size_t>(state.range(0));
  if (k >= all.size()) {
    state.SkipWithError("set GAITLAB_LQR_SYSTEMS to the output of bench/peers/lqr_scipy.py");
    return;
  }
  const System& s = all[k];
  const bool continuous = s.kind == "continuous";
  Eigen::MatrixXd S;
  for (auto _ : state) {
    S = continuous ? gaitlab::control::solve_care(s.A, s.B, s.Q, s.R)
                   : gaitlab::control::solve_dare(s.A, s.B, s.Q, s.R);
    benchmark::DoNotOptimize(S.data());
  }
  state.SetLabel(s.kind + " n=" + std::to_string(s.n) + " m=" + std::to_string(s.m));
  state.counters["rel_diff_vs_scipy"] = (S - s.X).norm() / s.X.norm();
  state.counters["residual"] = continuous ? gaitlab::control::care_residual(s.A, s.B, s.Q, s.R, S)
                                          : gaitlab::control::dare_residual(s.A, s.B, s.Q, s.R, S);
  state.counters["scipy_residual"] = continuous
                                         ? gaitlab::control::care_residual(s.A, s.B, s.Q, s.R, s.X)
                                         : gaitlab::control::dare_residual(s.A, s.B, s.Q, s.R, s.X);
  state.counters["scipy_us"] = s.scipy_seconds * 1e6;
}
BENCHMARK(BM_RiccatiVsScipy)->DenseRange(0, 9)->Unit(benchmark::kMicrosecond);

}  // namespace
