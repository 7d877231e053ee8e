#pragma once
/// Hairer's DOP853: the Dormand–Prince 8(5,3) explicit Runge–Kutta method (Prince & Dormand
/// 1981; Hairer, Nørsett & Wanner, "Solving ODEs I", 2nd ed., II.10) with its 7th-order dense
/// output (CONTD8 of Hairer's dop853.f).
///
/// The coefficients are copied digit for digit from scipy's dop853_coefficients.py (Debian
/// python3-scipy: /usr/lib/python3/dist-packages/scipy/integrate/_ivp/dop853_coefficients.py),
/// which takes them from dop853.f; the tables below keep its layout (A[s][j], C, E3, E5, D) so
/// the two can be compared line by line. The error norm and the dense output follow scipy's
/// scipy/integrate/_ivp/rk.py (DOP853._estimate_error_norm and _dense_output_impl) and dop853.f.
///
/// Same interface as Dopri5 (dopri5.h). A step has 12 stages plus the derivative at its end,
/// which is the next step's first stage (first-same-as-last): 12 derivative evaluations. The
/// dense output needs 3 more, evaluated only when dense() is first called on a step. Fixed-size
/// states only: no heap allocation.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <utility>

#include "gaitlab/sim/flatten.h"
#include "gaitlab/sim/hybrid_model.h"

