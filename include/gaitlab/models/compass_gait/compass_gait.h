#pragma once
/// The compass gait walker (thesis 4.2; Goswami, Thuilot & Espiau 1996): two straight legs of
/// length l = a + b, each a point mass m at distance a from its foot, joined at a hip of point
/// mass m_h, walking down a slope γ (up it when γ < 0) with a pin-jointed stance foot.
///
/// Angles are those of each leg's foot-to-hip vector from the vertical, positive toward the
/// walking direction (downhill, +x): the hip is at l(sin θst, cos θst) from the stance foot and
/// the swing foot at l(sin θst − sin θsw, cos θst − cos θsw). Derived from the Lagrangian
/// (q = (θst, θsw), c = cos(θst − θsw), s = sin(θst − θsw)):
///
///   [(m_h + m)l² + ma²   −mlb c] q̈ + [ 0          −mlb s θ̇sw] q̇ + [−(m_h l + ma + ml) g sin θst] =
///   0 [−mlb c              mb²   ]     [ mlb s θ̇st   0        ]     [ mbg sin θsw ]
///
/// The thesis prints the Coriolis entry of the stance row as +mlb s θ̇sw: with that sign the
/// energy drifts by ~0.05 J within half a step, with the derived minus sign it is conserved
/// to 1e-11 (tests/models/compass_gait/compass_gait_test.cc checks both).
///
/// Heel strike: the swing foot is on the slope when θst + θsw = 2γ (legs symmetric about the
/// slope normal). That also happens at mid-stance as the legs pass; the model assumes the swing
/// leg retracts to clear the ground there (foot scuffing ignored), so the strike guard is armed
/// only while the swing foot is ahead, θst − θsw > scuff_margin. Its value
/// min(θst + θsw − 2γ, θst − θsw − scuff_margin) is continuous, so arming never fakes a
/// crossing; if the foot comes ahead already below the slope (a stumble) the run ends.
///
/// Impact (derived, conserving angular momentum of the whole about the new stance foot and of
/// the old stance leg about the hip; the thesis's Q⁺ has a misplaced parenthesis), with legs
/// swapped, θst⁺ = θsw⁻, θsw⁺ = θst⁻:
///
///   [mblc − ma² − (m_h + m)l²   mb(lc − b)] q̇⁺ = [mab − (m_h l² + 2mal)c   mab] q̇⁻
///   [mblc                      −mb²       ]      [mab                      0  ]
///
/// The stance foot's distance along the slope is state component 4 (constant in the flow,
/// advanced by the step length at impact), so the hip's world position is tracked exactly.
/// A fall ends the run: the hip's height above the slope normal reaching fall_height·l.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/sim/hybrid_model.h"
#include "gaitlab/sim/state.h"
#include "gaitlab/sim/taylor.h"

namespace gaitlab::models {

/// The compass gait as a HybridModel: guard 0 is heel strike, guard 1 a fall.
struct CompassGait {
  struct Params {
    double hip_mass = 10.0;                     // m_h [kg], > 0
    double leg_mass = 5.0;                      // m [kg], > 0
    double a = 0.5;                             // foot to leg mass [m], > 0
    double b = 0.5;                             // leg mass to hip [m], > 0
    double leg_length = 1.0;                    // l [m]; must equal a + b (to 1e-12·l)
    double gravity = 9.81;                      // g [m/s²], > 0
    double slope = 3 * std::numbers::pi / 180;  // γ [rad], [−π/6, π/6]; < 0 is uphill
    double scuff_margin = 0.05;  // inter-leg angle arming heel strike [rad], (0, 0.5)
    double fall_height = 0.0;    // fall when hip height above slope < fall_height·l, [0, 0.9]
  };
  /// State: θst, θsw [rad], θ̇st, θ̇sw [rad/s], and the stance foot's distance downhill along
  /// the slope from the start, foot [m].
  struct State : sim::StateVector<5> {
    using StateVector::StateVector;
    double stance() const { return (*this)[0]; }
    double swing() const { return (*this)[1]; }
    double stance_rate() const { return (*this)[2]; }
    double swing_rate() const { return (*this)[3]; }
    double foot() const { return (*this)[4]; }
  };
  static constexpr std::array<sim::Crossing, 2> kGuardDirections{sim::Crossing::kRising,
                                                                 sim::Crossing::kFalling};
  static constexpr int kHeelStrike = 0;
  static constexpr int kFall = 1;

