#pragma once
/// Taylor-series integration of models that provide their Taylor jet: Jorba & Zou 2005, "A
/// software package for the numerical integration of ODEs by means of high-order Taylor
/// methods" (Experimental Mathematics 14(1)), as in heyoka and TaylorIntegration.jl.
///
/// A step from (t, x) computes the normalised Taylor coefficients c_k = x^(k)(t)/k!,
/// k = 0..p, of the solution through (t, x) by the model's own recurrences (automatic
/// differentiation: Cauchy products of the coefficients), and evaluates the polynomial
/// Σ c_k·τ^k. The step is chosen from the coefficients themselves, so that the last two terms
/// are at the tolerance (Jorba–Zou's rule, below): no step is ever rejected, and the dense
/// output is the step's own polynomial, of the step's full order.
///
/// The model concept (TaylorModel) adds to a ContinuousModel a jet of compile-time order P,
///
///   template <int P>
///   void taylor_jet(double t, const State& x, std::span<State, P + 1> c) const;
///
/// which writes c[k] = x^(k)(t)/k!, k = 0..P, into the caller's storage (the stepper's
/// fixed-size array): no heap allocation, and every Cauchy product has a compile-time length,
/// so with the helpers below (for_each_order, TaylorSequence, cauchy) the whole recurrence
/// unrolls into straight-line code, half the instructions of the same loops with run-time
/// bounds. The stepper instantiates the jet for every order in [kMinTaylorOrder,
/// kMaxTaylorOrder] and picks one at run time.
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstring>
#include <limits>
#include <span>
#include <utility>

#include <Eigen/Core>

#include "gaitlab/sim/flatten.h"
#include "gaitlab/sim/hybrid_model.h"
#include "gaitlab/sim/step_control.h"