namespace gaitlab::sim {

namespace dop853 {

using Row = std::array<double, 16>;

/// The nodes: c_s of the 12 stages, the end point (s = 12) and the 3 extra dense-output stages.
inline constexpr Row kC{0.0,
                        0.526001519587677318785587544488e-01,
                        0.789002279381515978178381316732e-01,
                        0.118350341907227396726757197510,
                        0.281649658092772603273242802490,
                        0.333333333333333333333333333333,
                        0.25,
                        0.307692307692307692307692307692,
                        0.651282051282051282051282051282,
                        0.6,
                        0.857142857142857142857142857142,
                        1.0,
                        1.0,
                        0.1,
                        0.2,
                        0.777777777777777777777777777778};

/// The Runge–Kutta matrix: rows 1..11 the stages, row 12 the 8th-order weights b, rows 13..15
/// the extra stages of the dense output (which also use the end point's derivative, stage 12).
inline constexpr std::array<Row, 16> kA = [] {
  std::array<Row, 16> a{};
  a[1][0] = 5.26001519587677318785587544488e-2;
  a[2][0] = 1.97250569845378994544595329183e-2;
  a[2][1] = 5.91751709536136983633785987549e-2;
  a[3][0] = 2.95875854768068491816892993775e-2;
  a[3][2] = 8.87627564304205475450678981324e-2;
  a[4][0] = 2.41365134159266685502369798665e-1;
  a[4][2] = -8.84549479328286085344864962717e-1;
  a[4][3] = 9.24834003261792003115737966543e-1;
  a[5][0] = 3.7037037037037037037037037037e-2;
  a[5][3] = 1.70828608729473871279604482173e-1;
  a[5][4] = 1.25467687566822425016691814123e-1;
  a[6][0] = 3.7109375e-2;
  a[6][3] = 1.70252211019544039314978060272e-1;
  a[6][4] = 6.02165389804559606850219397283e-2;
  a[6][5] = -1.7578125e-2;
  a[7][0] = 3.70920001185047927108779319836e-2;
  a[7][3] = 1.70383925712239993810214054705e-1;
  a[7][4] = 1.07262030446373284651809199168e-1;
  a[7][5] = -1.53194377486244017527936158236e-2;
  a[7][6] = 8.27378916381402288758473766002e-3;
  a[8][0] = 6.24110958716075717114429577812e-1;
  a[8][3] = -3.36089262944694129406857109825;
  a[8][4] = -8.68219346841726006818189891453e-1;
  a[8][5] = 2.75920996994467083049415600797e1;
  a[8][6] = 2.01540675504778934086186788979e1;
  a[8][7] = -4.34898841810699588477366255144e1;
  a[9][0] = 4.77662536438264365890433908527e-1;
  a[9][3] = -2.48811461997166764192642586468;
  a[9][4] = -5.90290826836842996371446475743e-1;
  a[9][5] = 2.12300514481811942347288949897e1;
  a[9][6] = 1.52792336328824235832596922938e1;
  a[9][7] = -3.32882109689848629194453265587e1;
  a[9][8] = -2.03312017085086261358222928593e-2;
  a[10][0] = -9.3714243008598732571704021658e-1;
  a[10][3] = 5.18637242884406370830023853209;
  a[10][4] = 1.09143734899672957818500254654;
  a[10][5] = -8.14978701074692612513997267357;
  a[10][6] = -1.85200656599969598641566180701e1;
  a[10][7] = 2.27394870993505042818970056734e1;
  a[10][8] = 2.49360555267965238987089396762;
  a[10][9] = -3.0467644718982195003823669022;
  a[11][0] = 2.27331014751653820792359768449;
  a[11][3] = -1.05344954667372501984066689879e1;
  a[11][4] = -2.00087205822486249909675718444;
  a[11][5] = -1.79589318631187989172765950534e1;
  a[11][6] = 2.79488845294199600508499808837e1;
  a[11][7] = -2.85899827713502369474065508674;
  a[11][8] = -8.87285693353062954433549289258;
  a[11][9] = 1.23605671757943030647266201528e1;
  a[11][10] = 6.43392746015763530355970484046e-1;
  a[12][0] = 5.42937341165687622380535766363e-2;
  a[12][5] = 4.45031289275240888144113950566;
  a[12][6] = 1.89151789931450038304281599044;
  a[12][7] = -5.8012039600105847814672114227;
  a[12][8] = 3.1116436695781989440891606237e-1;
  a[12][9] = -1.52160949662516078556178806805e-1;
  a[12][10] = 2.01365400804030348374776537501e-1;
  a[12][11] = 4.47106157277725905176885569043e-2;
  a[13][0] = 5.61675022830479523392909219681e-2;
  a[13][6] = 2.53500210216624811088794765333e-1;
  a[13][7] = -2.46239037470802489917441475441e-1;
  a[13][8] = -1.24191423263816360469010140626e-1;
  a[13][9] = 1.5329179827876569731206322685e-1;
  a[13][10] = 8.20105229563468988491666602057e-3;
  a[13][11] = 7.56789766054569976138603589584e-3;
  a[13][12] = -8.298e-3;
  a[14][0] = 3.18346481635021405060768473261e-2;
  a[14][5] = 2.83009096723667755288322961402e-2;
  a[14][6] = 5.35419883074385676223797384372e-2;
  a[14][7] = -5.49237485713909884646569340306e-2;
  a[14][10] = -1.08347328697249322858509316994e-4;
  a[14][11] = 3.82571090835658412954920192323e-4;
  a[14][12] = -3.40465008687404560802977114492e-4;
  a[14][13] = 1.41312443674632500278074618366e-1;
  a[15][0] = -4.28896301583791923408573538692e-1;
  a[15][5] = -4.69762141536116384314449447206;
  a[15][6] = 7.68342119606259904184240953878;
  a[15][7] = 4.06898981839711007970213554331;
  a[15][8] = 3.56727187455281109270669543021e-1;
  a[15][12] = -1.39902416515901462129418009734e-3;
  a[15][13] = 2.9475147891527723389556272149;
  a[15][14] = -9.15095847217987001081870187138;
  return a;
}();

/// The weights of the 5th-order error estimate (the 8th-order solution minus a 5th-order one).
inline constexpr Row kE5 = [] {
  Row e5{};
  e5[0] = 0.1312004499419488073250102996e-1;
  e5[5] = -0.1225156446376204440720569753e+1;
  e5[6] = -0.4957589496572501915214079952;
  e5[7] = 0.1664377182454986536961530415e+1;
  e5[8] = -0.3503288487499736816886487290;
  e5[9] = 0.3341791187130174790297318841;
  e5[10] = 0.8192320648511571246570742613e-1;
  e5[11] = -0.2235530786388629525884427845e-1;
  return e5;
}();

/// The weights of the 3rd-order error estimate: b minus the weights of a 3rd-order solution.
inline constexpr Row kE3 = [] {
  Row e3 = kA[12];
  e3[0] -= 0.244094488188976377952755905512;
  e3[8] -= 0.733846688281611857341361741547;
  e3[11] -= 0.220588235294117647058823529412e-1;
  return e3;
}();

/// The dense output's coefficients for its polynomial terms 4..7 (the first three come from
/// the end points' states and derivatives).
inline constexpr std::array<Row, 4> kD = [] {
  std::array<Row, 4> d{};
  d[0][0] = -0.84289382761090128651353491142e+1;
  d[0][5] = 0.56671495351937776962531783590;
  d[0][6] = -0.30689499459498916912797304727e+1;
  d[0][7] = 0.23846676565120698287728149680e+1;
  d[0][8] = 0.21170345824450282767155149946e+1;
  d[0][9] = -0.87139158377797299206789907490;
  d[0][10] = 0.22404374302607882758541771650e+1;
  d[0][11] = 0.63157877876946881815570249290;
  d[0][12] = -0.88990336451333310820698117400e-1;
  d[0][13] = 0.18148505520854727256656404962e+2;
  d[0][14] = -0.91946323924783554000451984436e+1;
  d[0][15] = -0.44360363875948939664310572000e+1;
  d[1][0] = 0.10427508642579134603413151009e+2;
  d[1][5] = 0.24228349177525818288430175319e+3;
  d[1][6] = 0.16520045171727028198505394887e+3;
  d[1][7] = -0.37454675472269020279518312152e+3;
  d[1][8] = -0.22113666853125306036270938578e+2;
  d[1][9] = 0.77334326684722638389603898808e+1;
  d[1][10] = -0.30674084731089398182061213626e+2;
  d[1][11] = -0.93321305264302278729567221706e+1;
  d[1][12] = 0.15697238121770843886131091075e+2;
  d[1][13] = -0.31139403219565177677282850411e+2;
  d[1][14] = -0.93529243588444783865713862664e+1;
  d[1][15] = 0.35816841486394083752465898540e+2;
  d[2][0] = 0.19985053242002433820987653617e+2;
  d[2][5] = -0.38703730874935176555105901742e+3;
  d[2][6] = -0.18917813819516756882830838328e+3;
  d[2][7] = 0.52780815920542364900561016686e+3;
  d[2][8] = -0.11573902539959630126141871134e+2;
  d[2][9] = 0.68812326946963000169666922661e+1;
  d[2][10] = -0.10006050966910838403183860980e+1;
  d[2][11] = 0.77771377980534432092869265740;
  d[2][12] = -0.27782057523535084065932004339e+1;
  d[2][13] = -0.60196695231264120758267380846e+2;
  d[2][14] = 0.84320405506677161018159903784e+2;
  d[2][15] = 0.11992291136182789328035130030e+2;
  d[3][0] = -0.25693933462703749003312586129e+2;
  d[3][5] = -0.15418974869023643374053993627e+3;
  d[3][6] = -0.23152937917604549567536039109e+3;
  d[3][7] = 0.35763911791061412378285349910e+3;
  d[3][8] = 0.93405324183624310003907691704e+2;
  d[3][9] = -0.37458323136451633156875139351e+2;
  d[3][10] = 0.10409964950896230045147246184e+3;
  d[3][11] = 0.29840293426660503123344363579e+2;
  d[3][12] = -0.43533456590011143754432175058e+2;
  d[3][13] = 0.96324553959188282948394950600e+2;
  d[3][14] = -0.39177261675615439165231486172e+2;
  d[3][15] = -0.14972683625798562581422125276e+3;
  return d;
}();

/// True when row[j] is zero for every j < n not in `cols`: checks the hand-written lists of
/// nonzero coefficients in Dop853 against the tables, at compile time.
constexpr bool only_in(const Row& row, int n, std::initializer_list<int> cols) {
  for (int j = 0; j < n; ++j) {
    bool listed = false;
    for (int c : cols) listed = listed || c == j;
    if (!listed && row[j] != 0) return false;
  }
  return true;
}

/// Stage indices, e.g. Cols<0, 3, 4> for the stages a row combines.
template <int... J>
using Cols = std::integer_sequence<int, J...>;

}  // namespace dop853

/// One DOP853 stepper for a model. attempt() takes a step of any size from (t, x) with the
/// derivative f0 = f(t, x) known, and leaves the new state, its derivative and what the dense
/// output needs. The error is Hairer's combination of the 5th- and 3rd-order estimates, in
/// the norm scaled by atol + rtol·max(|x|, |x1|).
///
/// dense() evaluates the model (3 extra stages, once per step): the model passed to the last
/// attempt() must still be alive then.
template <ContinuousModel M>
class Dop853 {
 public:
  using State = typename M::State;
  static constexpr int kOrder = 8;
  static constexpr bool kHasErrorEstimate = true;
  /// Derivative evaluations per attempt(): 11 new stages and the end point's derivative.
  static constexpr int kStepEvaluations = 12;