  Params p;

  CompassGait() : CompassGait(Params{}) {}
  /// Throws std::invalid_argument naming the parameter when one is out of range.
  explicit CompassGait(Params params) : p(params) {
    require_finite_parameter(p.hip_mass > 0, "CompassGait", "hip_mass", p.hip_mass, "(0, inf)");
    require_finite_parameter(p.leg_mass > 0, "CompassGait", "leg_mass", p.leg_mass, "(0, inf)");
    require_finite_parameter(p.a > 0, "CompassGait", "a", p.a, "(0, inf)");
    require_finite_parameter(p.b > 0, "CompassGait", "b", p.b, "(0, inf)");
    require_finite_parameter(
        p.leg_length > 0 && std::abs(p.a + p.b - p.leg_length) <= 1e-12 * p.leg_length,
        "CompassGait", "leg_length", p.leg_length, "a + b");
    require_finite_parameter(p.gravity > 0, "CompassGait", "gravity", p.gravity, "(0, inf)");
    require_finite_parameter(std::abs(p.slope) <= std::numbers::pi / 6, "CompassGait", "slope",
                             p.slope, "[-pi/6, pi/6]");
    require_finite_parameter(p.scuff_margin > 0 && p.scuff_margin < 0.5, "CompassGait",
                             "scuff_margin", p.scuff_margin, "(0, 0.5)");
    require_finite_parameter(p.fall_height >= 0 && p.fall_height <= 0.9, "CompassGait",
                             "fall_height", p.fall_height, "[0, 0.9]");
    const double m = p.leg_mass, l = p.leg_length;
    h11_ = (p.hip_mass + m) * l * l + m * p.a * p.a;
    mlb_ = m * l * p.b;
    mb2_ = m * p.b * p.b;
    g_stance_ = (p.hip_mass * l + m * p.a + m * l) * p.gravity;
    g_swing_ = m * p.b * p.gravity;
    fall_angle_ = std::acos(p.fall_height);
  }

  /// The swing dynamics H(q) q̈ = r(q, q̇) + Q at x: the mass matrix H [kg·m²] (symmetric,
  /// h11 h12 / h12 h22) and the Coriolis and gravity terms r [N·m] moved to the right side.
  /// Q are generalized forces conjugate to (θst, θsw): a hip torque τ between the legs (power
  /// τ(θ̇sw − θ̇st)) is Q = (−τ, τ), an ankle torque τa on the stance leg Q = (τa, 0).
  struct SwingTerms {
    double h11, h12, h22;  // [kg·m²]
    double r1, r2;         // [N·m]
  };
  SwingTerms swing_terms(const State& x) const {
    // Two sin/cos pairs instead of four separate calls: cos and sin of θst − θsw by the
    // angle-difference identities (the right-hand side is most of the cost of a step).
    const double ss = std::sin(x.stance()), cs = std::cos(x.stance());
    const double sw = std::sin(x.swing()), cw = std::cos(x.swing());
    const double c = cs * cw + ss * sw, s = ss * cw - cs * sw;
    const double ws = x.stance_rate(), ww = x.swing_rate();
    return {h11_, -mlb_ * c, mb2_, mlb_ * s * ww * ww + g_stance_ * ss,
            -mlb_ * s * ws * ws - g_swing_ * sw};
  }

  /// q̈ = H⁻¹ (r + Q) [rad/s²] under generalized forces Q [N·m] (see SwingTerms).
  static Eigen::Vector2d accelerations(const SwingTerms& d, const Eigen::Vector2d& force) {
    const double r1 = d.r1 + force[0], r2 = d.r2 + force[1];
    const double inv_det = 1.0 / (d.h11 * d.h22 - d.h12 * d.h12);
    return {(d.h22 * r1 - d.h12 * r2) * inv_det, (d.h11 * r2 - d.h12 * r1) * inv_det};
  }

