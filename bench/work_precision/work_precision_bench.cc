// gaitlab_work_precision: the work–precision table of issue 15. For three maps, the Van der Pol
// return map (vdp_setup.h), one compass-gait step (the post-impact step map,
// models/compass_gait/step_map.h) and one curved-foot step (models/curved_foot/foot_design.h),
// and tolerances 1e-3 … 1e-12 (rtol = atol = event time tolerance, one per decade), it measures
// the achieved error of the map against a reference (DOP853 at 1e-14; no map has a closed form)
// and the CPU time and derivative evaluations per map evaluation, for gaitlab's DP5 and DOP853,
// its Taylor method where the model has a Taylor jet (the Van der Pol and compass-gait maps;
// "derivative evals" then counts each jet as one), RK4 at fixed steps, and the Boost.Odeint peers:
// its dense-output runge_kutta_dopri5 and bulirsch_stoer_dense_out (crossing by bisection on the
// dense output, as bench/peers/ does) and its controlled runge_kutta_fehlberg78 (no dense output:
// the crossing located by Brent's method, sim::locate_root, on re-steps from the step's start).
//
//   gaitlab_work_precision [--quick] [--csv FILE] [--reference FILE]
//                              prints a Markdown table and a crossover summary
//
// Not a timed test: nothing here passes or fails. Times are thread CPU time, the minimum over
// 5 batches of at least 40 ms (10 ms with --quick) each.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
// make_controlled copies runge_kutta_fehlberg78 with its stage buffers not yet initialized
// (harmless: they are resized and written before use), which GCC's -Wuninitialized reports at
// -O3 inside Odeint's header.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop

#include "gaitlab/models/compass_gait/compass_gait.h"
#include "gaitlab/models/compass_gait/step_map.h"
#include "gaitlab/models/curved_foot/foot_design.h"
#include "gaitlab/models/van_der_pol/van_der_pol.h"
#include "gaitlab/sim/root_find.h"
#include "gaitlab/sim/simulate.h"
#include "gaitlab/version.h"
#include "vdp_setup.h"
#include "work_precision/measure.h"

namespace {

namespace odeint = boost::numeric::odeint;
using gaitlab::models::CompassGait;
using gaitlab::models::VanDerPol;
namespace sim = gaitlab::sim;
using gaitlab::bench::sci;
using gaitlab::bench::thread_cpu_seconds;

/// One map evaluation's answer: the next section coordinates (empty when it did not return)
/// and the derivative evaluations it took.
struct MapOut {
  Eigen::VectorXd next;
  std::int64_t evaluations = 0;
};

/// A method on a problem at one setting: the map from the index of a start.
using MapFn = std::function<MapOut(int start)>;

// ---------------------------------------------------------------------------------------------
// The two problems: starts on the section, the gaitlab map and the Odeint right-hand side,
// event function and output.

constexpr double kVdpMaxTime = gaitlab::bench::kMaxReturnTime;

sim::SimulationOptions gaitlab_options(sim::Method method, double tol, double t_final) {
  sim::SimulationOptions o;
  o.t_final = t_final;
  o.integrator.method = method;
  o.integrator.rtol = o.integrator.atol = tol;
  o.events.time_tolerance = tol;
  o.record_events = false;
  return o;
}

sim::SimulationOptions rk4_options(double h, double t_final) {
  sim::SimulationOptions o = gaitlab_options(sim::Method::kRungeKutta4, 1e-12, t_final);
  o.integrator.adaptive = false;
  o.integrator.fixed_step = h;
  return o;
}

/// One step of a walker: from section.lift(c) to the first crossing of `guard`, projected on
/// the post-impact section.
template <class Model, class Section, class Coords>
MapOut section_step(const Model& model, const Section& section, const Coords& c, int guard,
                    const sim::SimulationOptions& o) {
  const auto run = sim::simulate(model, section.lift(c), 0.0, o, sim::GuardStop{guard, 1});
  MapOut out;
  out.evaluations = run.derivative_evaluations;
  if (run.status == sim::Status::kStopConditionMet) out.next = section.project(run.x);
  return out;
}

struct Vdp {
  static constexpr const char* kName = "Van der Pol return map";
  static constexpr int N = 2;
  using Array = std::array<double, N>;
  VanDerPol model{{gaitlab::bench::kMu}};

