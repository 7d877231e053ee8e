// LQR: closed forms (double integrator, scalar systems, the scalar Riccati ODE), the Riccati
// residual on random stabilisable systems, discounting, discretisation and linearisation.
#include "gaitlab/control/lqr.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "gaitlab/models/double_integrator/double_integrator.h"
#include "gaitlab/models/pendulum/pendulum.h"
#include "gaitlab/util/random.h"

namespace gaitlab::control {
namespace {

using Eigen::MatrixXd;

MatrixXd random_matrix(Rng& rng, int rows, int cols) {
  MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) M(i, j) = rng.normal();
  return M;
}

TEST(Lqr, DoubleIntegratorGainIsOneRootThree) {
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const auto sol = lqr(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1));
  EXPECT_NEAR(sol.K(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(sol.K(0, 1), std::sqrt(3.0), 1e-12);
  MatrixXd S(2, 2);
  S << std::sqrt(3.0), 1, 1, std::sqrt(3.0);
  EXPECT_LT((sol.S - S).norm(), 1e-12);
  EXPECT_LT(sol.residual, 1e-14);
}

TEST(Lqr, ScalarDiscountedClosedForm) {
  // ẋ = a x + b u, cost ∫ e^{−ρt}(q x² + r u²): s solves 2(a − ρ/2)s − b²s²/r + q = 0.
  const double a = 0.7, b = 2.0, q = 3.0, r = 0.5, rho = 0.4;
  const double as = a - rho / 2;
  const double s = r * (as + std::sqrt(as * as + b * b * q / r)) / (b * b);
  const auto sol = lqr(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, b),
                       MatrixXd::Constant(1, 1, q), MatrixXd::Constant(1, 1, r), rho);
  EXPECT_NEAR(sol.S(0, 0), s, 1e-12 * s);
  EXPECT_NEAR(sol.K(0, 0), b * s / r, 1e-12 * s);
}

TEST(Lqr, RandomSystemsSatisfyTheRiccatiEquationAndStabilise) {
  Rng rng(7, 0);
  for (int n : {2, 5, 10, 20, 40}) {
    const int m = 1 + n / 4;
    const MatrixXd A = random_matrix(rng, n, n);
    const MatrixXd B = random_matrix(rng, n, m);
    const MatrixXd L = random_matrix(rng, n, n);
    const MatrixXd Q = L * L.transpose() / n + 0.1 * MatrixXd::Identity(n, n);
    const MatrixXd M = random_matrix(rng, m, m);
    const MatrixXd R = M * M.transpose() + MatrixXd::Identity(m, m);
    const auto sol = lqr(A, B, Q, R);
    EXPECT_LT(sol.residual, 1e-12) << "n = " << n;
    EXPECT_LT((sol.S - sol.S.transpose()).norm(), 1e-12 * sol.S.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(sol.S).eigenvalues().minCoeff(), 0);
    const Eigen::VectorXcd closed = (A - B * sol.K).eigenvalues();
    EXPECT_LT(closed.real().maxCoeff(), 0) << "n = " << n;
  }
}

TEST(Dlqr, RandomSystemsSatisfyTheRiccatiEquationAndStabilise) {
  Rng rng(11, 0);
  for (int n : {2, 5, 10, 20, 40}) {
    const int m = 1 + n / 4;
    const MatrixXd A = random_matrix(rng, n, n) / std::sqrt(n);  // spectral radius ≈ 1
    const MatrixXd B = random_matrix(rng, n, m);
    const MatrixXd L = random_matrix(rng, n, n);
    const MatrixXd Q = L * L.transpose() / n + 0.1 * MatrixXd::Identity(n, n);
    const MatrixXd R = MatrixXd::Identity(m, m);
    const auto sol = dlqr(A, B, Q, R);
    EXPECT_LT(sol.residual, 1e-12) << "n = " << n;
    const Eigen::VectorXcd closed = (A - B * sol.K).eigenvalues();
    EXPECT_LT(closed.cwiseAbs().maxCoeff(), 1) << "n = " << n;
  }
}

TEST(Dlqr, DiscountIsTheScaledProblem) {
  // Discounted scalar DARE: s = q + γa²s − γ²a²b²s²/(r + γb²s); check the fixed point directly.
  const double a = 1.2, b = 0.5, q = 1, r = 2, gamma = 0.9;
  const auto sol = dlqr(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, b),
                        MatrixXd::Constant(1, 1, q), MatrixXd::Constant(1, 1, r), gamma);
  const double s = sol.S(0, 0);
  EXPECT_NEAR(s, q + gamma * a * a * s - std::pow(gamma * a * b * s, 2) / (r + gamma * b * b * s),
              1e-12 * s);
  EXPECT_NEAR(sol.K(0, 0), gamma * a * b * s / (r + gamma * b * b * s), 1e-12);
}