namespace gaitlab::sim {

/// The highest order a Taylor jet is instantiated at.
inline constexpr int kMaxTaylorOrder = 28;
/// The lowest: the error estimate needs the last two coefficients, c_{p−1} and c_p.
inline constexpr int kMinTaylorOrder = 2;

/// 1/(k + 1) for k = 0..kMaxTaylorOrder: the recurrences' x_{k+1} = (…)_k/(k + 1) multiply by
/// it rather than divide (a division would sit on the recurrence's serial chain).
inline constexpr std::array<double, kMaxTaylorOrder + 1> kTaylorInverse = [] {
  std::array<double, kMaxTaylorOrder + 1> a{};
  for (int k = 0; k <= kMaxTaylorOrder; ++k) a[k] = 1.0 / (k + 1);
  return a;
}();

/// A ContinuousModel that also gives its Taylor jet (see the file comment).
template <class M>
concept TaylorModel = ContinuousModel<M> &&
    requires(const M& m, double t, const typename M::State& x,
             std::span<typename M::State, kMinTaylorOrder + 1> c) {
  m.template taylor_jet<kMinTaylorOrder>(t, x, c);
};

/// Calls f.template operator()<k>() for k = 0, 1, ..., P − 1, in order: the loop over the
/// orders of a jet with k a compile-time constant, so that the sums inside have fixed lengths.
template <int P, class F>
[[gnu::always_inline]] inline void for_each_order(F&& f) {
  [&]<int... K>(std::integer_sequence<int, K...>) { (f.template operator()<K>(), ...); }
  (std::make_integer_sequence<int, P>{});
}

/// Σ_{i<n} a[i]·b[i] for a compile-time n, unrolled, two products at a time in the two lanes of
/// a 16-byte vector (GCC's and Clang's vector extension; SSE2 on x86-64): the compiler does not
/// vectorize a floating-point sum itself, since that reorders it. Deterministic.
template <int n>
[[gnu::always_inline]] inline double taylor_dot(const double* a, const double* b) {
  if constexpr (n <= 0) {
    return 0.0;
  } else if constexpr (n == 1) {
    return a[0] * b[0];
  } else {
    using Lanes = double __attribute__((vector_size(16)));
    auto load = [](const double* p) {
      Lanes v;
      std::memcpy(&v, p, sizeof v);
      return v;
    };
    const Lanes sum = [&]<int... I>(std::integer_sequence<int, I...>) {
      return (Lanes{0, 0} + ... + (load(a + 2 * I) * load(b + 2 * I)));
    }
    (std::make_integer_sequence<int, n / 2>{});
    double s = sum[0] + sum[1];
    if constexpr (n % 2 == 1) s += a[n - 1] * b[n - 1];
    return s;
  }
}

/// The coefficients a_0..a_P of one series in a jet, stored forwards and backwards, so that a
/// run of Cauchy-product terms a_j·b_{k−j} reads both factors in increasing addresses.
template <int P>
struct TaylorSequence {
  std::array<double, P + 1> fwd;  // fwd[k] = a_k
  std::array<double, P + 1> bwd;  // bwd[P − k] = a_k
  void set(int k, double v) {
    fwd[k] = v;
    bwd[P - k] = v;
  }
  double operator[](int k) const { return fwd[k]; }
};

/// Σ_{j = lo..hi} a_j·b_{k−j}, part of the k-th coefficient of the product a·b (0 when
/// hi < lo); a jet splits its products this way to add the terms of its newest coefficients
/// last.
template <int k, int lo, int hi, int P>
[[gnu::always_inline]] inline double cauchy(const TaylorSequence<P>& a,
                                            const TaylorSequence<P>& b) {
  if constexpr (hi < lo) {
    return 0.0;
  } else {
    return taylor_dot<hi - lo + 1>(a.fwd.data() + lo, b.bwd.data() + (P - k + lo));
  }
}

/// The order for a tolerance tol (the smaller of rtol and atol): p = ⌈−ln(tol)/2⌉ + 8,
/// clamped to [kMinTaylorOrder, kMaxTaylorOrder]. Jorba & Zou's optimum, ⌈−ln(tol)/2 + 1⌉,
/// minimises the cost of the jets alone (∝ p² per step); a step also costs the step rule, the
/// polynomial's evaluation and the event checks, whatever its order, which moves the optimum
/// to longer steps of higher order: on the Van der Pol return map (bench/README.md,
/// "Work–precision") the work is least near this p (12 at 1e-3, 20 at 1e-10), and flat within
/// a few orders of it.
inline int taylor_order_for(double tol) {
  const double p = std::ceil(-0.5 * std::log(tol)) + 8;
  if (!(p >= kMinTaylorOrder)) return kMinTaylorOrder;  // also for a NaN tolerance
  return p > kMaxTaylorOrder ? kMaxTaylorOrder : static_cast<int>(p);
}

/// A Taylor stepper for a TaylorModel, with the interface of Dopri5 (dopri5.h) and two traits
/// simulate.h reads: kSelectsOwnStep (next_step() gives each step from the jet, and the PI
/// controller is not used) and kDenseIsFullOrder (the dense output at an event is what a
/// re-step there would compute, so the simulator does not re-step).
///
/// The step rule (Jorba & Zou 2005, 3.2; TaylorIntegration.jl's stepsize): with the scaled
/// norms n_j = sqrt(mean_i (c_{j,i}/s_i)²), s_i = atol + rtol·|x_i| (the RK methods' scale at
/// the step's start), h = σ·min_{j = p−1, p} n_j^(−1/j), so that both last terms, n_j·h^j, are
/// at most 1 (the tolerance). σ = exp(−0.7/(p − 1)) is heyoka's safety factor. The error
/// estimate attempt() returns is max_j (n_j·h^j)², in the same mean-square units as
/// Dopri5::attempt: <= 1 for every step the rule gives.
///
/// The order p: set_order(p) for a fixed one, else taylor_order_for(min(rtol, atol)).
template <TaylorModel M>
class Taylor {
 public:
  using State = typename M::State;
  /// The highest order the stepper can run at; order() is the one in use.
  static constexpr int kOrder = kMaxTaylorOrder;
  static constexpr bool kHasErrorEstimate = true;
  /// Counted per attempt() in SimulationResult::derivative_evaluations: the derivative at the
  /// step's end and one Taylor jet (whose cost, O(p²) products, is that of several derivative
  /// evaluations), counted as one.
  static constexpr int kStepEvaluations = 2;
  static constexpr bool kSelectsOwnStep = true;
  static constexpr bool kDenseIsFullOrder = true;

  /// Fixes the order (in [kMinTaylorOrder, kMaxTaylorOrder]); 0 picks it from the tolerance.
  void set_order(int order) {
    fixed_order_ = order;
    valid_ = false;
  }

  /// Computes the jet at (t, x) and returns the step Jorba–Zou's rule gives there (see the
  /// class comment); NaN when the jet is not finite. A following attempt() from the same
  /// (t, x) reuses the jet.
  double next_step(const M& m, double t, const State& x, double rtol, double atol) {
    prepare(m, t, x, rtol, atol);
    if (!std::isfinite(norm_a_ + norm_b_)) return std::numeric_limits<double>::quiet_NaN();
    // n^(−1/j) = 2^(−log2(n²)/(2j)), by the libm-free logarithm and power of step_control.h
    // (the step needs three digits, not sixteen; the error control is the rule itself). A
    // vanishing coefficient (a polynomial solution) allows any step: 2^1000 stands for it.
    auto root = [](double n_sq, int j) {
      return n_sq > 0 ? approx_exp2(-0.5 * approx_log2(n_sq) / j) : approx_exp2(1000);
    };
    return safety_ * std::min(root(norm_a_, p_ - 1), root(norm_b_, p_));
  }

