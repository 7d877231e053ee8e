#include "gaitlab/experiments/toddler_calibrate.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

#include "gaitlab/io/progress.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/models/toddler/passive_gait.h"
#include "gaitlab/optimization/sampled_objective.h"
#include "gaitlab/optimization/search.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/version.h"

namespace gaitlab::experiments {

namespace w3 = models::walker3d;

namespace {

// A fitted parameter: its range and how it sets the robot. The search runs on unbounded
// coordinates z, mapped into the range by p = lo + (hi − lo)(1 + sin z)/2.
struct FreeParameter {
  const char* name;
  const char* unit;
  double lo, hi;
  void (*set)(w3::Params&, double, const w3::Params& base);
  double (*get)(const w3::Params&, const w3::Params& base);
};

// Stage 1's parameters. The mass split keeps the total: the computer takes what the legs give
// up (feet and arms stay, being servos and batteries of known mass). The legs' three principal
// moments scale together, so they stay a rigid body's.
const std::array<FreeParameter, 7> kStage1{{
    {"frontal_radius", "m", 0.20, 0.45,
     [](w3::Params& p, double v, const w3::Params&) { p.frontal_radius = v; },
     [](const w3::Params& p, const w3::Params&) { return p.frontal_radius; }},
    {"sagittal_radius", "m", 0.25, 1.0,
     [](w3::Params& p, double v, const w3::Params&) { p.sagittal_radius = v; },
     [](const w3::Params& p, const w3::Params&) { return p.sagittal_radius; }},
    {"foot_outer_lateral", "m", 0.06, 0.14,
     [](w3::Params& p, double v, const w3::Params&) { p.foot_outer_lateral = v; },
     [](const w3::Params& p, const w3::Params&) { return p.foot_outer_lateral; }},
    {"leg_mass", "kg", 0.50, 0.90,
     [](w3::Params& p, double v, const w3::Params& b) {
       p.leg_mass = v;
       p.computer_mass = b.total_mass() - 2 * (v + b.foot_mass + b.arm_mass);
     },
     [](const w3::Params& p, const w3::Params&) { return p.leg_mass; }},
    {"leg_com_below_hip", "m", 0.08, 0.22,
     [](w3::Params& p, double v, const w3::Params&) { p.leg_com_below_hip = v; },
     [](const w3::Params& p, const w3::Params&) { return p.leg_com_below_hip; }},
    {"computer_com_below_hip", "m", 0.02, 0.20,
     [](w3::Params& p, double v, const w3::Params&) { p.computer_com_below_hip = v; },
     [](const w3::Params& p, const w3::Params&) { return p.computer_com_below_hip; }},
    {"leg_inertia_scale", "", 0.5, 2.0,
     [](w3::Params& p, double v, const w3::Params& b) {
       p.leg_inertia_roll = v * b.leg_inertia_roll;
       p.leg_inertia_pitch = v * b.leg_inertia_pitch;
       p.leg_inertia_yaw = v * b.leg_inertia_yaw;
     },
     [](const w3::Params& p, const w3::Params& b) {
       return p.leg_inertia_roll / b.leg_inertia_roll;
     }},
}};

double to_range(const FreeParameter& f, double z) {
  return f.lo + (f.hi - f.lo) * (1 + std::sin(z)) / 2;
}

double from_range(const FreeParameter& f, double v) {
  const double u = std::clamp(2 * (v - f.lo) / (f.hi - f.lo) - 1, -1.0, 1.0);
  return std::asin(u);
}

w3::Params robot_at(const w3::Params& base, std::span<const double> z) {
  w3::Params p = base;
  for (std::size_t i = 0; i < kStage1.size(); ++i)
    kStage1[i].set(p, to_range(kStage1[i], z[i]), base);
  return p;
}

// The thesis's targets with the agreement of issue 13 (the normalising scale of each residual).
struct Target {
  double value, tolerance;
};

struct Targets {
  Target frequency{0.8, 0.04};         // [Hz], 5%
  Target step_length{0.065, 0.0065};   // [m], 10%
  Target section_roll_rate{1.0, 0.1};  // x_d [rad/s], 10%
  Target psi{0.49, 0.02};              // [rad]
};

double squared(double residual, const Target& t) {
  const double r = (residual - t.value) / t.tolerance;
  return r * r;
}

// One start's cost: its gait's normalised squared residuals and ψ's; a start that does not
// walk to the end costs 100 (ten tolerances) beside ψ's, so the search leaves such robots.
double start_cost(const w3::PassiveGait& g, double psi, const Targets& t) {
  const double geometry = squared(psi, t.psi);
  if (g.walked == 0) return 100 + geometry;
  return squared(g.frequency, t.frequency) + squared(g.step_length, t.step_length) +
         squared(g.section_roll_rate, t.section_roll_rate) + geometry;
}

Target read_target(io::Config& t, const std::string& key, Target d) {
  d.value = t.number(key, d.value, io::Range::open(0, 10));
  d.tolerance = t.number(key + "_tolerance", d.tolerance, io::Range::open(0, 10));
  return d;
}

std::string shown(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

void run_toddler_calibrate(io::Config& config, RunContext& ctx) {
  const w3::Params base = w3::read_walker(config.table("walker"), w3::toddler());
  io::Config& gait_table = config.table("gait");
  w3::PassiveGaitSpec gait;
  gait.duration = gait_table.number("duration", gait.duration, io::Range::open(2, 1e3));
  gait.window = gait_table.number("window", gait.window, io::Range::open(1, gait.duration));
  gait.initial_rolls =
      gait_table.numbers("initial_rolls", gait.initial_rolls, io::Range::open(0, 0.5), 1);
  io::Config& target_table = config.table("targets");
  Targets targets;
  targets.frequency = read_target(target_table, "step_frequency", targets.frequency);
  targets.step_length = read_target(target_table, "step_length", targets.step_length);
  targets.section_roll_rate =
      read_target(target_table, "section_roll_rate", targets.section_roll_rate);
  targets.psi = read_target(target_table, "psi", targets.psi);
  io::Config& stage1 = config.table("stage1");
  optimization::SearchOptions options;
  options.method = optimization::Method::kSimplex;
  options.max_evaluations =
      static_cast<std::uint64_t>(stage1.integer("evaluations", 300, 1, 1000000));
  options.step = stage1.number("step", 0.3, io::Range::open(0, 3));
  options.checkpoint_every =
      static_cast<std::uint64_t>(stage1.integer("checkpoint_every", 10, 1, 1000000));
  options.stop_after =
      static_cast<std::uint64_t>(stage1.integer("stop_after_evaluations", 0, 0, 1000000));
  ctx.parameters_read();

  std::vector<double> z0;
  for (const auto& f : kStage1) z0.push_back(from_range(f, f.get(base, base)));
  const auto cost = [&](std::span<const double> z, std::size_t i) {
    w3::Params p = robot_at(base, z);
    try {
      p.validate();
    } catch (const std::invalid_argument&) {
      return 1e6;  // outside the model's domain (cannot happen inside the ranges; kept safe)
    }
    return start_cost(w3::measure_passive_start(p, gait, gait.initial_rolls[i]), p.tipping_roll(),
                      targets);
  };
  optimization::SampledObjective J(gait.initial_rolls.size(), cost, ctx.threads);
  options.seed = ctx.seed;
  options.checkpoint = ctx.writer->destination().string() + ".checkpoint/stage1.json";
  options.resume = ctx.resume;
  io::Progress progress("toddler-calibrate stage 1", options.max_evaluations);
  options.on_evaluation = [&](std::uint64_t) { progress.advance(); };
  const double initial_cost = J(z0);
  const optimization::SearchResult r = optimization::minimize(J, z0, options);
  if (r.interrupted) {
    throw std::runtime_error(
        "toddler-calibrate: stopped after " + std::to_string(r.evaluations) +
        " evaluations (stage1.stop_after_evaluations); continue with --resume");
  }

  // The fitted robot, its gait measured on every start, and each target's residual.
  const w3::Params fitted = robot_at(base, r.best_w);
  const w3::PassiveGait before = w3::measure_passive_gait(base, gait, ctx.threads);
  const w3::PassiveGait after = w3::measure_passive_gait(fitted, gait, ctx.threads);
  io::Metrics& m = *ctx.metrics;
  m.add("stage1_evaluations", static_cast<double>(r.evaluations)).note =
      "downhill simplex evaluations, each " + std::to_string(gait.initial_rolls.size()) +
      " starts of " + shown(gait.duration) + " s";
  m.add("stage1_initial_cost", initial_cost).note =
      "mean over the starts of Σ ((measure − thesis)/tolerance)², the default robot";
  m.add("stage1_final_cost", r.best_cost);
  m.add("stage1_replayed", static_cast<double>(r.replayed)).note =
      "evaluations answered from the checkpoint log (with --resume)";
  const auto report = [&](const std::string& key, double was, double now, const Target& t,
                          const char* unit, const std::string& what) {
    m.add(key + "_default", was, unit).note = what + ", the default robot";
    auto& fit = m.add(key, now, unit);
    fit.thesis = t.value;
    fit.tolerance = t.tolerance;
    fit.note = what + ", the fitted robot";
  };
  report("step_frequency", before.frequency, after.frequency, targets.frequency, "Hz",
         "passive roll cycles per second down " + shown(base.ramp_slope) + " rad");
  report("step_length", before.step_length, after.step_length, targets.step_length, "m",
         "forward distance per footfall");
  report("section_roll_rate", before.section_roll_rate, after.section_roll_rate,
         targets.section_roll_rate, "rad/s", "x_d, θ̇_roll at the section");
  report("psi", base.tipping_roll(), fitted.tipping_roll(), targets.psi, "rad",
         "ψ, the centre of mass above the outer edge");
  m.add("starts_walked", static_cast<double>(after.walked)).note =
      "of " + std::to_string(after.starts) + " starts, the fitted robot walking at the end";
  m.add("starts_walked_default", static_cast<double>(before.walked));
  m.add("mpi_ranks", parallel::mpi_size());

  // The fitted values, and a [walker] table that any Toddler experiment reads.
  io::CsvTable params{{"index", "default", "fitted", "low", "high"}, {}};
  std::string toml = "# toddler-calibrate stage 1 (geometry and masses), " +
                     std::string(kGitDescribe) + ", seed " + std::to_string(ctx.seed) +
                     ", final cost " + shown(r.best_cost) + "\n[walker]\n";
  for (std::size_t i = 0; i < kStage1.size(); ++i) {
    const FreeParameter& f = kStage1[i];
    const double v = f.get(fitted, base);
    params.add_row({double(i), f.get(base, base), v, f.lo, f.hi});
    m.add(std::string("fitted_") + f.name, v, f.unit).note = std::string("range [") + shown(f.lo) +
                                                             ", " + shown(f.hi) + "], default " +
                                                             shown(f.get(base, base));
  }
  // Every [walker] key the fitted parameters set (the mass split sets two, the inertia three).
  const std::pair<const char*, double w3::Params::*> keys[] = {
      {"frontal_radius", &w3::Params::frontal_radius},
      {"sagittal_radius", &w3::Params::sagittal_radius},
      {"foot_outer_lateral", &w3::Params::foot_outer_lateral},
      {"leg_mass", &w3::Params::leg_mass},
      {"computer_mass", &w3::Params::computer_mass},
      {"leg_com_below_hip", &w3::Params::leg_com_below_hip},
      {"computer_com_below_hip", &w3::Params::computer_com_below_hip},
      {"leg_inertia_roll", &w3::Params::leg_inertia_roll},
      {"leg_inertia_pitch", &w3::Params::leg_inertia_pitch},
      {"leg_inertia_yaw", &w3::Params::leg_inertia_yaw}};
  for (const auto& [key, field] : keys)
    toml += std::string(key) + " = " + shown(fitted.*field) + "\n";
  ctx.writer->write_csv("parameters.csv", params);
  ctx.writer->write_text("calibrated_walker.toml", toml);
  io::CsvTable curve{{"evaluation", "cost", "best_cost"}, {}};
  for (std::size_t k = 0; k < r.costs.size(); ++k) {
    curve.add_row({double(k + 1), r.costs[k], r.best_so_far[k]});
  }
  ctx.writer->write_csv("convergence.csv", curve);
}

}  // namespace gaitlab::experiments
