#pragma once
/// The linear–quadratic regulator (thesis 2.2): for ẋ = Ax + Bu (or x_{n+1} = Ax_n + Bu_n) and
/// the cost g = xᵀQx + uᵀRu, the optimal policy is u = −Kx and the cost-to-go J = xᵀSx.
///
/// Infinite horizon: S solves the continuous algebraic Riccati equation (CARE)
///   AᵀS + SA − S B R⁻¹ Bᵀ S + Q = 0,  K = R⁻¹ Bᵀ S,
/// or the discrete one (DARE)
///   S = AᵀSA − AᵀSB (R + BᵀSB)⁻¹ BᵀSA + Q,  K = (R + BᵀSB)⁻¹ BᵀSA.
/// Discounting (thesis 2.1.2–2.1.3) is handled exactly by a change of variables: the
/// continuous cost ∫ e^{−t/τ} g dt is the undiscounted problem for A − I/(2τ); the discrete cost
/// Σ γⁿ g is the undiscounted problem for (√γ A, √γ B).
/// Finite horizon: the Riccati ODE −Ṡ = SA + AᵀS − S B R⁻¹ Bᵀ S + Q, S(T) = Q_f.
///
/// Eigen has no Riccati solver, so the solvers are written here: the CARE by the matrix sign
/// function of the Hamiltonian (Roberts 1971; Byers 1987, determinant scaling), the DARE by the
/// structure-preserving doubling algorithm (Chu, Fan & Lin 2005); both then polished by
/// Newton steps (Kleinman 1968; Hewer 1971) on Schur-based (Bartels–Stewart) Lyapunov/Stein
/// solves, each step kept only if it lowers the residual.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gaitlab/control/controlled_model.h"
#include "gaitlab/sim/simulate.h"
#include "gaitlab/sim/state.h"

namespace gaitlab::control {

/// An LQR solution: gain K (m × n, u = −Kx), cost-to-go S (n × n, symmetric, J = xᵀSx), the
/// relative Riccati residual ‖Res‖_F / (sum of the Frobenius norms of its terms), and the
/// iterations used (sign/doubling iterations + Newton polishing steps).
struct LqrSolution {
  Eigen::MatrixXd K;
  Eigen::MatrixXd S;
  double residual = 0;
  int iterations = 0;
};

/// Solver settings.
struct RiccatiOptions {
  double tolerance = 1e-14;  // relative change that ends the sign/doubling iteration, > 0
  int max_iterations = 100;  // of the sign/doubling iteration, >= 1
  int newton_steps = 3;      // polishing steps at most, >= 0
};

/// Infinite-horizon continuous LQR. `discount_rate` = 1/τ >= 0 [1/time] discounts the cost by
/// e^{−t/τ} (0: undiscounted). Requires (A − I/(2τ), B) stabilisable, (Q^{1/2}, A) detectable,
/// Q symmetric positive semidefinite, R symmetric positive definite. Throws
/// std::invalid_argument on mismatched sizes or a negative discount rate, std::runtime_error when
/// the iteration fails (e.g. the Hamiltonian has eigenvalues on the imaginary axis).
LqrSolution lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                const Eigen::MatrixXd& R, double discount_rate = 0, const RiccatiOptions& = {});

/// Infinite-horizon discrete LQR with discount γ in (0, 1] on the cost Σ γⁿ (xᵀQx + uᵀRu).
/// Same requirements as lqr() for the pair (√γ A, √γ B).
LqrSolution dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                 const Eigen::MatrixXd& R, double discount = 1, const RiccatiOptions& = {});

/// The solution S of the CARE AᵀS + SA − S B R⁻¹ Bᵀ S + Q = 0 (see lqr()).
Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                           const RiccatiOptions& = {}, int* iterations = nullptr);
/// The solution S of the DARE S = AᵀSA − AᵀSB(R + BᵀSB)⁻¹BᵀSA + Q (see dlqr()).
Eigen::MatrixXd solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                           const RiccatiOptions& = {}, int* iterations = nullptr);

/// Relative residual of a CARE solution: ‖AᵀS + SA − SBR⁻¹BᵀS + Q‖_F over the sum of the norms
/// of the four terms.
double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& S);
/// Relative residual of a DARE solution, defined like care_residual().
double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& S);