  /// Takes one step of size h; returns the square of Hairer's error norm (<= 1 means
  /// acceptable), in the same units as Dopri5::attempt.
  ///
  /// Hairer's norm (dop853.f; scipy's DOP853._estimate_error_norm) is
  ///   err = |h|·E5² / sqrt(N·(E5² + 0.01·E3²)),
  /// where E5² and E3² are the sums of squares of the scaled 5th- and 3rd-order error
  /// estimates (without the factor h): E5 ~ h^5 and E3 ~ h^3, so for small h the 0.01·E3²
  /// term dominates the root and err ~ h·h^10/h^3 = h^8. Hence the step-size exponent 1/8 =
  /// 1/kOrder of the step control in simulate.h. Flattened as Dopri5::attempt is (the model's
  /// derivative inlined into the step in any translation unit).
  GAITLAB_FLATTEN double attempt(const M& m, double t, const State& x, const State& f0, double h,
                                 double rtol, double atol) {
    using dop853::Cols;
    m_ = &m;
    t0_ = t;
    h_ = h;
    x0_ = x;
    k_[0] = f0;
    stage<1>(t, x, h, Cols<0>{});
    stage<2>(t, x, h, Cols<0, 1>{});
    stage<3>(t, x, h, Cols<0, 2>{});
    stage<4>(t, x, h, Cols<0, 2, 3>{});
    stage<5>(t, x, h, Cols<0, 3, 4>{});
    stage<6>(t, x, h, Cols<0, 3, 4, 5>{});
    stage<7>(t, x, h, Cols<0, 3, 4, 5, 6>{});
    stage<8>(t, x, h, Cols<0, 3, 4, 5, 6, 7>{});
    stage<9>(t, x, h, Cols<0, 3, 4, 5, 6, 7, 8>{});
    stage<10>(t, x, h, Cols<0, 3, 4, 5, 6, 7, 8, 9>{});
    stage<11>(t, x, h, Cols<0, 3, 4, 5, 6, 7, 8, 9, 10>{});
    combine<12>(x1_, x, h, Cols<0, 5, 6, 7, 8, 9, 10, 11>{});
    k_[12] = m.derivative(t + h, x1_);
    dense_ready_ = false;

    using Err = Cols<0, 5, 6, 7, 8, 9, 10, 11>;
    static_assert(dop853::only_in(dop853::kE5, 16, {0, 5, 6, 7, 8, 9, 10, 11}));
    static_assert(dop853::only_in(dop853::kE3, 16, {0, 5, 6, 7, 8, 9, 10, 11}));
    double err5 = 0, err3 = 0;
    for (int i = 0; i < N; ++i) {
      const double scale = atol + rtol * std::max(std::abs(x[i]), std::abs(x1_[i]));
      const double e5 = weighted(dop853::kE5, i, Err{}) / scale;
      const double e3 = weighted(dop853::kE3, i, Err{}) / scale;
      err5 += e5 * e5;
      err3 += e3 * e3;
    }
    const double denominator = N * (err5 + 0.01 * err3);
    if (denominator <= 0) return 0.0;
    return h * h * err5 * err5 / denominator;
  }