TEST(Dlqr, SmallStepApproachesTheContinuousSolution) {
  // Σ (Q dt, R dt) over the ZOH discretisation → ∫ g dt as dt → 0; the error is O(dt).
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const auto cont = lqr(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1));
  double previous = 1e9;
  for (double dt : {0.1, 0.01, 0.001}) {
    const auto [Ad, Bd] = discretize(A, B, dt);
    const auto disc = dlqr(Ad, Bd, dt * MatrixXd::Identity(2, 2), dt * MatrixXd::Identity(1, 1));
    const double err = (disc.K - cont.K).norm();
    EXPECT_LT(err, 2 * dt);
    EXPECT_LT(err, previous);
    previous = err;
  }
}

TEST(Lyapunov, SolvesBothEquations) {
  Rng rng(3, 0);
  const int n = 12;
  MatrixXd A = random_matrix(rng, n, n);
  A -= (A.eigenvalues().real().maxCoeff() + 1) * MatrixXd::Identity(n, n);  // stable
  const MatrixXd L = random_matrix(rng, n, n);
  const MatrixXd C = L * L.transpose();
  const MatrixXd X = solve_lyapunov(A, C);
  EXPECT_LT((A.transpose() * X + X * A + C).norm(), 1e-11 * C.norm());
  const MatrixXd Ad = A / (A.eigenvalues().cwiseAbs().maxCoeff() * 1.1);  // Schur stable
  const MatrixXd Y = solve_stein(Ad, C);
  EXPECT_LT((Ad.transpose() * Y * Ad - Y + C).norm(), 1e-11 * C.norm());
}

TEST(FiniteHorizonLqr, ScalarRiccatiOdeClosedForm) {
  // In reversed time σ = T − t the scalar ODE is ds/dσ = 2as − (b²/r)s² + q, s(0) = s_T.
  // With s = s∞ + 1/z it becomes linear: dz/dσ = −2a_c z + b²/r, a_c = a − b²s∞/r < 0.
  const double a = 0.5, b = 1, q = 2, r = 1, sT = 5, T = 3;
  const double s_inf = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
  const double ac = a - b * b * s_inf / r;
  auto exact = [&](double t) {
    const double z0 = 1 / (sT - s_inf), z_star = b * b / (2 * r * ac);
    return s_inf + 1 / (z_star + (z0 - z_star) * std::exp(-2 * ac * (T - t)));
  };
  const auto sol =
      finite_horizon_lqr<1, 1>(Eigen::Matrix<double, 1, 1>(a), Eigen::Matrix<double, 1, 1>(b),
                               Eigen::Matrix<double, 1, 1>(q), Eigen::Matrix<double, 1, 1>(r),
                               Eigen::Matrix<double, 1, 1>(sT), T, 31);
  ASSERT_EQ(sol.t.size(), 31u);
  EXPECT_DOUBLE_EQ(sol.t.front(), 0);
  EXPECT_DOUBLE_EQ(sol.t.back(), T);
  EXPECT_NEAR(sol.S.back()(0, 0), sT, 1e-14);
  for (std::size_t k = 0; k < sol.t.size(); ++k) {
    EXPECT_NEAR(sol.S[k](0, 0), exact(sol.t[k]), 1e-8) << "t = " << sol.t[k];
  }
}