  State derivative(double /*t*/, const State& x) const {
    const Eigen::Vector2d qdd = accelerations(swing_terms(x), Eigen::Vector2d::Zero());
    State dx;
    dx << x.stance_rate(), x.swing_rate(), qdd[0], qdd[1], 0.0;
    return dx;
  }

  /// The Taylor jet of order P for sim::Method::kTaylor (sim/taylor.h): c[k] = x^(k)(t)/k!,
  /// k = 0..P, by automatic differentiation of the swing dynamics H(q) q̈ = r(q, q̇).
  ///
  /// With u = θst − θsw and ω = θ̇: the sines and cosines of θst, θsw and u by their
  /// recurrences (sin' = cos·θ̇, cos' = −sin·θ̇, and k·θ_k = ω_{k−1}):
  ///   S_k = (ω·C)_{k−1}/k,   C_k = −(ω·S)_{k−1}/k;
  /// r = (mlb·s·θ̇sw² + g_st sin θst, −mlb·s·θ̇st² − g_sw sin θsw) through the Cauchy products
  /// θ̇², s·θ̇²; and, since only H's off-diagonal −mlb·cos u varies, the k-th coefficient of
  /// H q̈ = r solved with H's constant term H_0 alone:
  ///   H_0 q̈_k = r_k + mlb·Σ_{j=1..k} c_j·(q̈sw, q̈st)_{k−j}.
  /// Then θ_{k+1} = ω_k/(k + 1) and ω_{k+1} = q̈_k/(k + 1); the foot's position is constant.
  /// Eleven Cauchy products per order (the squares at half cost), each with its newest terms
  /// last; c[0] = x and c[1] = derivative(t, x).
  template <int P>
  void taylor_jet(double /*t*/, const State& x, std::span<State, P + 1> c) const {
    using Seq = sim::TaylorSequence<P>;
    Seq w_s, w_w, w_u;  // θ̇st, θ̇sw, θ̇st − θ̇sw (k·θ_k = ω_{k−1}: θ's own are not needed)
    Seq sin_s, cos_s, sin_w, cos_w, sin_u, cos_u;
    Seq w_s2, w_w2, p1, p2;  // θ̇st², θ̇sw², s·θ̇sw², s·θ̇st²
    Seq qdd_s, qdd_w;        // q̈
    w_s.set(0, x.stance_rate());
    w_w.set(0, x.swing_rate());
    w_u.set(0, x.stance_rate() - x.swing_rate());
    sin_s.set(0, std::sin(x.stance()));
    cos_s.set(0, std::cos(x.stance()));
    sin_w.set(0, std::sin(x.swing()));
    cos_w.set(0, std::cos(x.swing()));
    // cos and sin of u by the angle-difference identities, as in swing_terms().
    sin_u.set(0, sin_s[0] * cos_w[0] - cos_s[0] * sin_w[0]);
    cos_u.set(0, cos_s[0] * cos_w[0] + sin_s[0] * sin_w[0]);
    // H_0⁻¹ = [h22, mlb c_0; mlb c_0, h11] / det H_0.
    const double mlb_c0 = mlb_ * cos_u[0];
    const double inv_det = 1.0 / (h11_ * mb2_ - mlb_c0 * mlb_c0);
    c[0] = x;
    sim::for_each_order<P>([&]<int k>() {
      if constexpr (k >= 1) {
        constexpr double inv_k = sim::kTaylorInverse[k - 1];  // 1/k
        // S_k = (ω·C)_{k−1}/k: C_j for j < k, ω_{k−1} (the newest) last.
        auto sine = [&](const Seq& w, const Seq& cs) {
          return (sim::cauchy<k - 1, 0, k - 2>(w, cs) + w[k - 1] * cs[0]) * inv_k;
        };
        sin_s.set(k, sine(w_s, cos_s));
        cos_s.set(k, -sine(w_s, sin_s));
        sin_w.set(k, sine(w_w, cos_w));
        cos_w.set(k, -sine(w_w, sin_w));
        sin_u.set(k, sine(w_u, cos_u));
        cos_u.set(k, -sine(w_u, sin_u));
      }
      // θ̇²_k: the pairs j < k − j doubled, the middle square when k is even.
      auto square = [&](const Seq& w) {
        double middle = 0;
        if constexpr (k % 2 == 0) middle = w[k / 2] * w[k / 2];
        if constexpr (k >= 1) {
          return middle + 2 * (sim::cauchy<k, 1, (k - 1) / 2>(w, w) + w[0] * w[k]);
        } else {
          return middle;
        }
      };
      w_s2.set(k, square(w_s));
      w_w2.set(k, square(w_w));
      p1.set(k, sim::cauchy<k, 1, k>(sin_u, w_w2) + sin_u[0] * w_w2[k]);
      p2.set(k, sim::cauchy<k, 1, k>(sin_u, w_s2) + sin_u[0] * w_s2[k]);
      const double r1 =
          mlb_ * p1[k] + g_stance_ * sin_s[k] + mlb_ * sim::cauchy<k, 1, k>(cos_u, qdd_w);
      const double r2 =
          -mlb_ * p2[k] - g_swing_ * sin_w[k] + mlb_ * sim::cauchy<k, 1, k>(cos_u, qdd_s);
      const double a_s = (mb2_ * r1 + mlb_c0 * r2) * inv_det;
      const double a_w = (h11_ * r2 + mlb_c0 * r1) * inv_det;
      qdd_s.set(k, a_s);
      qdd_w.set(k, a_w);
      constexpr double inv = sim::kTaylorInverse[k];  // 1/(k + 1)
      const double ts = w_s[k] * inv, tw = w_w[k] * inv, ws = a_s * inv, ww = a_w * inv;
      w_s.set(k + 1, ws);
      w_w.set(k + 1, ww);
      w_u.set(k + 1, ws - ww);
      c[k + 1] = State(ts, tw, ws, ww, 0.0);
    });
  }