  int starts() const { return static_cast<int>(gaitlab::bench::kStarts.size()); }

  MapOut gaitlab_map(const sim::SimulationOptions& o, int start) const {
    const auto stop = sim::SurfaceStop{[](double, const VanDerPol::State& x) { return x[0]; },
                                       sim::Crossing::kRising, 1};
    const auto run =
        sim::simulate(model, VanDerPol::State(0.0, gaitlab::bench::kStarts[start]), 0.0, o, stop);
    MapOut out;
    out.evaluations = run.derivative_evaluations;
    if (run.status == sim::Status::kStopConditionMet)
      out.next = Eigen::VectorXd::Constant(1, run.x[1]);
    return out;
  }
  sim::SimulationOptions options(sim::Method m, double tol) const {
    return gaitlab_options(m, tol, kVdpMaxTime);
  }
  sim::SimulationOptions fixed_options(double h) const { return rk4_options(h, kVdpMaxTime); }

  // The Odeint side: the same vector field on std::array, event x = 0 rising.
  double max_time() const { return kVdpMaxTime; }
  Array start_state(int start) const { return {0.0, gaitlab::bench::kStarts[start]}; }
  void rhs(const Array& s, Array& ds) const {
    const double mu = model.p.mu;
    ds[0] = s[1];
    ds[1] = -mu * (s[0] * s[0] - 1) * s[1] - s[0];
  }
  double event(const Array& s) const { return s[0]; }
  Eigen::VectorXd output(const Array& s) const { return Eigen::VectorXd::Constant(1, s[1]); }
};

struct Gait {
  static constexpr const char* kName = "compass-gait step map";
  static constexpr int N = 5;
  using Array = std::array<double, N>;
  CompassGait model;
  gaitlab::analysis::CompassGaitSection section{model};
  // The period-one gait at 3° (bench/compass_gait_bench.cc) and two starts off it.
  std::array<Eigen::Vector3d, 3> coords{Eigen::Vector3d(-0.218669, 1.092384, 0.377374),
                                        Eigen::Vector3d(-0.20, 1.05, 0.30),
                                        Eigen::Vector3d(-0.23, 1.12, 0.45)};

  int starts() const { return static_cast<int>(coords.size()); }

  MapOut gaitlab_map(const sim::SimulationOptions& o, int start) const {
    return section_step(model, section, coords[start], CompassGait::kHeelStrike, o);
  }
  sim::SimulationOptions options(sim::Method m, double tol) const {
    return gaitlab_options(m, tol, 10.0);
  }
  sim::SimulationOptions fixed_options(double h) const { return rk4_options(h, 10.0); }

  double max_time() const { return 10.0; }
  Array start_state(int start) const {
    const CompassGait::State x = section.lift(coords[start]);
    return {x[0], x[1], x[2], x[3], x[4]};
  }
  static CompassGait::State to_model(const Array& s) {
    return CompassGait::State(s[0], s[1], s[2], s[3], s[4]);
  }
  void rhs(const Array& s, Array& ds) const {
    const auto d = model.derivative(0, to_model(s));
    for (int i = 0; i < N; ++i) ds[i] = d[i];
  }
  double event(const Array& s) const {
    return model.guards(0, to_model(s))[CompassGait::kHeelStrike];
  }
  Eigen::VectorXd output(const Array& s) const {
    return section.project(model.impact(to_model(s)));
  }
};

struct CurvedFootStep {
  static constexpr const char* kName = "curved-foot step map";
  static constexpr int N = 6;
  using Array = std::array<double, N>;
  using Model = gaitlab::models::CurvedFoot;
  // bench/curved_foot_bench.cc's walker: Rs = 0.25 m, slope 0.027 rad, step period 0.356 s.
  Model model = gaitlab::experiments::sagittal_model({}, 0.25, 0.027, 0.356);
  gaitlab::experiments::CurvedFootStepSection section;
  std::array<Eigen::Vector4d, 3> coords = starts_near_gait();