  /// The state and derivative at the end of the last attempted step.
  const State& state() const { return x1_; }
  const State& derivative() const { return k_[12]; }

  /// The dense output at time t in [t0, t0 + h] of the last step (7th order).
  State dense(double t) {
    if (!dense_ready_) prepare_dense();
    const double s = (t - t0_) / h_;
    const double s1 = 1 - s;
    return State(
        x0_ +
        s * (r_[0] +
             s1 * (r_[1] + s * (r_[2] + s1 * (r_[3] + s * (r_[4] + s1 * (r_[5] + s * r_[6])))))));
  }

  /// Derivative evaluations dense() has made so far (3 per step it was called on).
  std::int64_t dense_evaluations() const { return dense_evaluations_; }

 private:
  static constexpr int N = State::RowsAtCompileTime;

  /// y = x + h·Σ_j a[S][j]·k_j over the listed stages (every nonzero a[S][j], checked).
  template <int S, int... J>
  void combine(State& y, const State& x, double h, dop853::Cols<J...>) const {
    static_assert(dop853::only_in(dop853::kA[S], S, {J...}));
    for (int i = 0; i < N; ++i) y[i] = (x[i] + ... + ((h * dop853::kA[S][J]) * k_[J][i]));
  }

  /// Stage S: k_S = f(t + c_S·h, x + h·Σ_j a[S][j]·k_j).
  template <int S, int... J>
  void stage(double t, const State& x, double h, dop853::Cols<J...> cols) {
    State y;
    combine<S>(y, x, h, cols);
    k_[S] = m_->derivative(t + dop853::kC[S] * h, y);
  }