  std::array<double, 2> guards(double /*t*/, const State& x) const {
    const double ahead = x.stance() - x.swing() - p.scuff_margin;
    // The fall guard in angle form, acos(fall_height) − |θst − γ|: the same zero set as
    // cos(θst − γ) − fall_height with no trigonometry in the per-step guard evaluation.
    return {std::min(x.stance() + x.swing() - 2 * p.slope, ahead),
            fall_angle_ - std::abs(x.stance() - p.slope)};
  }

  sim::Reset<State> reset(int guard, double /*t*/, const State& x) const {
    if (guard == kFall) return {x, sim::ResetAction::kTerminate};
    // Armed with the foot already below the slope: a stumble, not a heel strike. Told apart by
    // the branch of the guard's min() that crossed zero (arming: the inter-leg angle at the scuff
    // margin), not by the sign of the foot's height: a heel strike located at a loose tolerance
    // has its foot off the slope by about that tolerance, and is still a heel strike.
    const double below = x.stance() + x.swing() - 2 * p.slope;
    if (below > x.stance() - x.swing() - p.scuff_margin) return {x, sim::ResetAction::kTerminate};
    return {impact(x), sim::ResetAction::kContinue};
  }

  /// ∂f/∂x [1/s] of the swing dynamics, exact: with H q̈ = r(q, q̇) (H the mass matrix, r the
  /// Coriolis and gravity terms moved to the right), ∂q̈/∂x_j = H⁻¹ (∂r/∂x_j − ∂H/∂x_j q̈),
  /// where H depends on the angles only through c = cos(θst − θsw), ∂c/∂θst = −s = −∂c/∂θsw.
  Eigen::Matrix<double, 5, 5> jacobian(double t, const State& x) const {
    const double ss = std::sin(x.stance()), cs = std::cos(x.stance());
    const double sw = std::sin(x.swing()), cw = std::cos(x.swing());
    const double c = cs * cw + ss * sw, s = ss * cw - cs * sw;
    const double ws = x.stance_rate(), ww = x.swing_rate();
    const double h12 = -mlb_ * c;
    const double inv_det = 1.0 / (h11_ * mb2_ - h12 * h12);
    const State f = derivative(t, x);
    const Eigen::Vector2d qdd(f[2], f[3]);
    const Eigen::Vector2d swapped(qdd[1], qdd[0]);  // ∂H/∂θ q̈ = ∂h12/∂θ (q̈sw, q̈st)
    const auto solve = [&](const Eigen::Vector2d& v) {
      return Eigen::Vector2d((mb2_ * v[0] - h12 * v[1]) * inv_det,
                             (h11_ * v[1] - h12 * v[0]) * inv_det);
    };
    Eigen::Matrix<double, 5, 5> a = Eigen::Matrix<double, 5, 5>::Zero();
    a(0, 2) = 1;
    a(1, 3) = 1;
    // Columns θst, θsw (∂h12/∂θst = mlb s = −∂h12/∂θsw), θ̇st, θ̇sw.
    a.block<2, 1>(2, 0) =
        solve(Eigen::Vector2d(mlb_ * c * ww * ww + g_stance_ * cs, -mlb_ * c * ws * ws) -
              mlb_ * s * swapped);
    a.block<2, 1>(2, 1) =
        solve(Eigen::Vector2d(-mlb_ * c * ww * ww, mlb_ * c * ws * ws - g_swing_ * cw) +
              mlb_ * s * swapped);
    a.block<2, 1>(2, 2) = solve(Eigen::Vector2d(0, -2 * mlb_ * s * ws));
    a.block<2, 1>(2, 3) = solve(Eigen::Vector2d(2 * mlb_ * s * ww, 0));
    return a;
  }