  std::array<Eigen::Vector4d, 3> starts_near_gait() const {
    const auto gait = gaitlab::experiments::find_sagittal_gait(model);
    if (!gait.found) throw std::runtime_error("curved foot: no gait: " + gait.message);
    const Eigen::Vector4d x = gait.fixed_point.x;
    return {x, x + Eigen::Vector4d(0.01, -0.01, 0.05, -0.05),
            x + Eigen::Vector4d(-0.01, 0.01, -0.05, 0.1)};
  }
  int starts() const { return static_cast<int>(coords.size()); }

  MapOut gaitlab_map(const sim::SimulationOptions& o, int start) const {
    return section_step(model, section, coords[start], Model::kStepGuard, o);
  }
  sim::SimulationOptions options(sim::Method m, double tol) const {
    return gaitlab_options(m, tol, 5.0);
  }
  sim::SimulationOptions fixed_options(double h) const { return rk4_options(h, 5.0); }

  double max_time() const { return 5.0; }
  Array start_state(int start) const {
    const Model::State x = section.lift(coords[start]);
    Array a;
    for (int i = 0; i < N; ++i) a[i] = x[i];
    return a;
  }
  static Model::State to_model(const Array& s) {
    Model::State x;
    for (int i = 0; i < N; ++i) x[i] = s[i];
    return x;
  }
  void rhs(const Array& s, Array& ds) const {
    const auto d = model.derivative(0, to_model(s));
    for (int i = 0; i < N; ++i) ds[i] = d[i];
  }
  double event(const Array& s) const { return model.guards(0, to_model(s))[Model::kStepGuard]; }
  Eigen::VectorXd output(const Array& s) const {
    return section.project(model.reset(Model::kStepGuard, 0, to_model(s)).state);
  }
};

// ---------------------------------------------------------------------------------------------
// The Odeint peers: integrate until the event function rises through zero, locate the
// crossing to the tolerance, return the problem's output there.

/// Integrates with one of Odeint's dense-output steppers (dopri5 with its continuous
/// extension, Bulirsch–Stoer with its dense output) until the event rises through zero, then
/// bisects on the dense output to the event tolerance.
template <class P, class Stepper>
MapOut odeint_dense_map(const P& p, double tol, int start, Stepper stepper) {
  using Array = typename P::Array;
  std::int64_t evals = 0;
  auto rhs = [&](const Array& s, Array& ds, double) {
    ++evals;
    p.rhs(s, ds);
  };
  const Array x0 = p.start_state(start);
  stepper.initialize(x0, 0.0, 1e-3);
  double g_prev = p.event(x0);
  MapOut out;
  Array x;
  while (stepper.current_time() < p.max_time()) {
    const auto [t0, t1] = stepper.do_step(rhs);
    const double g1 = p.event(stepper.current_state());
    if (!(g_prev < 0 && g1 >= 0)) {
      g_prev = g1;
      continue;
    }
    double lo = t0, hi = t1;
    while (hi - lo > tol) {
      const double mid = 0.5 * (lo + hi);
      stepper.calc_state(mid, x);
      (p.event(x) < 0 ? lo : hi) = mid;
    }
    stepper.calc_state(hi, x);
    out.next = p.output(x);
    break;
  }
  out.evaluations = evals;
  return out;
}

template <class P>
MapOut odeint_dopri5_map(const P& p, double tol, int start) {
  return odeint_dense_map(
      p, tol, start,
      odeint::make_dense_output(tol, tol, odeint::runge_kutta_dopri5<typename P::Array>()));
}

template <class P>
MapOut odeint_bulirsch_stoer_map(const P& p, double tol, int start) {
  return odeint_dense_map(p, tol, start,
                          odeint::bulirsch_stoer_dense_out<typename P::Array>(tol, tol));
}

template <class P>
MapOut odeint_rkf78_map(const P& p, double tol, int start) {
  using Array = typename P::Array;
  std::int64_t evals = 0;
  auto rhs = [&](const Array& s, Array& ds, double) {
    ++evals;
    p.rhs(s, ds);
  };
  auto stepper = odeint::make_controlled(tol, tol, odeint::runge_kutta_fehlberg78<Array>());
  odeint::runge_kutta_fehlberg78<Array> restep;
  Array x = p.start_state(start);
  double t = 0, dt = 1e-3;
  double g_prev = p.event(x);
  MapOut out;
  while (t < p.max_time()) {
    const Array x_prev = x;
    const double t_prev = t;
    int tries = 0;
    while (stepper.try_step(rhs, x, t, dt) == odeint::fail) {
      if (++tries > 100) return out;
    }
    const double g1 = p.event(x);
    if (!(g_prev < 0 && g1 >= 0)) {
      g_prev = g1;
      continue;
    }
    Array y;
    auto state_at = [&](double tau) {
      restep.do_step(rhs, x_prev, t_prev, y, tau - t_prev);
      return y;
    };
    const sim::RootBracket rb = sim::locate_root([&](double tau) { return p.event(state_at(tau)); },
                                                 t_prev, t, g_prev, g1, tol);
    out.next = p.output(rb.t < t ? state_at(rb.t) : x);
    break;
  }
  out.evaluations = evals;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Measurement.

struct Row {
  std::string method;
  std::string setting;     // "1e-06" or "h = 0.01"
  double tol = 0;          // 0 for fixed steps
  double error = 0;        // max over starts and coordinates of |next − reference|
  double seconds = 0;      // CPU time per map evaluation
  double evaluations = 0;  // derivative evaluations per map evaluation
};

std::vector<Eigen::VectorXd> answers(const MapFn& map, int starts, std::int64_t* evals) {
  std::vector<Eigen::VectorXd> out;
  *evals = 0;
  for (int i = 0; i < starts; ++i) {
    const MapOut r = map(i);
    out.push_back(r.next);
    *evals += r.evaluations;
  }
  return out;
}

Row measure(const std::string& method, const std::string& setting, double tol, const MapFn& map,
            int starts, const std::vector<Eigen::VectorXd>& reference, double batch_seconds) {
  Row row{method, setting, tol};
  std::int64_t evals = 0;
  const auto got = answers(map, starts, &evals);
  for (int i = 0; i < starts; ++i) {
    row.error = got[i].size() == reference[i].size()
                    ? std::max(row.error, (got[i] - reference[i]).cwiseAbs().maxCoeff())
                    : std::numeric_limits<double>::infinity();
  }
  row.evaluations = static_cast<double>(evals) / starts;
  double best = std::numeric_limits<double>::infinity();
  volatile double sink = 0;
  for (int batch = 0; batch < 5; ++batch) {
    std::int64_t maps = 0;
    const double t0 = thread_cpu_seconds();
    double elapsed = 0;
    do {
      for (int i = 0; i < starts; ++i) {
        const MapOut r = map(i);
        if (r.next.size() > 0) sink = sink + r.next[0];
        ++maps;
      }
      elapsed = thread_cpu_seconds() - t0;
    } while (elapsed < batch_seconds);
    best = std::min(best, elapsed / static_cast<double>(maps));
  }
  row.seconds = best;
  return row;
}

/// An error, or "no return" when a start did not come back to the section.
std::string error_text(double e) {
  if (std::isfinite(e)) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2e", e);
    return buf;
  }
  return "no return";
}

std::string ratio(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

/// log-log interpolation of a method's CPU time at error `e` on its (error, time) points;
/// NaN when e is outside the points' range of errors.
double time_at_error(const std::vector<Row>& rows, const std::string& method, double e) {
  std::vector<std::pair<double, double>> pts;  // (log error, log time)
  for (const Row& r : rows) {
    if (r.method == method && r.error > 0 && std::isfinite(r.error)) {
      pts.emplace_back(std::log(r.error), std::log(r.seconds));
    }
  }
  std::sort(pts.begin(), pts.end());
  const double le = std::log(e);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    if (le >= pts[i].first && le <= pts[i + 1].first) {
      const double w = (le - pts[i].first) / (pts[i + 1].first - pts[i].first);
      return std::exp(pts[i].second + w * (pts[i + 1].second - pts[i].second));
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// Where the rows go besides the Markdown on stdout: a CSV of every row of every problem (for
/// bench/work_precision/plot.py) and a JSON of each problem's starts and reference answers (for
/// the scipy peer, bench/peers/work_precision_scipy.py, to measure against the same reference).
struct Outputs {
  std::FILE* csv = nullptr;
  std::string reference_json;  // the problems' entries, comma-separated
};

std::string json_vector(const Eigen::VectorXd& v) {
  std::string out = "[";
  char buf[40];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", v[i]);
    out += buf;
  }
  return out + "]";
}

/// A problem's start `i` as the model's whole state (its Odeint array).
template <class P>
Eigen::VectorXd start_vector(const P& p, int i) {
  const typename P::Array a = p.start_state(i);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), static_cast<Eigen::Index>(a.size()));
}

template <class P>
void run_problem(const P& p, bool quick, Outputs& outputs) {
  const double batch = quick ? 0.01 : 0.04;
  const int n = p.starts();
  // The reference: DOP853 at 1e-14 (no closed form), checked against DP5 at 1e-14.
  std::int64_t evals = 0;
  const auto reference = answers(
      [&](int i) { return p.gaitlab_map(p.options(sim::Method::kDormandPrince853, 1e-14), i); }, n,
      &evals);
  const auto check = answers(
      [&](int i) { return p.gaitlab_map(p.options(sim::Method::kDormandPrince45, 1e-14), i); }, n,
      &evals);
  double floor = 0;
  for (int i = 0; i < n; ++i)
    floor = std::max(floor, (reference[i] - check[i]).cwiseAbs().maxCoeff());

  std::vector<Row> rows;
  for (int k = 3; k <= 12; ++k) {
    const double tol = std::pow(10.0, -k);
    const std::string s = sci(tol);
    const auto o5 = p.options(sim::Method::kDormandPrince45, tol);
    const auto o8 = p.options(sim::Method::kDormandPrince853, tol);
    rows.push_back(measure(
        "gaitlab DP5", s, tol, [&](int i) { return p.gaitlab_map(o5, i); }, n, reference, batch));
    rows.push_back(measure(
        "gaitlab DOP853", s, tol, [&](int i) { return p.gaitlab_map(o8, i); }, n, reference,
        batch));
    if constexpr (sim::TaylorModel<decltype(p.model)>) {
      const auto ot = p.options(sim::Method::kTaylor, tol);
      rows.push_back(measure(
          "gaitlab Taylor", s, tol, [&](int i) { return p.gaitlab_map(ot, i); }, n, reference,
          batch));
    }
    rows.push_back(measure(
        "Odeint dopri5", s, tol, [&](int i) { return odeint_dopri5_map(p, tol, i); }, n, reference,
        batch));
    rows.push_back(measure(
        "Odeint rkf78", s, tol, [&](int i) { return odeint_rkf78_map(p, tol, i); }, n, reference,
        batch));
    rows.push_back(measure(
        "Odeint Bulirsch-Stoer", s, tol,
        [&](int i) { return odeint_bulirsch_stoer_map(p, tol, i); }, n, reference, batch));
  }
  for (double h : {0.1, 0.03, 0.01, 0.003, 0.001}) {
    char s[32];
    std::snprintf(s, sizeof s, "h = %g", h);
    const auto o = p.fixed_options(h);
    rows.push_back(measure(
        "gaitlab RK4", s, 0, [&](int i) { return p.gaitlab_map(o, i); }, n, reference, batch));
  }

  if (outputs.csv != nullptr) {
    for (const Row& r : rows) {
      std::fprintf(outputs.csv, "%s,%s,%s,%.3e,%.6e,%.6e,%.1f\n", P::kName, r.method.c_str(),
                   r.setting.c_str(), r.tol, r.error, r.seconds, r.evaluations);
    }
  }
  std::string entry = outputs.reference_json.empty() ? "" : ",\n";
  entry += std::string("  \"") + P::kName + "\": {\"starts\": [";
  for (int i = 0; i < n; ++i) entry += (i ? ", " : "") + json_vector(start_vector(p, i));
  entry += "], \"reference\": [";
  for (int i = 0; i < n; ++i) entry += (i ? ", " : "") + json_vector(reference[i]);
  outputs.reference_json += entry + "]}";

  std::printf("\n### %s (%d starts; reference DOP853 at 1e-14, %.1e from DP5 at 1e-14)\n\n",
              P::kName, n, floor);
  std::printf("| tolerance | method | max error | CPU µs / map | derivative evals / map |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %s | %s | %.2f | %.0f |\n", r.setting.c_str(), r.method.c_str(),
                error_text(r.error).c_str(), 1e6 * r.seconds, r.evaluations);
  }
  // At equal achieved error: DP5's time (log-log interpolated between its tolerances) at each
  // DOP853 point's error, over DOP853's time.
  std::printf("\nDOP853 against DP5 at DOP853's achieved error (DP5's time interpolated):\n\n");
  std::printf("| tolerance | DOP853 error | DOP853 µs | DP5 µs at that error | DP5 / DOP853 |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    if (r.method != "gaitlab DOP853") continue;
    const double t5 = time_at_error(rows, "gaitlab DP5", r.error);
    std::printf("| %s | %s | %.2f | %s | %s |\n", r.setting.c_str(), error_text(r.error).c_str(),
                1e6 * r.seconds, std::isnan(t5) ? "out of range" : ratio(1e6 * t5).c_str(),
                std::isnan(t5) ? "–" : ratio(t5 / r.seconds).c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string csv_path, reference_path;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc) {
      csv_path = argv[++i];
    } else if (std::strcmp(argv[i], "--reference") == 0 && i + 1 < argc) {
      reference_path = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: gaitlab_work_precision [--quick] [--csv FILE] [--reference FILE]\n");
      return 2;
    }
  }
  Outputs outputs;
  if (!csv_path.empty()) {
    outputs.csv = std::fopen(csv_path.c_str(), "w");
    if (outputs.csv == nullptr) {
      std::fprintf(stderr, "gaitlab_work_precision: cannot write --csv %s\n", csv_path.c_str());
      return 1;
    }
    std::fprintf(outputs.csv, "problem,method,setting,tolerance,error,cpu_seconds,evaluations\n");
  }
  std::printf("gaitlab_work_precision: %s, %s, %s\n", gaitlab::kGitDescribe, gaitlab::kCompiler,
              gaitlab::kBuildType);
  run_problem(Vdp{}, quick, outputs);
  run_problem(Gait{}, quick, outputs);
  run_problem(CurvedFootStep{}, quick, outputs);
  if (outputs.csv != nullptr) std::fclose(outputs.csv);
  if (!reference_path.empty()) {
    std::FILE* f = std::fopen(reference_path.c_str(), "w");
    if (f == nullptr) {
      std::fprintf(stderr, "gaitlab_work_precision: cannot write --reference %s\n",
                   reference_path.c_str());
      return 1;
    }
    std::fprintf(f, "{\n%s\n}\n", outputs.reference_json.c_str());
    std::fclose(f);
  }
  return 0;
}