TEST(FiniteHorizonLqr, LongHorizonReachesTheAlgebraicSolution) {
  Eigen::Matrix2d A, Q = Eigen::Matrix2d::Identity(), Qf = Eigen::Matrix2d::Zero();
  A << 0, 1, 0, 0;
  const Eigen::Vector2d B(0, 1);
  const auto sol = finite_horizon_lqr<2, 1>(A, B, Q, Eigen::Matrix<double, 1, 1>(1.0), Qf, 30.0, 3);
  EXPECT_NEAR(sol.K.front()(0, 0), 1.0, 1e-8);
  EXPECT_NEAR(sol.K.front()(0, 1), std::sqrt(3.0), 1e-8);
  EXPECT_LT(sol.S.back().norm(), 1e-15);
}

TEST(FiniteHorizonLqr, DiscountedLongHorizonReachesTheDiscountedAlgebraicSolution) {
  Eigen::Matrix2d A, Q = Eigen::Matrix2d::Identity(), Qf = Eigen::Matrix2d::Zero();
  A << 0, 1, 0, 0;
  const Eigen::Vector2d B(0, 1);
  const double rate = 0.7;  // 1/τ [1/s]
  const auto sol =
      finite_horizon_lqr<2, 1>(A, B, Q, Eigen::Matrix<double, 1, 1>(1.0), Qf, 40.0, 3, 1e-11, rate);
  const auto inf = lqr(A, B, Q, Eigen::Matrix<double, 1, 1>(1.0), rate);
  EXPECT_LT((sol.S.front() - inf.S).cwiseAbs().maxCoeff(), 1e-8);
  // Discounting changes the answer: the undiscounted gain is [1, √3].
  EXPECT_GT(std::abs(sol.K.front()(0, 1) - std::sqrt(3.0)), 1e-3);
  const Eigen::Matrix<double, 1, 1> R(1.0);
  EXPECT_THROW((finite_horizon_lqr<2, 1>(A, B, Q, R, Qf, 1.0, 3, 1e-11, -1.0)),
               std::invalid_argument);
}

TEST(Linearize, PendulumAboutUprightAndDoubleIntegratorExactly) {
  const models::Pendulum pendulum;
  const auto lin =
      linearize(pendulum, models::Pendulum::State(0.0, 0.0), models::Pendulum::Input(0.0));
  EXPECT_NEAR(lin.A(0, 0), 0, 1e-9);
  EXPECT_NEAR(lin.A(0, 1), 1, 1e-9);
  EXPECT_NEAR(lin.A(1, 0), 9.8, 1e-7);  // g/l: upright is unstable
  EXPECT_NEAR(lin.B(1, 0), 1, 1e-9);
  EXPECT_LT(lin.f0.norm(), 1e-15);
  const auto down =
      linearize(pendulum, models::Pendulum::State(M_PI, 0.0), models::Pendulum::Input(0.0));
  EXPECT_NEAR(down.A(1, 0), -9.8, 1e-7);  // hanging: a stable oscillator
  const models::DoubleIntegrator di;
  const auto dl = linearize(di, models::DoubleIntegrator::State(0.3, -1.0),
                            models::DoubleIntegrator::Input(2.0));
  EXPECT_NEAR(dl.A(0, 1), 1, 1e-9);  // rounding ~ eps/h
  EXPECT_NEAR(dl.B(1, 0), 1, 1e-9);
}

TEST(Lqr, RejectsBadArguments) {
  const MatrixXd I = MatrixXd::Identity(2, 2);
  EXPECT_THROW(lqr(I, MatrixXd::Ones(3, 1), I, MatrixXd::Identity(1, 1)), std::invalid_argument);
  EXPECT_THROW(lqr(I, MatrixXd::Ones(2, 1), I, MatrixXd::Identity(1, 1), -1),
               std::invalid_argument);
  EXPECT_THROW(dlqr(I, MatrixXd::Ones(2, 1), I, MatrixXd::Identity(1, 1), 1.5),
               std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::control
