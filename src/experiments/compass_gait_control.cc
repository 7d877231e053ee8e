#include "gaitlab/experiments/compass_gait_control.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/io/progress.h"
#include "gaitlab/models/compass_gait/actuated_map.h"
#include "gaitlab/models/compass_gait/config.h"
#include "gaitlab/models/compass_gait/families.h"
#include "gaitlab/models/compass_gait/step_lqr.h"
#include "gaitlab/models/compass_gait/step_value_iteration.h"
#include "gaitlab/models/compass_gait/swing_controller.h"
#include "gaitlab/parallel/mpi.h"

namespace gaitlab::experiments {
namespace {

using models::CompassGait;
using models::OscillatorSwingController;
using Coords = Eigen::Vector4d;
constexpr double kDeg = std::numbers::pi / 180;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The controllers compared, in the order of the table (the CSVs' `controller` code).
enum Kind { kPassive, kSynchronized, kSynchronizedAnkle, kClock, kClockLqr, kClockVi, kKinds };
constexpr std::array<const char*, kKinds> kNames{"passive", "sync",      "sync_ankle",
                                                 "clock",   "clock_lqr", "clock_vi"};

/// The typed parameters of compass-gait-control (experiments/compass-gait-control.toml).
struct ControlParams {
  CompassGait::Params model;
  models::CompassGaitActuators actuators;
  OscillatorSwingController::Params oscillator;  // slope, energy and reset set per use
  double energy_gain = 20;                       // [N·m/J], of the ankle variant
  double energy_target = 152;                    // [J]
  Eigen::Vector3d lqr_weights{1, 1, 1};
  double lqr_r = 1;
  double lqr_limit = 0.05;  // [rad]
  models::StepValueIterationOptions vi;
  double tolerance = 1e-8;
  std::vector<double> table_slopes_deg{-2, 0, 3};
  double sweep_min_deg = -4, sweep_max_deg = 8, sweep_step_deg = 0.25;
  analysis::ActuatedBasinOptions basin;
  analysis::RoughGroundOptions rough;
  analysis::PushOptions push;
};

ControlParams read_params(io::Config& c, std::uint64_t seed) {
  ControlParams p;
  p.model = models::read_compass_gait(c);
  io::Config& a = c.table("actuators");
  p.actuators.hip_max = a.number("hip_max", p.actuators.hip_max, {0, 1e4, false, true});
  p.actuators.ankle_max = a.number("ankle_max", p.actuators.ankle_max, io::Range::closed(0, 1e4));
  io::Config& o = c.table("oscillator");
  auto& q = p.oscillator;
  q.step_angle = o.number("step_angle", q.step_angle, io::Range::open(0, 0.6));
  q.frequency = o.number("frequency", q.frequency, {0, 10, false, true});
  q.coupling = o.number("coupling", q.coupling, {0, 100, false, true});
  q.lead = o.number("lead", q.lead, io::Range::open(-1, 1));
  q.kp = o.number("kp", q.kp, {0, 1e6, false, true});
  q.kd = o.number("kd", q.kd, {0, 1e3, false, true});
  io::Config& e = c.table("energy");
  p.energy_gain = e.number("gain", p.energy_gain, {0, 100, false, true});
  p.energy_target = e.number("target", p.energy_target, io::Range::closed(0, 1e5));
  q.ankle_limit = p.actuators.ankle_max;
  io::Config& l = c.table("lqr");
  const auto w = l.numbers("weights", {1, 1, 1}, io::Range::closed(0, 1e6), 3, 3);
  p.lqr_weights = Eigen::Vector3d(w[0], w[1], w[2]);
  p.lqr_r = l.number("r", p.lqr_r, {0, 1e6, false, true});
  p.lqr_limit = l.number("limit", p.lqr_limit, {0, 0.3, false, true});
  io::Config& v = c.table("value_iteration");
  const auto hw = v.numbers("half_width", {0.04, 0.2, 0.4}, {0, 10, false, true}, 3, 3);
  p.vi.half_width = Eigen::Vector3d(hw[0], hw[1], hw[2]);
  p.vi.points = static_cast<int>(v.integer("points", 11, 2, 101));
  p.vi.actions = v.numbers("actions", {-0.03, -0.02, -0.01, 0, 0.01, 0.02, 0.03},
                           io::Range::closed(-0.3, 0.3), 1, 64);
  p.vi.action_weight = v.number("action_weight", p.vi.action_weight, io::Range::at_least(0));
  p.vi.fall_cost = v.number("fall_cost", p.vi.fall_cost, {0, 1e9, false, true});
  p.vi.discount = v.number("discount", p.vi.discount, io::Range::open(0, 1));
  io::Config& i = c.table("integrator");
  p.tolerance = i.number("tolerance", p.tolerance, io::Range::closed(1e-12, 1e-5));
  io::Config& t = c.table("table");
  p.table_slopes_deg =
      t.numbers("slopes_deg", p.table_slopes_deg, io::Range::closed(-10, 10), 1, 16);
  io::Config& s = c.table("sweep");
  p.sweep_min_deg = s.number("min_deg", p.sweep_min_deg, io::Range::closed(-20, 20));
  p.sweep_max_deg = s.number("max_deg", p.sweep_max_deg, io::Range::closed(-20, 20));
  p.sweep_step_deg = s.number("step_deg", p.sweep_step_deg, {0, 5, false, true});
  s.require(p.sweep_min_deg <= 0 && 0 <= p.sweep_max_deg,
            "min_deg <= 0 <= max_deg (the sweep "
            "starts on level ground)",
            {"min_deg", "max_deg"});
  io::Config& b = c.table("basin");
  p.basin.points = static_cast<int>(b.integer("points", p.basin.points, 2, 256));
  p.basin.max_steps = static_cast<int>(b.integer("max_steps", p.basin.max_steps, 1, 100000));
  p.basin.tolerance = b.number("tolerance", p.basin.tolerance, io::Range::open(0, 1));
  io::Config& r = c.table("rough_ground");
  p.rough.sigma = r.number("sigma_deg", 0.5, io::Range::closed(0, 10)) * kDeg;
  p.rough.steps = static_cast<int>(r.integer("steps", p.rough.steps, 1, 100000));
  p.rough.trials = static_cast<int>(r.integer("trials", p.rough.trials, 1, 100000));
  p.rough.seed = seed;
  io::Config& u = c.table("push");
  p.push.max_impulse = u.number("max_impulse", p.push.max_impulse, {0, 1e3, false, true});
  p.push.resolution = u.number("resolution", p.push.resolution, {0, 10, false, true});
  p.push.max_steps = p.basin.max_steps;
  return p;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

sim::SimulationOptions integrator(double tolerance) {
  sim::SimulationOptions o;
  o.t_final = 5;  // one step takes < 2 s
  o.integrator.rtol = o.integrator.atol = tolerance;
  o.events.time_tolerance = tolerance;
  return o;
}

CompassGait robot_at(const ControlParams& p, double slope) {
  CompassGait::Params r = p.model;
  r.slope = slope;
  return CompassGait(r);
}

/// The controller of kind k (not passive) at `slope`, with the per-step policy `policy`.
OscillatorSwingController controller_at(const ControlParams& p, Kind k, double slope,
                                        models::StepPolicy policy = {}) {
  OscillatorSwingController::Params q = p.oscillator;
  q.slope = slope;
  if (k == kSynchronizedAnkle) {
    q.energy_gain = p.energy_gain;
    q.energy_target = p.energy_target;
  }
  if (k == kClock || k == kClockLqr || k == kClockVi) {
    q.coupling = 0;
    q.phase_reset = models::PhaseReset::kRestart;
  }
  return OscillatorSwingController(robot_at(p, slope), q, std::move(policy));
}

/// Newton from `seed`, and if that fails from where 200 steps walked from it end.
template <class Map>
analysis::FixedPoint<4> gait_near(const Map& map, const Coords& seed) {
  auto fp = analysis::find_fixed_point(map, seed, {.tolerance = 1e-9});
  if (fp.converged) return fp;
  Coords c = seed;
  for (int n = 0; n < 200; ++n) {
    const auto r = map(c);
    if (!r.returned) return fp;
    c = r.next;
  }
  return analysis::find_fixed_point(map, c, {.tolerance = 1e-9});
}

/// One row of the table: a controller's gait at one slope and its figures of merit.
struct Row {
  bool found = false;   // a period-one gait (Newton)
  bool stable = false;  // its multipliers inside the unit circle
  bool walks = false;   // 100 steps without a fall from the gait nudged (θ̇st + 0.01 rad/s)
  double radius = kNaN, basin_fraction = kNaN, basin_volume = kNaN, no_fall = kNaN;
  double cot = kNaN, rough = kNaN, push_forward = kNaN, push_backward = kNaN;
  double contraction = kNaN, contraction_analytic = kNaN, energy_error = kNaN;
  double step_length = kNaN, step_period = kNaN, net_work = kNaN;
  Coords gait = Coords::Zero();
};

/// The figures of merit of the controller behind `map` at its gait near `seed`. A controller
/// whose gait is unstable but which keeps walking (value iteration's discrete actions leave the
/// gait itself open loop) is measured too. `oscillator`: check the contraction.
template <class C>
Row evaluate(const analysis::ActuatedCompassGaitMap<C>& map, const Coords& seed,
             const ControlParams& p, int threads, bool oscillator) {
  Row row;
  const auto fp = gait_near(map, seed);
  if (!fp.converged) return row;
  row.found = true;
  row.stable = fp.stable();
  row.gait = fp.x;
  row.radius = fp.spectral_radius();
  row.step_period = fp.period;
  Coords c = fp.x + Coords(0, 0.01, 0, 0);
  int walked = 0;
  for (; walked < 100; ++walked) {
    const auto r = map(c);
    if (!r.returned) break;
    c = r.next;
  }
  row.walks = walked == 100;
  if (!row.walks) return row;
  const auto basin = analysis::actuated_basin(map, fp.x, p.basin, threads, parallel::MpiWorld{});
  row.basin_fraction = basin.fraction;
  row.basin_volume = basin.volume;
  row.no_fall = 1 - basin.result.fraction(analysis::kDidNotReturn);
  const auto w = analysis::step_work(map, fp.x);
  row.cot = w.cost_of_transport;
  row.net_work = w.net_work;
  row.step_length = w.distance;
  row.rough = analysis::rough_ground_survival(map, fp.x, p.rough, threads, parallel::MpiWorld{});
  row.push_forward = analysis::largest_push(map, fp.x, 1, p.push);
  row.push_backward = analysis::largest_push(map, fp.x, -1, p.push);
  // Energy balance over the step: the integrated actuator work plus gravity's work equals the
  // energy lost at heel strike (the gait is periodic, so the energy about the stance foot is).
  sim::SimulationOptions o = map.options();
  o.record_events = true;
  const auto& m = map.model();
  const auto run = sim::simulate(m, map.section().lift(fp.x), 0.0, o,
                                 sim::GuardStop{CompassGait::kHeelStrike, 1});
  if (run.status == sim::Status::kStopConditionMet && !run.events.empty()) {
    const auto& ev = run.events.back();
    const double loss = m.energy(ev.before) - m.energy(ev.after);
    const double weight = (p.model.hip_mass + 2 * p.model.leg_mass) * p.model.gravity;
    const double gravity_work = weight * ev.after.foot() * std::sin(m.robot.p.slope);
    row.energy_error = std::abs(ev.before.work() + gravity_work - loss) / loss;
  }
  if constexpr (std::is_same_v<C, OscillatorSwingController>) {
    if (!oscillator) return row;
    const auto traj = map.trajectory(fp.x, 2e-3);
    const auto check = models::swing_contraction_rate(m, traj.trajectory.x);
    row.contraction = check.rate;
    row.contraction_analytic = check.analytic_rate;
  }
  return row;
}

/// The slope sweep of one controller: the gait continued from level ground (or, passive, from
/// fig4-6's at 3°) up and down the slope grid; `map_at(slope)` gives the map at a slope.
struct SweepPoint {
  double slope_deg;
  bool found;
  double radius;
  Coords gait;
};
template <class MapAt>
std::vector<SweepPoint> sweep(const std::vector<double>& slopes, std::size_t start,
                              const Coords& seed, const MapAt& map_at) {
  std::vector<SweepPoint> out(slopes.size(), SweepPoint{0, false, kNaN, Coords::Constant(kNaN)});
  const auto walk = [&](std::size_t k, const Coords& from) {
    const auto map = map_at(slopes[k] * kDeg);
    const auto fp = gait_near(map, from);
    out[k] = {slopes[k], fp.converged, fp.converged ? fp.spectral_radius() : kNaN, fp.x};
    return fp.converged ? std::optional<Coords>(fp.x) : std::nullopt;
  };
  const auto shifted = [&](const Coords& g, double from_deg, double to_deg) {
    Coords c = g;  // the same angle from the slope normal
    c[0] += (to_deg - from_deg) * kDeg;
    return c;
  };
  std::optional<Coords> at_start = walk(start, seed);
  for (int dir : {1, -1}) {
    std::optional<Coords> g = at_start;
    for (std::size_t k = start + dir; g && k < slopes.size(); k += dir) {
      g = walk(k, shifted(*g, slopes[k - dir], slopes[k]));
    }
  }
  return out;
}

std::string slope_tag(double deg) {
  if (deg == 0) return "level";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%g", deg < 0 ? "up" : "down", std::abs(deg));
  return buf;
}

}  // namespace

void run_compass_gait_control(io::Config& config, RunContext& ctx) {
  const ControlParams p = read_params(config, ctx.seed);
  ctx.parameters_read();
  io::Metrics& m = *ctx.metrics;
  const sim::SimulationOptions options = integrator(p.tolerance);
  const models::CompassGaitActuators& act = p.actuators;
  const Eigen::Matrix3d q = p.lqr_weights.asDiagonal();

  const auto sync_map = [&](Kind k, double slope, models::StepPolicy policy = {}) {
    return analysis::actuated_map(
        models::ActuatedCompassGait(robot_at(p, slope), controller_at(p, k, slope, policy), act),
        options);
  };
  const auto passive_map = [&](double slope) {
    return analysis::actuated_map(
        models::ActuatedCompassGait(robot_at(p, slope), models::ZeroTorque{}, act), options);
  };
  const auto lqr_at = [&](double slope, const Eigen::Vector3d& seed) {
    const auto q0 = controller_at(p, kClock, slope).params();
    return models::design_step_lqr(robot_at(p, slope), q0, act, options, seed, q, p.lqr_r);
  };
  // Level-ground seeds: the synchronized gait's post-impact state near α below the vertical.
  const double a0 = p.oscillator.step_angle;
  const Coords level_seed(-0.8 * a0, 0.7, 0.45, 0.2);

  // 1. The slope sweep of each controller but value iteration (one design per slope).
  io::Progress progress("compass-gait-control", 2 + p.table_slopes_deg.size());
  auto t0 = std::chrono::steady_clock::now();
  std::vector<double> slopes;
  const int n =
      static_cast<int>(std::floor((p.sweep_max_deg - p.sweep_min_deg) / p.sweep_step_deg + 1e-9));
  for (int k = 0; k <= n; ++k) slopes.push_back(p.sweep_min_deg + k * p.sweep_step_deg);
  const std::size_t level =
      static_cast<std::size_t>(std::lround(-p.sweep_min_deg / p.sweep_step_deg));
  io::CsvTable sweep_table{{"controller", "slope_deg", "found", "stable", "spectral_radius"}, {}};
  std::array<std::vector<SweepPoint>, kKinds> sweeps;
  for (Kind k : {kSynchronized, kSynchronizedAnkle, kClock}) {
    sweeps[k] = sweep(slopes, level, level_seed, [&](double s) { return sync_map(k, s); });
  }
  // Passive: from fig4-6's gait at 3° (the slope closest to it on the grid), downhill only.
  {
    std::vector<double> downhill;
    for (double s : slopes) {
      if (s >= 0) downhill.push_back(s);
    }
    std::size_t k3 = 0;
    for (std::size_t k = 0; k < downhill.size(); ++k) {
      if (std::abs(downhill[k] - 3) < std::abs(downhill[k3] - 3)) k3 = k;
    }
    const Eigen::Vector3d g3 =
        analysis::compass_gait_gait_at_3deg(analysis::CompassGaitPeriodOneGait::kLongPeriod);
    const Coords seed(g3[0] + (downhill[k3] - 3) * kDeg, g3[1], g3[2], 0);
    const auto down = sweep(downhill, k3, seed, passive_map);
    for (double s : slopes) {
      if (s < 0) sweeps[kPassive].push_back({s, false, kNaN, Coords::Constant(kNaN)});
    }
    sweeps[kPassive].insert(sweeps[kPassive].end(), down.begin(), down.end());
  }
  // LQR: designed at each slope where the clock's gait exists; stable when A − BK is (the
  // closed loop's Jacobian at the gait, by central differences of the nonlinear map).
  sweeps[kClockLqr] = sweeps[kClock];
  for (auto& pt : sweeps[kClockLqr]) {
    if (!pt.found) continue;
    const auto d = lqr_at(pt.slope_deg * kDeg, pt.gait.head<3>());
    pt.found = d.found;
    pt.radius = kNaN;
    if (!d.found) continue;
    const auto map =
        sync_map(kClockLqr, pt.slope_deg * kDeg, models::step_lqr_policy(d, p.lqr_limit));
    const auto j = analysis::jacobian(map, Coords(d.gait[0], d.gait[1], d.gait[2], 0));
    if (j) pt.radius = analysis::sorted_eigenvalues(*j).cwiseAbs().maxCoeff();
  }
  for (Kind k : {kPassive, kSynchronized, kSynchronizedAnkle, kClock, kClockLqr}) {
    double lo = kNaN, hi = kNaN;
    int stable = 0;
    for (const auto& pt : sweeps[k]) {
      const bool ok = pt.found && pt.radius < 1;
      sweep_table.add_row(
          {static_cast<double>(k), pt.slope_deg, pt.found ? 1.0 : 0.0, ok ? 1.0 : 0.0, pt.radius});
      if (!ok) continue;
      ++stable;
      lo = std::isnan(lo) ? pt.slope_deg : std::min(lo, pt.slope_deg);
      hi = std::isnan(hi) ? pt.slope_deg : std::max(hi, pt.slope_deg);
    }
    const std::string name = kNames[k];
    m.add(name + "_stable_slope_min_deg", lo, "deg").note =
        "the lowest slope of the sweep with a stable gait (< 0: uphill); NaN: none";
    m.add(name + "_stable_slope_max_deg", hi, "deg");
    m.add(name + "_stable_slopes", stable).note = "sweep slopes with a stable gait";
  }
  ctx.writer->write_csv("slope_sweep.csv", sweep_table);
  m.add("wall_time_sweep_s", seconds_since(t0), "s");
  progress.advance();

  // 2. The table: every controller at each table slope.
  io::CsvTable table{
      {"controller", "slope_deg", "found", "stable", "walks", "spectral_radius", "basin_fraction",
       "basin_volume", "no_fall_fraction", "cost_of_transport", "rough_survival", "push_forward",
       "push_backward", "contraction_rate", "contraction_rate_analytic", "energy_balance_error",
       "step_length", "step_period", "net_work"},
      {}};
  double worst_energy = 0;
  std::optional<double> passive_basin_3, sync_ankle_basin_3;
  const auto sweep_gait = [&](Kind k, double deg) -> std::optional<Coords> {
    for (const auto& pt : sweeps[k]) {
      if (std::abs(pt.slope_deg - deg) < 1e-9 && pt.found) return pt.gait;
    }
    return std::nullopt;
  };
  for (double deg : p.table_slopes_deg) {
    t0 = std::chrono::steady_clock::now();
    const double slope = deg * kDeg;
    const std::string tag = slope_tag(deg);
    std::array<Row, kKinds> rows;
    const Coords seed =
        sweep_gait(kSynchronized, deg).value_or(level_seed + Coords(slope, 0, 0, 0));
    if (slope >= 0) {
      const Eigen::Vector3d g3 =
          analysis::compass_gait_gait_at_3deg(analysis::CompassGaitPeriodOneGait::kLongPeriod);
      const Coords ps =
          sweep_gait(kPassive, deg).value_or(Coords(g3[0] + slope - 3 * kDeg, g3[1], g3[2], 0));
      rows[kPassive] = evaluate(passive_map(slope), ps, p, ctx.threads, false);
    }
    rows[kSynchronized] = evaluate(sync_map(kSynchronized, slope), seed, p, ctx.threads, true);
    rows[kSynchronizedAnkle] =
        evaluate(sync_map(kSynchronizedAnkle, slope),
                 sweep_gait(kSynchronizedAnkle, deg).value_or(seed), p, ctx.threads, true);
    const Coords clock_seed =
        sweep_gait(kClock, deg).value_or(Coords(seed[0], seed[1], seed[2], 0));
    rows[kClock] = evaluate(sync_map(kClock, slope), clock_seed, p, ctx.threads, false);
    const auto design = lqr_at(slope, clock_seed.head<3>());
    if (design.found) {
      const Coords g(design.gait[0], design.gait[1], design.gait[2], 0);
      rows[kClockLqr] =
          evaluate(sync_map(kClockLqr, slope, models::step_lqr_policy(design, p.lqr_limit)), g, p,
                   ctx.threads, false);
      models::StepValueIterationOptions vi = p.vi;
      vi.threads = ctx.threads;
      const auto solved = models::solve_step_value_iteration(
          robot_at(p, slope), controller_at(p, kClock, slope).params(), act, options, design.gait,
          vi, parallel::MpiWorld{});
      rows[kClockVi] =
          evaluate(sync_map(kClockVi, slope, solved.policy()), g, p, ctx.threads, false);
      m.add("clock_vi_" + tag + "_sweeps", solved.sweeps).note =
          solved.converged ? "value iteration converged" : "value iteration did not converge";
      m.add("clock_lqr_" + tag + "_open_loop_radius", std::abs(design.open_loop[0]));
      m.add("clock_lqr_" + tag + "_design_radius", std::abs(design.closed_loop[0])).note =
          "spectral radius of A − BK of the linearized step map";
    }
    for (int k = 0; k < kKinds; ++k) {
      const Row& r = rows[k];
      table.add_row({static_cast<double>(k), deg, r.found ? 1.0 : 0.0, r.stable ? 1.0 : 0.0,
                     r.walks ? 1.0 : 0.0, r.radius, r.basin_fraction, r.basin_volume, r.no_fall,
                     r.cot, r.rough, r.push_forward, r.push_backward, r.contraction,
                     r.contraction_analytic, r.energy_error, r.step_length, r.step_period,
                     r.net_work});
      if (k == kPassive && slope < 0) continue;
      const std::string name = std::string(kNames[k]) + "_" + tag;
      m.add(name + "_walks", r.walks ? 1.0 : 0.0).note =
          "walks 100 steps from its gait nudged by 0.01 rad/s";
      m.add(name + "_stable", r.stable ? 1.0 : 0.0).note =
          "its period-one gait's multipliers are inside the unit circle";
      if (!r.walks) continue;
      m.add(name + "_spectral_radius", r.radius);
      m.add(name + "_basin_fraction", r.basin_fraction).note =
          "share of the basin grid's box (section θst, θ̇st, θ̇sw; phase 0) walking onto the gait";
      m.add(name + "_no_fall_fraction", r.no_fall).note =
          "share of the basin grid's box not falling within basin.max_steps";
      m.add(name + "_rough_survival", r.rough).note = "share of rough-ground walks not falling";
      m.add(name + "_push_forward", r.push_forward, "N s");
      m.add(name + "_push_backward", r.push_backward, "N s");
      if (k != kPassive) m.add(name + "_cost_of_transport", r.cot);
      if (!std::isnan(r.contraction)) {
        m.add(name + "_contraction_rate", r.contraction, "1/s").note =
            "min along the gait of the swing-and-oscillator contraction rate (checked "
            "numerically); > 0: contracting";
      }
      if (!std::isnan(r.energy_error)) worst_energy = std::max(worst_energy, r.energy_error);
    }
    if (deg == p.model.slope / kDeg) {
      if (rows[kPassive].walks) passive_basin_3 = rows[kPassive].basin_fraction;
      if (rows[kSynchronizedAnkle].walks) {
        sync_ankle_basin_3 = rows[kSynchronizedAnkle].basin_fraction;
      }
    }
    m.add("wall_time_table_" + tag + "_s", seconds_since(t0), "s");
    progress.advance();
  }
  ctx.writer->write_csv("controllers.csv", table);
  m.add("energy_balance_worst_relative_error", worst_energy).note =
      "|actuator work + gravity's work − impact loss| / impact loss over one step, worst row";
  if (passive_basin_3 && sync_ankle_basin_3 && *passive_basin_3 > 0) {
    auto& ratio =
        m.add("basin_ratio_sync_ankle_to_passive", *sync_ankle_basin_3 / *passive_basin_3);
    ratio.note =
        "basin volume of the synchronized controller with the ankle over the passive "
        "gait's, at model.slope_deg, same grid (issue 14 target: >= 5)";
  }
  progress.advance();
}

}  // namespace gaitlab::experiments