  /// Takes one step of size h from (t, x) (the jet is computed unless next_step() left it for
  /// this (t, x)); f0 is not needed, the jet has it. Returns the squared error estimate.
  GAITLAB_FLATTEN double attempt(const M& m, double t, const State& x, const State& /*f0*/,
                                 double h, double rtol, double atol) {
    prepare(m, t, x, rtol, atol);
    x1_ = evaluate(h);
    f1_ = m.derivative(t + h, x1_);
    const double ha = power(h, p_ - 1);
    return std::max(norm_a_ * ha * ha, norm_b_ * (ha * h) * (ha * h));
  }

  /// The state at the end of the last attempted step, and the model's derivative there.
  const State& state() const { return x1_; }
  const State& derivative() const { return f1_; }

  /// The dense output at time t in [t0, t0 + h] of the last step: the jet's polynomial at
  /// τ = t − t0.
  State dense(double t) const { return evaluate(t - t0_); }

  /// The order of the last jet, and its coefficients c_0..c_p.
  int order() const { return p_; }
  std::span<const State> coefficients() const {
    return {c_.data(), static_cast<std::size_t>(p_) + 1};
  }

 private:
  static constexpr int N = State::RowsAtCompileTime;
  using Vector = Eigen::Matrix<double, N, 1>;

  /// The model's jet of order P into c[0..P], and the table of them by order.
  template <int P>
  static void jet(const M& m, double t, const State& x, State* c) {
    m.template taylor_jet<P>(t, x, std::span<State, P + 1>(c, P + 1));
  }
  using JetFn = void (*)(const M&, double, const State&, State*);
  static constexpr std::array<JetFn, kMaxTaylorOrder + 1> kJets =
      []<int... P>(std::integer_sequence<int, P...>) {
    return std::array<JetFn, kMaxTaylorOrder + 1>{
        (P < kMinTaylorOrder ? nullptr
                             : &Taylor::jet<(P < kMinTaylorOrder ? kMinTaylorOrder : P)>)...};
  }
  (std::make_integer_sequence<int, kMaxTaylorOrder + 1>{});

  /// h^n for n >= 1 by repeated squaring.
  static double power(double h, int n) {
    double result = 1;
    for (; n > 0; n >>= 1, h *= h) {
      if (n & 1) result *= h;
    }
    return result;
  }

  /// Σ c_k·τ^k by Horner's rule in τ² on the even and on the odd coefficients: two chains of
  /// half the length (the state at a step's end is on the path to the next jet).
  State evaluate(double tau) const {
    const double tau2 = tau * tau;
    const int top_even = p_ & ~1, top_odd = (p_ - 1) | 1;
    Vector even = c_[top_even], odd = c_[top_odd];
    for (int k = top_even - 2; k >= 0; k -= 2) even = even * tau2 + c_[k];
    for (int k = top_odd - 2; k >= 1; k -= 2) odd = odd * tau2 + c_[k];
    return State(even + tau * odd);
  }

  /// Computes the jet at (t, x) and the norms of its last two coefficients, unless they are
  /// already there for these tolerances.
  void prepare(const M& m, double t, const State& x, double rtol, double atol) {
    if (valid_ && t == t0_ && rtol == rtol_ && atol == atol_ && x == c_[0]) return;
    if (!valid_ || rtol != rtol_ || atol != atol_) {
      p_ = fixed_order_ > 0 ? fixed_order_ : taylor_order_for(std::min(rtol, atol));
      safety_ = std::exp(-0.7 / (p_ - 1));
      rtol_ = rtol;
      atol_ = atol;
    }
    t0_ = t;
    kJets[p_](m, t, x, c_.data());
    valid_ = true;
    double sa = 0, sb = 0;
    for (int i = 0; i < N; ++i) {
      const double inv_scale = 1 / (atol + rtol * std::abs(x[i]));
      const double a = c_[p_ - 1][i] * inv_scale, b = c_[p_][i] * inv_scale;
      sa += a * a;
      sb += b * b;
    }
    norm_a_ = sa / N;
    norm_b_ = sb / N;
  }

  int fixed_order_ = 0;
  int p_ = 0;
  double safety_ = 1;
  bool valid_ = false;  // c_ holds the jet at (t0_, c_[0]) for (rtol_, atol_)
  double t0_ = 0, rtol_ = 0, atol_ = 0;
  double norm_a_ = 0, norm_b_ = 0;            // n_{p−1}², n_p² of the jet
  std::array<State, kMaxTaylorOrder + 1> c_;  // c_[k] = x^(k)(t0)/k!, k = 0..p_
  State x1_, f1_;
};

}  // namespace gaitlab::sim
