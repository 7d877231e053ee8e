#include "gaitlab/control/lqr.h"

#include <complex>
#include <limits>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

namespace gaitlab::control {
namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;

void check_sizes(const char* who, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                 const MatrixXd& R) {
  const auto n = A.rows();
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(std::string(who) + ": " + what);
  };
  if (n == 0 || A.cols() != n) fail("A must be square and non-empty");
  if (B.rows() != n || B.cols() == 0) fail("B must have as many rows as A and >= 1 column");
  if (Q.rows() != n || Q.cols() != n) fail("Q must be n x n with n = rows of A");
  if (R.rows() != B.cols() || R.cols() != B.cols()) fail("R must be m x m with m = columns of B");
}

MatrixXd symmetric(const MatrixXd& X) { return 0.5 * (X + X.transpose()); }

MatrixXd care_residual_matrix(const MatrixXd& A, const MatrixXd& G, const MatrixXd& Q,
                              const MatrixXd& S) {
  return A.transpose() * S + S * A - S * G * S + Q;
}

}  // namespace

MatrixXd solve_lyapunov(const MatrixXd& A, const MatrixXd& C) {
  // AᵀX + XA = −C. With A = U T U* (T upper triangular): T*Y + YT = −U*CU, Y = U*XU, solved
  // entry by entry in order of increasing row and column.
  const Eigen::ComplexSchur<MatrixXd> schur(A);
  const MatrixXcd& T = schur.matrixT();
  const MatrixXcd& U = schur.matrixU();
  const auto n = A.rows();
  const MatrixXcd F = -(U.adjoint() * C.cast<std::complex<double>>() * U);
  MatrixXcd Y = MatrixXcd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      std::complex<double> rhs = F(i, j);
      for (Eigen::Index k = 0; k < i; ++k) rhs -= std::conj(T(k, i)) * Y(k, j);
      for (Eigen::Index k = 0; k < j; ++k) rhs -= Y(i, k) * T(k, j);
      Y(i, j) = rhs / (std::conj(T(i, i)) + T(j, j));
    }
  }
  return symmetric((U * Y * U.adjoint()).real());
}

MatrixXd solve_stein(const MatrixXd& A, const MatrixXd& C) {
  // AᵀXA − X = −C. With A = U T U*: Y − T*YT = U*CU. Column j of P = Y T minus its diagonal
  // term (P_kj = Σ_{l<j} Y_kl T_lj) gives every entry in O(n) more work: O(n³) in all.
  const Eigen::ComplexSchur<MatrixXd> schur(A);
  const MatrixXcd& T = schur.matrixT();
  const MatrixXcd& U = schur.matrixU();
  const auto n = A.rows();
  const MatrixXcd F = U.adjoint() * C.cast<std::complex<double>>() * U;
  MatrixXcd Y = MatrixXcd::Zero(n, n);
  Eigen::VectorXcd P(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index k = 0; k < n; ++k) {
      std::complex<double> s = 0;
      for (Eigen::Index l = 0; l < j; ++l) s += Y(k, l) * T(l, j);
      P[k] = s;
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      std::complex<double> rhs = F(i, j) + std::conj(T(i, i)) * P[i];
      for (Eigen::Index k = 0; k < i; ++k) rhs += std::conj(T(k, i)) * (P[k] + Y(k, j) * T(j, j));
      Y(i, j) = rhs / (1.0 - std::conj(T(i, i)) * T(j, j));
    }
  }
  return symmetric((U * Y * U.adjoint()).real());
}

double care_residual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                     const MatrixXd& S) {
  const MatrixXd G = B * R.ldlt().solve(B.transpose());
  const MatrixXd AtS = A.transpose() * S;
  const double scale = (AtS).norm() + (S * A).norm() + (S * G * S).norm() + Q.norm();
  return care_residual_matrix(A, G, Q, S).norm() / std::max(scale, 1e-300);
}

double dare_residual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                     const MatrixXd& S) {
  const MatrixXd AtSA = A.transpose() * S * A;
  const MatrixXd AtSB = A.transpose() * S * B;
  const MatrixXd middle = AtSB * (R + B.transpose() * S * B).ldlt().solve(AtSB.transpose());
  const double scale = S.norm() + AtSA.norm() + middle.norm() + Q.norm();
  return (AtSA - middle + Q - S).norm() / std::max(scale, 1e-300);
}