/// X solving the continuous Lyapunov equation AᵀX + XA + C = 0 (A stable, C symmetric), by
/// Bartels–Stewart on the complex Schur form of A.
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);
/// X solving the Stein (discrete Lyapunov) equation AᵀXA − X + C = 0 (A Schur stable).
Eigen::MatrixXd solve_stein(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

/// Zero-order-hold discretisation of ẋ = Ax + Bu over dt > 0: (A_d, B_d) = (e^{A dt},
/// ∫₀^dt e^{As} ds B), from the exponential of the block matrix [[A, B], [0, 0]] dt.
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> discretize(const Eigen::MatrixXd& A,
                                                       const Eigen::MatrixXd& B, double dt);

/// A linearisation ẋ ≈ f(x0, u0) + A (x − x0) + B (u − u0).
struct Linearization {
  Eigen::MatrixXd A;   // ∂f/∂x at (x0, u0)
  Eigen::MatrixXd B;   // ∂f/∂u at (x0, u0)
  Eigen::VectorXd f0;  // f(x0, u0): zero at an equilibrium
};

/// Linearises a plant about (x0, u0) by central differences with relative step h (error
/// O(h²) times the third derivative; h = 1e-6 gives ~1e-10 for smooth dynamics). h > 0.
template <ControlledModel P>
Linearization linearize(const P& plant, const typename P::State& x0, const typename P::Input& u0,
                        double t = 0, double h = 1e-6) {
  if (!(h > 0)) {
    throw std::invalid_argument("linearize: h = " + std::to_string(h) +
                                " is out of range; allowed (0, inf)");
  }
  using S = typename P::State;
  using U = typename P::Input;
  constexpr int n = S::RowsAtCompileTime;
  constexpr int m = U::RowsAtCompileTime;
  Linearization lin{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, m),
                    Eigen::VectorXd(plant.derivative(t, x0, u0))};
  for (int j = 0; j < n; ++j) {
    const double step = h * std::max(1.0, std::abs(x0[j]));
    S plus = x0, minus = x0;
    plus[j] += step;
    minus[j] -= step;
    lin.A.col(j) = (plant.derivative(t, plus, u0) - plant.derivative(t, minus, u0)) / (2 * step);
  }
  for (int j = 0; j < m; ++j) {
    const double step = h * std::max(1.0, std::abs(u0[j]));
    U plus = u0, minus = u0;
    plus[j] += step;
    minus[j] -= step;
    lin.B.col(j) = (plant.derivative(t, x0, plus) - plant.derivative(t, x0, minus)) / (2 * step);
  }
  return lin;
}

/// The finite-horizon LQR solution sampled at times t_k: S(t_k) and K(t_k) = R⁻¹BᵀS(t_k).
template <int N, int M>
struct FiniteHorizonLqr {
  std::vector<double> t;
  std::vector<Eigen::Matrix<double, N, N>> S;
  std::vector<Eigen::Matrix<double, M, N>> K;
};

/// Integrates the Riccati ODE −Ṡ = SA + AᵀS − S B R⁻¹ Bᵀ S + Q backward from S(T) = Q_f
/// (thesis 2.2, terminal cost h(x) = xᵀQ_f x) with the adaptive Dormand–Prince integrator, and
/// returns S and K at `samples` >= 2 evenly spaced times in [0, T]. T > 0 [time].
/// `discount_rate` = 1/τ >= 0 [1/time] discounts the running and terminal costs by e^{−t/τ}:
/// the same ODE with A − I/(2τ) (so a long horizon tends to lqr(A, B, Q, R, 1/τ)).
template <int N, int M>
FiniteHorizonLqr<N, M> finite_horizon_lqr(const Eigen::Matrix<double, N, N>& A,
                                          const Eigen::Matrix<double, N, M>& B,
                                          const Eigen::Matrix<double, N, N>& Q,
                                          const Eigen::Matrix<double, M, M>& R,
                                          const Eigen::Matrix<double, N, N>& Qf, double T,
                                          int samples = 101, double tolerance = 1e-11,
                                          double discount_rate = 0) {
  if (!(discount_rate >= 0) || !std::isfinite(discount_rate)) {
    throw std::invalid_argument(
        "finite_horizon_lqr: discount_rate = " + std::to_string(discount_rate) +
        " is out of range; allowed [0, inf)");
  }
  if (!(T > 0) || !std::isfinite(T)) {
    throw std::invalid_argument("finite_horizon_lqr: T = " + std::to_string(T) +
                                " is out of range; allowed (0, inf)");
  }
  if (samples < 2) {
    throw std::invalid_argument("finite_horizon_lqr: samples = " + std::to_string(samples) +
                                " is out of range; allowed [2, inf)");
  }
  using Mat = Eigen::Matrix<double, N, N>;
  const Eigen::Matrix<double, M, M> R_inv = R.inverse();
  const Mat G = B * R_inv * B.transpose();
  // The state is S stacked column-wise, in reversed time s = T − t.
  struct RiccatiFlow {
    using State = sim::StateVector<N * N>;
    Mat A, G, Q;
    State derivative(double, const State& x) const {
      const Eigen::Map<const Mat> S(x.data());
      Mat dS = S * A + A.transpose() * S - S * G * S + Q;
      return State(Eigen::Map<const Eigen::Matrix<double, N * N, 1>>(dS.data()));
    }
  };
  const RiccatiFlow flow{A - 0.5 * discount_rate * Mat::Identity(), G, Q};
  sim::SimulationOptions options;
  options.integrator.rtol = options.integrator.atol = tolerance;
  FiniteHorizonLqr<N, M> out;
  typename RiccatiFlow::State x(Eigen::Map<const Eigen::Matrix<double, N * N, 1>>(Qf.data()));
  std::vector<double> s_times(samples);
  std::vector<Mat> S_rev(samples);
  S_rev[0] = Qf;
  s_times[0] = 0;
  for (int k = 1; k < samples; ++k) {
    s_times[k] = T * k / (samples - 1);
    options.t_final = s_times[k];
    const auto r = sim::simulate(flow, x, s_times[k - 1], options);
    if (r.status != sim::Status::kReachedFinalTime) {
      throw std::runtime_error("finite_horizon_lqr: integration failed: " +
                               std::string(sim::to_string(r.status)));
    }
    x = r.x;
    S_rev[k] = Eigen::Map<const Mat>(x.data());
  }
  for (int k = samples - 1; k >= 0; --k) {
    out.t.push_back(T - s_times[k]);
    const Mat S = 0.5 * (S_rev[k] + S_rev[k].transpose());
    out.S.push_back(S);
    out.K.push_back(R_inv * B.transpose() * S);
  }
  return out;
}

}  // namespace gaitlab::control