  /// ∂g_i/∂x, exact: of the branch of heel strike's min() that guards() takes, or of the fall
  /// guard acos(fall_height) − |θst − γ|.
  Eigen::Matrix<double, 1, 5> guard_gradient(int guard, double /*t*/, const State& x) const {
    Eigen::Matrix<double, 1, 5> d = Eigen::Matrix<double, 1, 5>::Zero();
    if (guard == kFall) {
      d[0] = x.stance() - p.slope < 0 ? 1.0 : -1.0;
      return d;
    }
    const double ahead = x.stance() - x.swing() - p.scuff_margin;
    d[0] = 1;
    d[1] = ahead < x.stance() + x.swing() - 2 * p.slope ? -1.0 : 1.0;  // as std::min picks
    return d;
  }

  /// ∂R/∂x of heel strike (the identity for a fall, which ends the run), exact: with
  /// P(c) q̇⁺ = Q(c) q̇⁻ (impact()'s matrices), ∂q̇⁺/∂q̇⁻ = P⁻¹Q and
  /// ∂q̇⁺/∂c = P⁻¹ (∂Q/∂c q̇⁻ − ∂P/∂c q̇⁺); the angles swap and the foot moves by the step.
  Eigen::Matrix<double, 5, 5> reset_jacobian(int guard, double /*t*/, const State& x) const {
    if (guard == kFall) return Eigen::Matrix<double, 5, 5>::Identity();
    const double m = p.leg_mass, l = p.leg_length, a = p.a, b = p.b;
    const double c = std::cos(x.stance() - x.swing()), s = std::sin(x.stance() - x.swing());
    const double mab = m * a * b;
    Eigen::Matrix2d pm, qm, dp, dq;
    pm << m * b * l * c - m * a * a - (p.hip_mass + m) * l * l, m * b * (l * c - b), m * b * l * c,
        -mb2_;
    qm << mab - (p.hip_mass * l * l + 2 * m * a * l) * c, mab, mab, 0;
    dp << m * b * l, m * b * l, m * b * l, 0;
    dq << -(p.hip_mass * l * l + 2 * m * a * l), 0, 0, 0;
    const Eigen::Matrix2d p_inv = pm.inverse();
    const Eigen::Vector2d rates(x.stance_rate(), x.swing_rate());
    const Eigen::Vector2d after = p_inv * (qm * rates);
    const Eigen::Vector2d d_dc = p_inv * (dq * rates - dp * after);
    Eigen::Matrix<double, 5, 5> d = Eigen::Matrix<double, 5, 5>::Zero();
    d(0, 1) = 1;
    d(1, 0) = 1;
    d.block<2, 1>(2, 0) = -s * d_dc;
    d.block<2, 1>(2, 1) = s * d_dc;
    d.block<2, 2>(2, 2) = p_inv * qm;
    d(4, 0) = l * std::cos(x.stance() - p.slope);
    d(4, 1) = -l * std::cos(x.swing() - p.slope);
    d(4, 4) = 1;
    return d;
  }