MatrixXd solve_care(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                    const RiccatiOptions& opt, int* iterations) {
  check_sizes("solve_care", A, B, Q, R);
  const auto n = A.rows();
  const MatrixXd G = B * R.ldlt().solve(B.transpose());
  // The Hamiltonian H = [[A, −G], [−Q, −Aᵀ]]; its stable invariant subspace is span [I; S], the
  // kernel of sign(H) + I.
  MatrixXd Z(2 * n, 2 * n);
  Z << A, -G, -Q, -A.transpose();
  int it = 0;
  double previous_change = std::numeric_limits<double>::infinity();
  for (; it < opt.max_iterations; ++it) {
    const Eigen::PartialPivLU<MatrixXd> lu(Z);
    const MatrixXd Zi = lu.inverse();
    // Determinant scaling |det Z|^{−1/2n}, from the LU factors' log-magnitudes (no overflow).
    double log_det = 0;
    for (Eigen::Index k = 0; k < 2 * n; ++k) log_det += std::log(std::abs(lu.matrixLU()(k, k)));
    const double c = std::exp(log_det / (2.0 * n));
    if (!std::isfinite(c) || c == 0) {
      throw std::runtime_error("solve_care: the Hamiltonian is singular (eigenvalue at 0)");
    }
    const MatrixXd next = 0.5 * (Z / c + c * Zi);
    const double change = (next - Z).lpNorm<1>() / next.lpNorm<1>();
    Z = next;
    // Quadratic convergence ends in rounding noise: stop at the tolerance, or once the change
    // has stopped halving below 1e-8 (the Newton polishing recovers the last digits).
    const bool stalled = it >= 2 && change < 1e-8 && change > 0.5 * previous_change;
    previous_change = change;
    if (change <= opt.tolerance || stalled) {
      ++it;
      break;
    }
  }
  if (!Z.allFinite()) throw std::runtime_error("solve_care: the sign iteration diverged");
  MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + MatrixXd::Identity(n, n);
  rhs << Z.topLeftCorner(n, n) + MatrixXd::Identity(n, n), Z.bottomLeftCorner(n, n);
  MatrixXd S = symmetric(lhs.colPivHouseholderQr().solve(-rhs));
  // Newton–Kleinman polishing: S ← solution of (A − GS)ᵀX + X(A − GS) + Q + SGS = 0.
  double res = care_residual_matrix(A, G, Q, S).norm();
  for (int k = 0; k < opt.newton_steps; ++k) {
    const MatrixXd Ac = A - G * S;
    const MatrixXd next = solve_lyapunov(Ac, Q + S * G * S);
    const double next_res = care_residual_matrix(A, G, Q, next).norm();
    ++it;
    if (!(next_res < res)) break;
    S = next;
    res = next_res;
  }
  if (!S.allFinite()) throw std::runtime_error("solve_care: no finite solution");
  if (iterations) *iterations = it;
  return S;
}

MatrixXd solve_dare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                    const RiccatiOptions& opt, int* iterations) {
  check_sizes("solve_dare", A, B, Q, R);
  const auto n = A.rows();
  const MatrixXd I = MatrixXd::Identity(n, n);
  // Structure-preserving doubling: A_k → 0, G_k → controllability-like Gramian, H_k → S.
  MatrixXd Ak = A, Gk = B * R.ldlt().solve(B.transpose()), Hk = symmetric(Q);
  int it = 0;
  for (; it < opt.max_iterations; ++it) {
    const Eigen::PartialPivLU<MatrixXd> W(I + Gk * Hk);
    const MatrixXd WA = W.solve(Ak);  // (I + G H)⁻¹ A
    const MatrixXd WG = W.solve(Gk);  // (I + G H)⁻¹ G
    const MatrixXd H_next = symmetric(Hk + Ak.transpose() * Hk * WA);
    Gk = symmetric(Gk + Ak * WG * Ak.transpose());
    Ak = Ak * WA;
    const double change = (H_next - Hk).lpNorm<1>() / std::max(H_next.lpNorm<1>(), 1e-300);
    Hk = H_next;
    if (!Hk.allFinite()) throw std::runtime_error("solve_dare: the doubling iteration diverged");
    if (change <= opt.tolerance) {
      ++it;
      break;
    }
  }
  MatrixXd S = Hk;
  // Hewer's Newton polishing: S ← solution of Acᵀ X Ac − X + Q + KᵀRK = 0.
  double res = dare_residual(A, B, Q, R, S);
  for (int k = 0; k < opt.newton_steps; ++k) {
    const MatrixXd K = (R + B.transpose() * S * B).ldlt().solve(B.transpose() * S * A);
    const MatrixXd Ac = A - B * K;
    const MatrixXd next = solve_stein(Ac, Q + K.transpose() * R * K);
    const double next_res = dare_residual(A, B, Q, R, next);
    ++it;
    if (!(next_res < res)) break;
    S = next;
    res = next_res;
  }
  if (iterations) *iterations = it;
  return S;
}

LqrSolution lqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                double discount_rate, const RiccatiOptions& opt) {
  check_sizes("lqr", A, B, Q, R);
  if (!(discount_rate >= 0) || !std::isfinite(discount_rate)) {
    throw std::invalid_argument("lqr: discount_rate = " + std::to_string(discount_rate) +
                                " is out of range; allowed [0, inf)");
  }
  const MatrixXd As = A - 0.5 * discount_rate * MatrixXd::Identity(A.rows(), A.cols());
  LqrSolution sol;
  sol.S = solve_care(As, B, Q, R, opt, &sol.iterations);
  sol.K = R.ldlt().solve(B.transpose() * sol.S);
  sol.residual = care_residual(As, B, Q, R, sol.S);
  return sol;
}

LqrSolution dlqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                 double discount, const RiccatiOptions& opt) {
  check_sizes("dlqr", A, B, Q, R);
  if (!(discount > 0 && discount <= 1)) {
    throw std::invalid_argument("dlqr: discount = " + std::to_string(discount) +
                                " is out of range; allowed (0, 1]");
  }
  const double root = std::sqrt(discount);
  const MatrixXd As = root * A, Bs = root * B;
  LqrSolution sol;
  sol.S = solve_dare(As, Bs, Q, R, opt, &sol.iterations);
  sol.K = (R + Bs.transpose() * sol.S * Bs).ldlt().solve(Bs.transpose() * sol.S * As);
  sol.residual = dare_residual(As, Bs, Q, R, sol.S);
  return sol;
}

std::pair<MatrixXd, MatrixXd> discretize(const MatrixXd& A, const MatrixXd& B, double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) {
    throw std::invalid_argument("discretize: dt = " + std::to_string(dt) +
                                " is out of range; allowed (0, inf)");
  }
  const auto n = A.rows(), m = B.cols();
  MatrixXd M = MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * dt;
  M.topRightCorner(n, m) = B * dt;
  const MatrixXd E = M.exp();
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

}  // namespace gaitlab::control
