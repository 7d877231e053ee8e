#include "gaitlab/experiments/compass_gait_atlas.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "basin_animation.h"
#include "gaitlab/analysis/basin.h"
#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/analysis/lyapunov.h"
#include "gaitlab/io/progress.h"
#include "gaitlab/models/compass_gait/config.h"
#include "gaitlab/models/compass_gait/families.h"
#include "gaitlab/models/simplest_walker/scaling.h"
#include "gaitlab/parallel/distributed_map.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/parallel/parallel_for.h"

namespace gaitlab::experiments {
namespace {

using analysis::BifurcationKind;
using analysis::CompassGaitFamily;
using analysis::CompassGaitFamily2;
using analysis::CompassGaitParameter;
using models::CompassGait;
using Coords = Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Feigenbaum's δ: the limit of the ratio of successive flip intervals along a cascade.
constexpr double kFeigenbaumDelta = 4.669201609102990;

/// The typed parameters of compass-gait-atlas (experiments/compass-gait-atlas.toml).
struct AtlasParams {
  CompassGait::Params model;
  double tolerance = 1e-10;        // integrator rtol = atol = event time tolerance
  double min_deg = 0.5;            // slope range of the one-parameter diagrams [deg]
  double max_deg = 5.4;            // [deg]
  double newton_tolerance = 1e-9;  // max|r(c) − c| at an accepted branch point [rad, rad/s]
  double max_step = 0.05;          // largest arclength step (scaled units)
  int cascade_depth = 3;           // flips followed: of period 1, 2, ..., 2^(depth−1)
  double mass_ratio_min = 1.0;     // μ = m_h/m range of the flip curves
  double mass_ratio_max = 6.0;
  double length_ratio_min = 0.6;  // β = b/a range of the flip curves
  double length_ratio_max = 1.8;
  int curve_points = 200;              // points per flip curve and direction
  int transient_steps = 4000;          // brute force: steps walked before comparing
  int recorded_steps = 20;             // brute force: steps compared
  double bisection_width_deg = 0.005;  // brute force: bracket width at the end [deg]
  double lyapunov_min_deg = 4.0;       // slope range of the Lyapunov sweep [deg]
  double lyapunov_max_deg = 5.25;      // [deg]
  int lyapunov_points = 126;           // slopes swept
  int lyapunov_transient = 500;        // steps walked before averaging
  int lyapunov_steps = 2000;           // steps averaged
  std::vector<double> basin_slopes_deg{2.0, 3.0, 4.0};  // slopes of the 3-D basins [deg]
  int basin_points = 24;                                // grid points per axis
  double basin_stance_min = -0.6;                       // θst range of the grid [rad]
  double basin_stance_max = 0.0;
  double basin_stance_rate_min = 0.0;  // θ̇st range [rad/s]
  double basin_stance_rate_max = 3.0;
  double basin_swing_rate_min = -2.0;  // θ̇sw range [rad/s]
  double basin_swing_rate_max = 4.0;
  int basin_max_steps = 60;        // steps before a point is undecided
  double basin_tolerance = 1e-2;   // max-norm distance to the gait counted as converged
  double basin_integrator = 1e-8;  // the sweep's integrator rtol = atol = event tolerance
  double simplest_min = 1e-4;      // slope range of the simplest walker's scaling fit [rad]
  double simplest_max = 1e-2;      // [rad]
  int simplest_points = 9;         // log-spaced slopes of the fit
};

AtlasParams read_params(io::Config& c) {
  AtlasParams p;
  p.model = models::read_compass_gait(c);
  io::Config& i = c.table("integrator");
  p.tolerance = i.number("tolerance", p.tolerance, io::Range::closed(1e-14, 1e-6));
  io::Config& s = c.table("slope");
  p.min_deg = s.number("min_deg", p.min_deg, io::Range::closed(0, 30));
  p.max_deg = s.number("max_deg", p.max_deg, io::Range::closed(0, 30));
  s.require(p.min_deg < p.max_deg, "min_deg < max_deg", {"min_deg", "max_deg"});
  c.require(p.min_deg * kDeg <= p.model.slope && p.model.slope <= p.max_deg * kDeg,
            "slope.min_deg <= model.slope_deg <= slope.max_deg",
            {"model.slope_deg", "slope.min_deg", "slope.max_deg"});
  p.newton_tolerance =
      s.number("newton_tolerance", p.newton_tolerance, io::Range::closed(1e-13, 1e-5));
  p.max_step = s.number("max_step", p.max_step, {0, 1, false, true});
  p.cascade_depth = static_cast<int>(s.integer("cascade_depth", p.cascade_depth, 1, 5));
  io::Config& k = c.table("curves");
  p.mass_ratio_min = k.number("mass_ratio_min", p.mass_ratio_min, io::Range::open(0, 1e4));
  p.mass_ratio_max = k.number("mass_ratio_max", p.mass_ratio_max, io::Range::open(0, 1e4));
  p.length_ratio_min = k.number("length_ratio_min", p.length_ratio_min, io::Range::open(0, 100));
  p.length_ratio_max = k.number("length_ratio_max", p.length_ratio_max, io::Range::open(0, 100));
  const double mu = p.model.hip_mass / p.model.leg_mass, beta = p.model.b / p.model.a;
  c.require(p.mass_ratio_min < mu && mu < p.mass_ratio_max,
            "curves.mass_ratio_min < model.hip_mass / model.leg_mass < curves.mass_ratio_max",
            {"curves.mass_ratio_min", "curves.mass_ratio_max", "model.hip_mass", "model.leg_mass"});
  c.require(p.length_ratio_min < beta && beta < p.length_ratio_max,
            "curves.length_ratio_min < model.b / model.a < curves.length_ratio_max",
            {"curves.length_ratio_min", "curves.length_ratio_max", "model.a", "model.b"});
  p.curve_points = static_cast<int>(k.integer("max_points", p.curve_points, 2, 100000));
  io::Config& b = c.table("brute_force");
  p.transient_steps =
      static_cast<int>(b.integer("transient_steps", p.transient_steps, 1, 10000000));
  p.recorded_steps = static_cast<int>(b.integer("recorded_steps", p.recorded_steps, 2, 1000000));
  p.bisection_width_deg =
      b.number("bisection_width_deg", p.bisection_width_deg, io::Range::open(0, 1));
  io::Config& l = c.table("lyapunov");
  p.lyapunov_min_deg = l.number("min_deg", p.lyapunov_min_deg, io::Range::closed(0, 30));
  p.lyapunov_max_deg = l.number("max_deg", p.lyapunov_max_deg, io::Range::closed(0, 30));
  l.require(p.lyapunov_min_deg < p.lyapunov_max_deg, "min_deg < max_deg", {"min_deg", "max_deg"});
  c.require(p.min_deg <= p.lyapunov_min_deg && p.lyapunov_max_deg <= p.max_deg,
            "slope.min_deg <= lyapunov.min_deg and lyapunov.max_deg <= slope.max_deg (the sweep "
            "is seeded from the period-one branch)",
            {"slope.min_deg", "slope.max_deg", "lyapunov.min_deg", "lyapunov.max_deg"});
  p.lyapunov_points = static_cast<int>(l.integer("points", p.lyapunov_points, 2, 100000));
  p.lyapunov_transient =
      static_cast<int>(l.integer("transient_steps", p.lyapunov_transient, 0, 10000000));
  p.lyapunov_steps = static_cast<int>(l.integer("steps", p.lyapunov_steps, 1, 10000000));
  io::Config& v = c.table("basin");
  p.basin_slopes_deg = v.numbers("slopes_deg", p.basin_slopes_deg, io::Range::closed(0, 30), 1, 16);
  p.basin_points = static_cast<int>(v.integer("points", p.basin_points, 2, 512));
  p.basin_stance_min = v.number("stance_min", p.basin_stance_min, io::Range::closed(-1.5, 1.5));
  p.basin_stance_max = v.number("stance_max", p.basin_stance_max, io::Range::closed(-1.5, 1.5));
  p.basin_stance_rate_min =
      v.number("stance_rate_min", p.basin_stance_rate_min, io::Range::closed(-20, 20));
  p.basin_stance_rate_max =
      v.number("stance_rate_max", p.basin_stance_rate_max, io::Range::closed(-20, 20));
  p.basin_swing_rate_min =
      v.number("swing_rate_min", p.basin_swing_rate_min, io::Range::closed(-20, 20));
  p.basin_swing_rate_max =
      v.number("swing_rate_max", p.basin_swing_rate_max, io::Range::closed(-20, 20));
  v.require(p.basin_stance_min < p.basin_stance_max, "stance_min < stance_max",
            {"stance_min", "stance_max"});
  v.require(p.basin_stance_rate_min < p.basin_stance_rate_max, "stance_rate_min < stance_rate_max",
            {"stance_rate_min", "stance_rate_max"});
  v.require(p.basin_swing_rate_min < p.basin_swing_rate_max, "swing_rate_min < swing_rate_max",
            {"swing_rate_min", "swing_rate_max"});
  p.basin_max_steps = static_cast<int>(v.integer("max_steps", p.basin_max_steps, 1, 100000));
  p.basin_tolerance = v.number("tolerance", p.basin_tolerance, io::Range::open(0, 1));
  p.basin_integrator =
      v.number("integrator_tolerance", p.basin_integrator, io::Range::closed(1e-14, 1e-4));
  io::Config& w = c.table("simplest_walker");
  p.simplest_min = w.number("min_slope", p.simplest_min, io::Range::closed(1e-7, 0.014));
  p.simplest_max = w.number("max_slope", p.simplest_max, io::Range::closed(1e-7, 0.014));
  w.require(p.simplest_min < p.simplest_max, "min_slope < max_slope", {"min_slope", "max_slope"});
  p.simplest_points = static_cast<int>(w.integer("points", p.simplest_points, 2, 1000));
  return p;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// One branch of the cascade: period n = 2^level gaits of the n-step map, with its first
/// located period doubling (the next level's birth).
struct CascadeLevel {
  int period = 1;
  analysis::ArclengthBranch<3> branch;
  std::vector<analysis::LocatedBifurcation<3>> located;
};

/// The first converged period doubling of a level, or nullptr.
const analysis::LocatedBifurcation<3>* first_flip(const CascadeLevel& level) {
  for (const auto& b : level.located) {
    if (b.converged && b.kind == BifurcationKind::kPeriodDoubling) return &b;
  }
  return nullptr;
}

/// Whether steady walking at `slope` alternates: from the period-one gait (Newton from `guess`)
/// nudged, walk `transient` steps, then compare consecutive step periods over `recorded` more.
/// nullopt when the gait is not found or the walker falls.
std::optional<bool> alternates(const CompassGaitFamily& family, double slope, const Coords& guess,
                               int transient, int recorded) {
  const auto map = family(slope);
  const auto fp = analysis::find_fixed_point(map.map(), guess, {.tolerance = 1e-9});
  if (!fp.converged) return std::nullopt;
  Coords c = fp.x + Coords(0, 1e-3, 0);
  double spread = 0, last = 0;
  for (int n = 0; n < transient + recorded; ++n) {
    const auto r = map.map()(c);
    if (!r.returned) return std::nullopt;
    if (n > transient) spread = std::max(spread, std::abs(r.period - last));
    last = r.period;
    c = r.next;
  }
  return spread > 1e-5;  // [s]
}

/// branches.csv: each point of each branch with its whole orbit (the n steps of a period-n
/// gait), so that the cascade draws as the classic bifurcation diagram.
void add_branch_rows(io::CsvTable& t, double family_code, int period, const CompassGaitFamily& f,
                     const analysis::ArclengthBranch<3>& b) {
  for (const auto& pt : b.points) {
    const auto map = f(pt.parameter);
    Coords c = pt.x;
    for (int step = 0; step < period; ++step) {
      const auto r = map.map()(c);
      if (!r.returned) break;
      t.add_row({family_code, static_cast<double>(period), pt.parameter / kDeg,
                 static_cast<double>(step), c[0], r.period, pt.stable ? 1.0 : 0.0,
                 pt.multipliers.size() > 0 ? std::abs(pt.multipliers[0]) : kNaN});
      c = r.next;
    }
  }
}

/// One flip curve in (γ, second parameter): of the period-`period` gait, both directions from
/// the located flip `pd` at the model's parameters, joined in increasing order of the second.
struct FlipCurve {
  int period = 1;
  CompassGaitParameter second = CompassGaitParameter::kMassRatio;
  std::vector<analysis::BifurcationCurvePoint<3>> points;
  std::string stop_reasons;
  double seconds = 0;
};

FlipCurve flip_curve(const AtlasParams& p, const sim::SimulationOptions& options, int period,
                     CompassGaitParameter second, const analysis::LocatedBifurcation<3>& pd) {
  const auto t0 = std::chrono::steady_clock::now();
  FlipCurve out;
  out.period = period;
  out.second = second;
  const CompassGaitFamily2 family2{p.model, CompassGaitParameter::kSlope, second, options};
  analysis::CurveOptions o;
  const bool mu = second == CompassGaitParameter::kMassRatio;
  o.lower = Eigen::Vector2d(p.min_deg * kDeg, mu ? p.mass_ratio_min : p.length_ratio_min);
  o.upper = Eigen::Vector2d(30 * kDeg, mu ? p.mass_ratio_max : p.length_ratio_max);
  o.parameter_scale = Eigen::Vector2d(1, 0.1);
  o.arclength.tolerance = p.newton_tolerance;
  o.arclength.max_points = p.curve_points;
  const Eigen::Vector2d p0(pd.parameter, analysis::parameter_value(p.model, second));
  for (const int dir : {-1, +1}) {
    const auto curve =
        period == 1
            ? analysis::continue_bifurcation_curve(family2, BifurcationKind::kPeriodDoubling, pd.x,
                                                   p0, dir, o)
            : analysis::continue_bifurcation_curve(
                  [&](double s, double q) { return analysis::iterated(family2(s, q), period); },
                  BifurcationKind::kPeriodDoubling, pd.x, p0, dir, o);
    out.stop_reasons += (dir < 0 ? "decreasing: " : "; increasing: ") + curve.stop_reason;
    if (dir < 0) {
      out.points.assign(curve.points.rbegin(), curve.points.rend());
    } else {
      const std::size_t skip = out.points.empty() ? 0 : 1;  // the shared first point
      out.points.insert(out.points.end(),
                        curve.points.begin() + std::min(skip, curve.points.size()),
                        curve.points.end());
    }
  }
  out.seconds = seconds_since(t0);
  return out;
}

/// The cascade in slope from the long-period gait: levels 0 and 1 (period one both ways from
/// the model's slope, and period two from its first flip) by compass_gait_diagram, then each
/// period-2n branch from the period-n flip.
std::vector<CascadeLevel> follow_cascade(const AtlasParams& p, const CompassGaitFamily& family,
                                         const analysis::BranchOptions& options, const Coords& x0) {
  std::vector<CascadeLevel> levels;
  const auto d = analysis::compass_gait_diagram(family, x0, p.model.slope, options);
  levels.push_back({1, d.period_one, d.period_one_bifurcations});
  if (p.cascade_depth >= 2 && !d.period_two.points.empty()) {
    levels.push_back({2, d.period_two, d.period_two_bifurcations});
  }
  for (int level = static_cast<int>(levels.size()); level < p.cascade_depth; ++level) {
    const auto* pd = first_flip(levels.back());
    if (pd == nullptr) break;
    const int period = 2 * levels.back().period;
    const auto map_at = [&](double s) { return analysis::iterated(family(s), period); };
    CascadeLevel next;
    next.period = period;
    next.branch =
        analysis::continue_arclength(map_at, analysis::period_two_seed(*pd, 1e-3), options);
    next.located = analysis::locate_bifurcations(map_at, next.branch);
    levels.push_back(std::move(next));
  }
  return levels;
}

/// The second parameter where the period-`period` gait flips at the model's own slope, located
/// from the nearest point of `curve` (NaN when the curve does not reach that slope).
double flip_at_model_slope(const AtlasParams& p, const sim::SimulationOptions& options,
                           const FlipCurve& curve) {
  double best = std::numeric_limits<double>::infinity();
  const analysis::BifurcationCurvePoint<3>* near = nullptr;
  for (const auto& pt : curve.points) {
    if (std::abs(pt.parameters[0] - p.model.slope) < best) {
      best = std::abs(pt.parameters[0] - p.model.slope);
      near = &pt;
    }
  }
  if (near == nullptr || best > 0.2 * kDeg) return kNaN;
  const CompassGaitFamily at_slope{p.model, curve.second, options};
  const auto located =
      curve.period == 1
          ? analysis::locate_bifurcation(at_slope, BifurcationKind::kPeriodDoubling, near->x,
                                         near->parameters[1])
          : analysis::locate_bifurcation(
                [&](double q) { return analysis::iterated(at_slope(q), curve.period); },
                BifurcationKind::kPeriodDoubling, near->x, near->parameters[1]);
  return located.converged ? located.parameter : kNaN;
}

/// The state of the point of `branch` (non-empty) nearest to parameter value `p`.
Coords nearest_on_branch(const analysis::ArclengthBranch<3>& branch, double p) {
  Coords seed = branch.points.front().x;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& pt : branch.points) {
    if (std::abs(pt.parameter - p) < best) {
      best = std::abs(pt.parameter - p);
      seed = pt.x;
    }
  }
  return seed;
}

/// One slope of the Lyapunov sweep: the spectrum along the walker's orbit from its period-one
/// gait nudged, and ln of that gait's largest |multiplier| (what λ1 is while the gait is
/// stable).
struct LyapunovRow {
  double slope = 0;  // [rad]
  analysis::LyapunovResult<3> result;
  double ln_radius = kNaN;  // ln max|λ(DP)| of the period-one gait, NaN when not found
};

/// λ over [lyapunov.min_deg, lyapunov.max_deg], each slope's orbit seeded from the nearest
/// point of the period-one branch (Newton at the slope itself); the slopes are shared between
/// the MPI ranks and their threads, every rank receiving every row.
std::vector<LyapunovRow> lyapunov_sweep(const AtlasParams& p, const CompassGaitFamily& family,
                                        const analysis::ArclengthBranch<3>& branch, int threads) {
  const analysis::GridAxis axis{p.lyapunov_min_deg * kDeg, p.lyapunov_max_deg * kDeg,
                                p.lyapunov_points};
  const auto sweep = [&](std::size_t k) -> parallel::Row {
    const double slope = axis.at(static_cast<int>(k));
    const auto map = family(slope);
    Coords seed = nearest_on_branch(branch, slope);
    double ln_radius = kNaN;
    const auto fp = analysis::find_fixed_point(map, seed, {.tolerance = 1e-11});
    if (fp.converged) {
      seed = fp.x;
      ln_radius = std::log(map.jacobian(fp.x).eigenvalues().cwiseAbs().maxCoeff());
    }
    const auto r = analysis::lyapunov_spectrum(map, seed + Coords(0, 1e-3, 0),
                                               {p.lyapunov_transient, p.lyapunov_steps});
    return {slope,           ln_radius,      double(r.complete), double(r.failed_step),
            double(r.steps), r.exponents[0], r.exponents[1],     r.exponents[2],
            r.mean_period,   r.last[0],      r.last[1],          r.last[2]};
  };
  const auto rows = parallel::distributed_map(
      static_cast<std::size_t>(axis.count), threads, sweep, [](std::size_t) {},
      parallel::MpiWorld{});
  std::vector<LyapunovRow> out(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& v = rows[k];
    out[k].slope = v[0];
    out[k].ln_radius = v[1];
    out[k].result.complete = v[2] != 0;
    out[k].result.failed_step = static_cast<int>(v[3]);
    out[k].result.steps = static_cast<int>(v[4]);
    out[k].result.exponents = Coords(v[5], v[6], v[7]);
    out[k].result.mean_period = v[8];
    out[k].result.last = Coords(v[9], v[10], v[11]);
  }
  return out;
}

}  // namespace

void run_compass_gait_atlas(io::Config& config, RunContext& ctx) {
  const AtlasParams p = read_params(config);
  ctx.parameters_read();
  io::Metrics& m = *ctx.metrics;
  const sim::SimulationOptions options = analysis::compass_gait_family_options(p.tolerance);
  const CompassGaitFamily family{p.model, CompassGaitParameter::kSlope, options};
  analysis::BranchOptions branch;
  branch.p_min = p.min_deg * kDeg;
  branch.p_max = p.max_deg * kDeg;
  branch.arclength.tolerance = p.newton_tolerance;
  branch.arclength.initial_step = std::min(1e-2, p.max_step);
  branch.arclength.max_step = p.max_step;

  // The two period-one gaits at the model's slope, by Newton from those of fig4-6's walker.
  const auto gait_at = [&](analysis::CompassGaitPeriodOneGait g) {
    const auto fp = analysis::find_fixed_point(
        family(p.model.slope), analysis::compass_gait_gait_at_3deg(g), {.tolerance = 1e-11});
    return fp.converged ? std::optional<Coords>(fp.x) : std::nullopt;
  };
  const auto long_gait = gait_at(analysis::CompassGaitPeriodOneGait::kLongPeriod);
  if (!long_gait) {
    throw std::runtime_error(
        "compass-gait-atlas: no period-one gait near fig4-6's at the model's slope (Newton did "
        "not converge); choose [model] nearer to fig4-6's walker");
  }
  const auto short_gait = gait_at(analysis::CompassGaitPeriodOneGait::kShortPeriod);

  io::Progress progress("compass-gait-atlas", 7);
  auto t0 = std::chrono::steady_clock::now();
  const std::vector<CascadeLevel> cascade = follow_cascade(p, family, branch, *long_gait);
  std::optional<analysis::CompassGaitDiagram> short_diagram;
  if (short_gait)
    short_diagram = analysis::compass_gait_diagram(family, *short_gait, p.model.slope, branch);
  m.add("wall_time_slope_diagrams_s", seconds_since(t0), "s").note =
      "both period-one families and the cascade, by arclength continuation with located "
      "bifurcations";
  progress.advance();

  io::CsvTable branches{{"family", "period", "slope_deg", "step", "stance_angle", "step_period",
                         "stable", "spectral_radius"},
                        {}};
  io::CsvTable bifurcations{
      {"family", "period", "kind", "slope_deg", "stance_angle", "critical_distance", "converged"},
      {}};
  int folds = 0;
  double worst_flip = 0;
  const auto add_located = [&](double family_code, int period,
                               const std::vector<analysis::LocatedBifurcation<3>>& located) {
    for (const auto& b : located) {
      const bool fold = b.kind == BifurcationKind::kFold;
      folds += fold ? 1 : 0;
      if (!fold && b.converged) worst_flip = std::max(worst_flip, b.critical_distance());
      bifurcations.add_row({family_code, static_cast<double>(period), fold ? 0.0 : 1.0,
                            b.parameter / kDeg, b.x[0], b.critical_distance(),
                            b.converged ? 1.0 : 0.0});
    }
  };
  for (const auto& level : cascade) {
    add_branch_rows(branches, 0, level.period, family, level.branch);
    add_located(0, level.period, level.located);
  }
  if (short_diagram) {
    add_branch_rows(branches, 1, 1, family, short_diagram->period_one);
    add_located(1, 1, short_diagram->period_one_bifurcations);
  }
  ctx.writer->write_csv("branches.csv", branches);
  ctx.writer->write_csv("bifurcations.csv", bifurcations);

  m.add("period_one_branch_points", static_cast<double>(cascade.front().branch.points.size()))
      .note = "points of the long-period gait's branch over [slope.min_deg, slope.max_deg]";
  m.add("folds_located", folds).note = "folds on either period-one family or the cascade";
  std::vector<double> flips;
  for (const auto& level : cascade) {
    const auto* pd = first_flip(level);
    if (pd == nullptr) break;
    flips.push_back(pd->parameter);
    auto& flip =
        m.add("period_doubling_slope_" + std::to_string(flips.size()), pd->parameter / kDeg, "deg");
    flip.note = "the period-" + std::to_string(level.period) + " gait's flip (multiplier −1)";
    // Goswami, Thuilot & Espiau's printed slopes for μ = 2, β = 1, to their digits.
    constexpr std::array<double, 3> kGoswami{4.37, 4.9, 5.01}, kDigits{0.03, 0.05, 0.01};
    if (flips.size() <= kGoswami.size() && p.model.hip_mass == 2 * p.model.leg_mass &&
        p.model.a == p.model.b) {
      flip.reference = kGoswami[flips.size() - 1];
      flip.tolerance = kDigits[flips.size() - 1];
      flip.reference_source =
          "Goswami, Thuilot & Espiau 1996 (INRIA RR-2996, Sec. 4.2.1 and 4.2.4: the symmetric "
          "gait doubles at 4.37°, again at 4.9°, 8-periodic at 5.01°), as transcribed by the "
          "public project nyasuto/crane (src/crane/references_goswami.py); not checked here "
          "against the report itself";
    }
  }
  auto& worst = m.add("flip_multiplier_error", worst_flip);
  worst.note = "max over the located flips of min |λ + 1|";
  worst.reference = 0;
  worst.reference_source = "a multiplier −1 at a period doubling";
  worst.tolerance = 1e-6;
  if (flips.size() >= 3) {
    auto& r = m.add("flip_interval_ratio", (flips[1] - flips[0]) / (flips[2] - flips[1]));
    r.note = "(γ2 − γ1)/(γ3 − γ2); along a cascade the ratio tends to Feigenbaum's δ = " +
             std::to_string(kFeigenbaumDelta).substr(0, 6) + " (not reached after three flips)";
  }
  if (short_diagram) {
    bool unstable = true;
    for (const auto& pt : short_diagram->period_one.points) unstable = unstable && !pt.stable;
    m.add("short_period_gait_unstable", unstable ? 1 : 0).note =
        "1 when every point of the short-period family's branch is unstable";
    const auto& pts = short_diagram->period_one.points;
    m.add("short_period_branch_min_slope", pts.front().parameter / kDeg, "deg").note =
        short_diagram->period_one.stop_reason;
    m.add("short_period_branch_max_slope", pts.back().parameter / kDeg, "deg");
  }
  progress.advance();

  // Brute force: bisect the slope where steady walking starts to alternate.
  if (!flips.empty()) {
    t0 = std::chrono::steady_clock::now();
    const auto* pd = first_flip(cascade.front());
    double lo = pd->parameter - 3e-3, hi = pd->parameter + 3e-3;
    const auto lo_alt = alternates(family, lo, pd->x, p.transient_steps, p.recorded_steps);
    const auto hi_alt = alternates(family, hi, pd->x, p.transient_steps, p.recorded_steps);
    double brute = kNaN;
    if (lo_alt && hi_alt && !*lo_alt && *hi_alt) {
      while (hi - lo > p.bisection_width_deg * kDeg) {
        const double mid = (lo + hi) / 2;
        const auto a = alternates(family, mid, pd->x, p.transient_steps, p.recorded_steps);
        if (!a) break;
        (*a ? hi : lo) = mid;
      }
      brute = (lo + hi) / 2;
    }
    auto& b = m.add("brute_force_flip_slope", brute / kDeg, "deg");
    b.reference = pd->parameter / kDeg;
    b.reference_source = "period_doubling_slope_1 (issue 14: within 1e-3 rad)";
    b.tolerance = 1e-3 / kDeg;
    b.note = "where steady walking starts to alternate, by bisection on walking";
    m.add("wall_time_brute_force_s", seconds_since(t0), "s");
  }
  progress.advance();

  // The flip curves of the period-one and period-two gaits in (γ, μ) and (γ, β), in parallel.
  t0 = std::chrono::steady_clock::now();
  std::vector<std::pair<int, CompassGaitParameter>> jobs;
  for (std::size_t level = 0; level < std::min<std::size_t>(2, flips.size()); ++level) {
    for (const auto second :
         {CompassGaitParameter::kMassRatio, CompassGaitParameter::kLengthRatio}) {
      jobs.push_back({cascade[level].period, second});
    }
  }
  const auto curves = parallel::parallel_map(jobs.size(), ctx.threads, [&](std::size_t k) {
    const int level = jobs[k].first == 1 ? 0 : 1;
    return flip_curve(p, options, jobs[k].first, jobs[k].second,
                      *first_flip(cascade[static_cast<std::size_t>(level)]));
  });
  io::CsvTable curve_table{{"period", "second", "slope_deg", "ratio", "stance_angle"}, {}};
  for (const auto& c : curves) {
    const bool mu = c.second == CompassGaitParameter::kMassRatio;
    const std::string name =
        "flip_" + std::to_string(c.period) + (mu ? "_mass_ratio" : "_length_ratio");
    for (const auto& pt : c.points) {
      curve_table.add_row({static_cast<double>(c.period), mu ? 1.0 : 2.0, pt.parameters[0] / kDeg,
                           pt.parameters[1], pt.x[0]});
    }
    if (c.points.empty()) continue;
    m.add(name + "_low", c.points.front().parameters[1]).note = c.stop_reasons;
    m.add(name + "_low_slope", c.points.front().parameters[0] / kDeg, "deg");
    m.add(name + "_high", c.points.back().parameters[1]);
    m.add(name + "_high_slope", c.points.back().parameters[0] / kDeg, "deg");
    m.add(name + "_at_model_slope", flip_at_model_slope(p, options, c)).note =
        "where this gait flips at [model] slope_deg, located in the one parameter (NaN: the "
        "curve does not reach that slope)";
  }
  ctx.writer->write_csv("flip_curves.csv", curve_table);
  m.add("wall_time_flip_curves_s", seconds_since(t0), "s").note =
      "the flip curves, by continuation of the flip condition in two parameters";
  progress.advance();

  // The largest Lyapunov exponent against slope, over the cascade and the chaos beyond it.
  t0 = std::chrono::steady_clock::now();
  const auto rows = lyapunov_sweep(p, family, cascade.front().branch, ctx.threads);
  io::CsvTable lyapunov{{"slope_deg", "lambda1", "lambda2", "lambda3", "lambda1_per_s",
                         "mean_period", "complete", "ln_period_one_radius"},
                        {}};
  double largest = -std::numeric_limits<double>::infinity(), largest_slope = kNaN;
  double first_positive = kNaN, period_one_error = 0;
  int falls = 0;
  for (const auto& r : rows) {
    const auto& e = r.result.exponents;
    lyapunov.add_row({r.slope / kDeg, e[0], e[1], e[2], r.result.per_time()[0],
                      r.result.mean_period, r.result.complete ? 1.0 : 0.0, r.ln_radius});
    if (!r.result.complete) {
      ++falls;
      continue;
    }
    if (e[0] > largest) {
      largest = e[0];
      largest_slope = r.slope;
    }
    if (std::isnan(first_positive) && e[0] > 0.01) first_positive = r.slope;
    if (!flips.empty() && r.slope < flips.front() - 0.02 * kDeg && !std::isnan(r.ln_radius)) {
      period_one_error = std::max(period_one_error, std::abs(e[0] - r.ln_radius));
    }
  }
  ctx.writer->write_csv("lyapunov.csv", lyapunov);
  m.add("lyapunov_largest", largest).note =
      "the largest λ1 [1/step] of the sweep (Benettin's QR method on the exact step Jacobians)";
  m.add("lyapunov_largest_slope", largest_slope / kDeg, "deg");
  m.add("lyapunov_first_positive_slope", first_positive / kDeg, "deg").note =
      "the first slope of the sweep with λ1 > 0.01 per step (chaotic walking)";
  m.add("lyapunov_falls", falls).note = "slopes of the sweep where the walker fell";
  auto& e1 = m.add("lyapunov_period_one_error", period_one_error);
  e1.note =
      "max |λ1 − ln max|multiplier|| below the first flip (less 0.02°), where the orbit is "
      "the stable gait; O(1/steps) where the largest multipliers are a complex pair";
  e1.reference = 0;
  e1.reference_source = "λ1 = ln of the spectral radius of DP at a stable fixed point";
  e1.tolerance = 2e-3;
  m.add("wall_time_lyapunov_s", seconds_since(t0), "s").note =
      std::to_string(p.lyapunov_points) + " slopes × " +
      std::to_string(p.lyapunov_transient + p.lyapunov_steps) + " variational steps";
  progress.advance();

  // The 3-D basin of the period-one gait in (θst, θ̇st, θ̇sw), a few slopes.
  analysis::CompassGaitBasinOptions basin_options;
  basin_options.lower = Coords(p.basin_stance_min, p.basin_stance_rate_min, p.basin_swing_rate_min);
  basin_options.upper = Coords(p.basin_stance_max, p.basin_stance_rate_max, p.basin_swing_rate_max);
  basin_options.points = p.basin_points;
  basin_options.max_steps = p.basin_max_steps;
  basin_options.tolerance = p.basin_tolerance;
  io::CsvTable basin_table{{"slope_deg", "stance_angle", "stance_rate", "swing_rate", "label"}, {}};
  for (std::size_t k = 0; k < p.basin_slopes_deg.size(); ++k) {
    const auto tb = std::chrono::steady_clock::now();
    const double slope = p.basin_slopes_deg[k] * kDeg;
    const auto b = analysis::compass_gait_basin(
        analysis::with_parameter(p.model, CompassGaitParameter::kSlope, slope),
        nearest_on_branch(cascade.front().branch, slope), basin_options,
        analysis::compass_gait_family_options(p.basin_integrator), ctx.threads,
        parallel::MpiWorld{});
    const double basin_seconds = seconds_since(tb);
    const std::string i = std::to_string(k + 1);
    m.add("basin_slope_" + i, p.basin_slopes_deg[k], "deg");
    if (!b.found) continue;
    for (std::size_t j = 0; j < b.labels.size(); ++j) {
      const auto v = b.grid.point(j);
      basin_table.add_row(
          {p.basin_slopes_deg[k], v[0], v[1], v[2], static_cast<double>(b.labels[j])});
    }
    if (k == p.basin_slopes_deg.size() / 2) {  // the slope the figure draws
      char title[400];
      std::snprintf(title, sizeof title,
                    "3-D basin of the compass gait at %g° (x: θst %g…%g rad, y: θ̇st %g…%g rad/s, "
                    "z: θ̇sw %g…%g rad/s)",
                    p.basin_slopes_deg[k], p.basin_stance_min, p.basin_stance_max,
                    p.basin_stance_rate_min, p.basin_stance_rate_max, p.basin_swing_rate_min,
                    p.basin_swing_rate_max);
      ctx.writer->write_text("animation.json",
                             basin_animation(b.grid, b.labels, 0, title).to_json().dump() + "\n");
    }
    const double fraction = b.fraction();
    m.add("basin_fraction_" + i, fraction).note =
        "fraction of the grid's points that walk onto the period-one gait";
    m.add("basin_volume_" + i, b.volume(), "rad³/s²").note =
        "the fraction times the grid's box, in (θst, θ̇st, θ̇sw) section units";
    m.add("basin_steps_per_point_" + i,
          static_cast<double>(b.steps) / static_cast<double>(b.labels.size()));
    m.add("basin_fallen_step_share_" + i,
          static_cast<double>(b.steps_fallen) / static_cast<double>(b.steps))
        .note =
        "share of the steps walked by points that fell (the rest converged or stayed "
        "undecided; basin_undecided_step_share_ gives the latter)";
    m.add("basin_undecided_step_share_" + i,
          static_cast<double>(b.steps_undecided) / static_cast<double>(b.steps));
    m.add("wall_time_basin_" + i + "_s", basin_seconds, "s");
    m.add("wall_time_basin_us_per_step_" + i,
          1e6 * basin_seconds * ctx.threads / static_cast<double>(b.steps), "us")
        .note = "thread-seconds per step walked";
    m.add("wall_time_basin_128_cubed_estimate_" + i + "_s",
          basin_seconds * std::pow(128.0, 3) / static_cast<double>(b.labels.size()), "s")
        .note = "this slope's wall time scaled to a 128³ grid at the same thread count";
  }
  ctx.writer->write_csv("basin.csv", basin_table);
  progress.advance();

  // Garcia et al. 1998's simplest walking model: the small-slope scaling and the flip.
  t0 = std::chrono::steady_clock::now();
  const auto sw =
      analysis::simplest_walker_scaling(p.simplest_min, p.simplest_max, p.simplest_points);
  const auto lead = analysis::simplest_walker_leading_order();
  io::CsvTable sw_table{{"slope", "stance_angle", "stance_rate", "step_period"}, {}};
  for (const auto& g : sw.gaits) {
    sw_table.add_row({g.slope, g.stance, g.stance_rate, g.step_period});
  }
  ctx.writer->write_csv("simplest_walker.csv", sw_table);
  const std::string garcia =
      "Garcia, Chatterjee, Ruina & Coleman 1998, \"The simplest walking model: stability, "
      "complexity, and scaling\", J. Biomech. Eng. 120";
  auto& ex = m.add("simplest_walker_exponent", sw.exponent);
  ex.note = "least-squares slope of ln θ* on ln γ over [simplest_walker] min_slope..max_slope";
  ex.reference = 1.0 / 3;
  ex.reference_source = garcia + ": stance angle ∝ γ^(1/3)";
  ex.tolerance = 0.01;
  auto& co = m.add("simplest_walker_constant", sw.constant);
  co.note = "θ*/γ^(1/3) at min_slope";
  co.reference = lead.constant;
  co.reference_source = "the leading order of " + garcia +
                        "'s equations: tanh(u)^(2/3) with tan u = −3 tanh u (the issue quotes "
                        "0.943, not confirmed here)";
  co.tolerance = 2e-3;
  auto& tp = m.add("simplest_walker_step_period", sw.step_period, "scaled time");
  tp.note = "the step period at min_slope, in units of sqrt(l/g)";
  tp.reference = lead.step_period;
  tp.reference_source = "the leading order, 2u (tan u = −3 tanh u); " + garcia + ": 3.812";
  tp.tolerance = 5e-3;  // the correction at γ = 1e-4 is 3.4e-3 (3.8122 at 1e-6)
  auto& fl = m.add("simplest_walker_flip_slope", sw.flip_slope, "rad");
  fl.note = "where the period-one gait's multiplier reaches −1, located by bifurcation.h";
  fl.reference = 0.015;
  fl.reference_source = garcia + ": stable for 0 < γ < 0.015 rad, then period doubling";
  fl.tolerance = 5e-4;
  m.add("simplest_walker_flip_multiplier_error", sw.flip_multiplier_error);
  m.add("wall_time_simplest_walker_s", seconds_since(t0), "s");
  progress.advance();
}

}  // namespace gaitlab::experiments