  /// The heel-strike map: legs swapped, velocities from angular momentum conservation, the
  /// stance foot moved to the old swing foot.
  State impact(const State& x) const {
    const double m = p.leg_mass, l = p.leg_length, a = p.a, b = p.b;
    const double c = std::cos(x.stance() - x.swing());
    const double mab = m * a * b;
    // Rows: angular momentum of the whole about the new stance foot; of the new swing leg
    // (the old stance leg) about the hip. Columns of the left side: (θ̇st⁺, θ̇sw⁺).
    const double p11 = m * b * l * c - m * a * a - (p.hip_mass + m) * l * l;
    const double p12 = m * b * (l * c - b);
    const double p21 = m * b * l * c, p22 = -mb2_;
    const double rhs1 =
        (mab - (p.hip_mass * l * l + 2 * m * a * l) * c) * x.stance_rate() + mab * x.swing_rate();
    const double rhs2 = mab * x.stance_rate();
    const double det = p11 * p22 - p12 * p21;
    State y;
    y << x.swing(), x.stance(), (rhs1 * p22 - p12 * rhs2) / det, (p11 * rhs2 - p21 * rhs1) / det,
        x.foot() + step_length(x);
    return y;
  }

  /// Distance along the slope from the stance foot to the swing foot [m].
  double step_length(const State& x) const {
    return p.leg_length * (std::sin(x.stance() - p.slope) - std::sin(x.swing() - p.slope));
  }

  /// World positions [m] (x downhill horizontal, y up; origin at the start foot) of the stance
  /// leg mass, the hip and the swing leg mass.
  std::array<Eigen::Vector2d, 3> mass_positions(const State& x) const {
    const Eigen::Vector2d foot = x.foot() * Eigen::Vector2d(std::cos(p.slope), -std::sin(p.slope));
    const Eigen::Vector2d es(std::sin(x.stance()), std::cos(x.stance()));
    const Eigen::Vector2d ew(std::sin(x.swing()), std::cos(x.swing()));
    const Eigen::Vector2d hip = foot + p.leg_length * es;
    return {foot + p.a * es, hip, hip - p.b * ew};
  }
  /// World velocities [m/s] of the same three masses.
  std::array<Eigen::Vector2d, 3> mass_velocities(const State& x) const {
    const Eigen::Vector2d ds =
        x.stance_rate() * Eigen::Vector2d(std::cos(x.stance()), -std::sin(x.stance()));
    const Eigen::Vector2d dw =
        x.swing_rate() * Eigen::Vector2d(std::cos(x.swing()), -std::sin(x.swing()));
    return {p.a * ds, p.leg_length * ds, p.leg_length * ds - p.b * dw};
  }
  /// The masses in the order of mass_positions.
  std::array<double, 3> masses() const { return {p.leg_mass, p.hip_mass, p.leg_mass}; }

  /// Total mechanical energy [J], heights measured from the start foot.
  double energy(const State& x) const {
    const auto r = mass_positions(x);
    const auto v = mass_velocities(x);
    const auto mm = masses();
    double e = 0;
    for (int i = 0; i < 3; ++i) e += mm[i] * (0.5 * v[i].squaredNorm() + p.gravity * r[i][1]);
    return e;
  }

  /// Hip height above the slope [m].
  double hip_height(const State& x) const { return p.leg_length * std::cos(x.stance() - p.slope); }

 private:
  double h11_ = 0, mlb_ = 0, mb2_ = 0, g_stance_ = 0, g_swing_ = 0, fall_angle_ = 0;
};

}  // namespace gaitlab::models
