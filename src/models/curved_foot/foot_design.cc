#include "gaitlab/models/curved_foot/foot_design.h"

#include <cmath>
#include <limits>
#include <vector>

#include "gaitlab/sim/simulate.h"
#include "gaitlab/util/short_number.h"

namespace gaitlab::experiments {
namespace {

sim::SimulationOptions options_for(double t_final, double tolerance) {
  sim::SimulationOptions o;
  o.t_final = t_final;
  o.integrator.rtol = o.integrator.atol = tolerance;
  o.events.time_tolerance = tolerance;
  return o;
}

}  // namespace

InfeasibleTarget::InfeasibleTarget(std::string target, double requested, double nearest,
                                   std::string unit, const std::string& why)
    : std::runtime_error("target " + target + " = " + short_number(requested) + " " + unit +
                         " cannot be met: " + why + "; the nearest feasible value is " +
                         short_number(nearest) + " " + unit),
      target_(std::move(target)),
      requested_(requested),
      nearest_(nearest) {}

models::FrontalPlane frontal_model(const WalkerProperties& w, double rf) {
  models::FrontalPlane::Params p;
  p.mass = w.total_mass();
  p.inertia = w.roll_inertia;
  p.com_below_center = rf - w.com_height();
  p.foot_radius = rf;
  p.inner_edge_angle = w.inner_edge_angle;
  p.gravity = w.gravity;
  return models::FrontalPlane(p);
}

models::CurvedFoot sagittal_model(const WalkerProperties& w, double rs, double slope,
                                  double step_period) {
  models::CurvedFoot::Params p;
  p.leg_mass = w.leg_mass;
  p.leg_inertia = w.leg_inertia;
  p.hip_mass = w.hip_mass;
  p.leg_length = w.leg_length;
  p.com_below_hip = w.com_below_hip;
  p.foot_radius = rs;
  p.slope = slope;
  p.gravity = w.gravity;
  p.step_period = step_period;
  return models::CurvedFoot(p);
}

double rocking_period(const models::FrontalPlane& model, double amplitude, double tolerance) {
  if (!(amplitude > 0) || !(amplitude < M_PI / 2)) {
    throw std::invalid_argument("rocking_period: amplitude = " + short_number(amplitude) +
                                " is out of range; allowed (0, pi/2) rad");
  }
  using State = models::FrontalPlane::State;
  const auto run = sim::simulate(model, State(amplitude, 0.0), 0.0, options_for(1e3, tolerance),
                                 sim::GuardStop{models::FrontalPlane::kImpactGuard, 1});
  if (run.status != sim::Status::kStopConditionMet) {
    throw std::runtime_error("rocking_period: the rocking did not reach the vertical: " +
                             std::string(sim::to_string(run.status)));
  }
  return 4 * run.t;
}

SagittalGait find_sagittal_gait(const models::CurvedFoot& model, int settle_steps,
                                double tolerance) {
  SagittalGait g;
  const CurvedFootStepSection section;
  const auto opts = options_for(20 * model.p.step_period, tolerance);
  const analysis::ReturnMap map(model, section, opts);
  const auto settled = analysis::iterate(map, CurvedFootStepSection::Coords::Zero(), settle_steps);
  if (static_cast<int>(settled.size()) <= settle_steps) {
    g.message = "the walker fell after " + std::to_string(settled.size() - 1) + " steps";
    return g;
  }
  g.fixed_point = analysis::find_fixed_point(map, settled.back(), {.tolerance = 10 * tolerance});
  if (!g.fixed_point.converged) {
    g.message = "no fixed point of the step map: " + g.fixed_point.message;
    return g;
  }
  const auto step = sim::simulate(model, section.lift(g.fixed_point.x), 0.0, opts,
                                  sim::GuardStop{models::CurvedFoot::kStepGuard, 1});
  if (step.status != sim::Status::kStopConditionMet) {
    g.message = "the fixed point does not step: " + std::string(sim::to_string(step.status));
    return g;
  }
  g.step_length = step.x.contact_x();
  g.speed = g.step_length / model.p.step_period;
  g.found = g.step_length > 0;
  if (!g.found) g.message = "the walker steps backwards";
  return g;
}

FootDesign design_feet(const WalkerProperties& walker, const DesignTargets& targets,
                       const DesignBounds& bounds) {
  auto require = [](bool ok, const char* name, double v, const char* range) {
    if (!ok || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("design_feet: ") + name + " = " + short_number(v) +
                                  " is out of range; allowed " + range);
    }
  };
  require(targets.step_frequency > 0, "step_frequency", targets.step_frequency, "(0, inf) Hz");
  require(targets.step_length > 0, "step_length", targets.step_length, "(0, inf) m");
  require(targets.roll_amplitude > walker.inner_edge_angle && targets.roll_amplitude < 1,
          "roll_amplitude", targets.roll_amplitude, "(inner_edge_angle, 1) rad");
  const double h = walker.com_height();
  require(h > 0, "COM height", h, "(0, inf) m");