  /// Σ_j w[j]·k_j[i] over the listed stages.
  template <int... J>
  double weighted(const dop853::Row& w, int i, dop853::Cols<J...>) const {
    return (0.0 + ... + (w[J] * k_[J][i]));
  }

  void prepare_dense() {
    using dop853::Cols;
    stage<13>(t0_, x0_, h_, Cols<0, 6, 7, 8, 9, 10, 11, 12>{});
    stage<14>(t0_, x0_, h_, Cols<0, 5, 6, 7, 10, 11, 12, 13>{});
    stage<15>(t0_, x0_, h_, Cols<0, 5, 6, 7, 8, 12, 13, 14>{});
    dense_evaluations_ += 3;
    const State delta = x1_ - x0_;
    r_[0] = delta;
    r_[1] = h_ * k_[0] - delta;
    r_[2] = 2 * delta - h_ * (k_[12] + k_[0]);
    using D = Cols<0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15>;
    for (int r = 0; r < 4; ++r) {
      for (int i = 0; i < N; ++i) r_[3 + r][i] = h_ * weighted(dop853::kD[r], i, D{});
    }
    dense_ready_ = true;
  }

  static_assert(dop853::only_in(dop853::kD[0], 16, {0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}));
  static_assert(dop853::only_in(dop853::kD[1], 16, {0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}));
  static_assert(dop853::only_in(dop853::kD[2], 16, {0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}));
  static_assert(dop853::only_in(dop853::kD[3], 16, {0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}));

  const M* m_ = nullptr;
  double t0_ = 0, h_ = 0;
  State x0_, x1_;
  std::array<State, 16> k_;  // the stages; k_[12] = f(t0 + h, x1); 13..15 for dense output
  std::array<State, 7> r_;   // the dense output's polynomial coefficients
  bool dense_ready_ = false;
  std::int64_t dense_evaluations_ = 0;
};

}  // namespace gaitlab::sim