  // Rf: the frequency rises with Rf (a stiffer rocking). Bracket it between a radius just
  // above the COM and the largest the inner edges allow (Rf cos φ > Rf − h) or bounds.rf_max.
  const double cos_phi = std::cos(walker.inner_edge_angle);
  const double rf_edge_limit = cos_phi < 1 ? h / (1 - cos_phi) : bounds.rf_max;
  const double rf_lo = h * (1 + 1e-3);
  const double rf_hi = std::min(bounds.rf_max, 0.999 * rf_edge_limit);
  auto frequency = [&](double rf) {
    return 1 / rocking_period(frontal_model(walker, rf), targets.roll_amplitude);
  };
  const double f_lo = frequency(rf_lo), f_hi = frequency(rf_hi);
  if (targets.step_frequency < f_lo || targets.step_frequency > f_hi) {
    const bool low = targets.step_frequency < f_lo;
    throw InfeasibleTarget(
        "step_frequency", targets.step_frequency, low ? f_lo : f_hi, "Hz",
        low ? "the frontal radius Rf cannot go below the COM height " + short_number(h) + " m"
            : "Rf is limited to " + short_number(rf_hi) + " m");
  }
  double lo = rf_lo, hi = rf_hi;
  for (int i = 0; i < 60 && hi - lo > 1e-9 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (frequency(mid) < targets.step_frequency ? lo : hi) = mid;
  }
  FootDesign d;
  d.rf = 0.5 * (lo + hi);
  d.rocking_frequency = frequency(d.rf);
  d.step_period = 0.5 / d.rocking_frequency;

  // Rs: scan the step length over Rs, then bisect on a bracket of the target.
  auto gait = [&](double rs) {
    return find_sagittal_gait(sagittal_model(walker, rs, targets.slope, d.step_period));
  };
  const double rs_min = bounds.rs_min_fraction * walker.leg_length;
  const double rs_max = bounds.rs_max_fraction * walker.leg_length;
  std::vector<double> rs(static_cast<std::size_t>(bounds.rs_scan_points));
  std::vector<double> len(rs.size(), std::numeric_limits<double>::quiet_NaN());
  double nearest = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < rs.size(); ++i) {
    rs[i] = rs_min + (rs_max - rs_min) * static_cast<double>(i) / (rs.size() - 1);
    const SagittalGait g = gait(rs[i]);
    if (!g.found) continue;
    len[i] = g.step_length;
    if (std::isnan(nearest) ||
        std::abs(len[i] - targets.step_length) < std::abs(nearest - targets.step_length)) {
      nearest = len[i];
    }
  }
  for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
    if (std::isnan(len[i]) || std::isnan(len[i + 1])) continue;
    const double f0 = len[i] - targets.step_length, f1 = len[i + 1] - targets.step_length;
    if (f0 * f1 > 0) continue;
    double a = rs[i], b = rs[i + 1], fa = f0;
    for (int k = 0; k < 40 && b - a > 1e-7; ++k) {
      const double mid = 0.5 * (a + b);
      const SagittalGait g = gait(mid);
      if (!g.found) break;
      const double fm = g.step_length - targets.step_length;
      if ((fm < 0) == (fa < 0)) {
        a = mid;
        fa = fm;
      } else {
        b = mid;
      }
    }
    d.rs = 0.5 * (a + b);
    d.gait = gait(d.rs);
    if (d.gait.found) return d;
  }
  if (std::isnan(nearest)) {
    throw InfeasibleTarget("step_length", targets.step_length, 0.0, "m",
                           "the walker finds no gait for any Rs in [" + short_number(rs_min) +
                               ", " + short_number(rs_max) +
                               "] m at this step frequency and slope");
  }
  throw InfeasibleTarget("step_length", targets.step_length, nearest, "m",
                         "no Rs in [" + short_number(rs_min) + ", " + short_number(rs_max) +
                             "] m gives it at step frequency " + short_number(d.rocking_frequency) +
                             " Hz and slope " + short_number(targets.slope) + " rad");
}

}  // namespace gaitlab::experiments
