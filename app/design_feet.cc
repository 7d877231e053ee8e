/// `gaitlab design-feet`: from the walker's mass properties and a target step frequency and
/// step length (and slope), find the foot radii Rf and Rs with the planar models (thesis 4.3–
/// 4.5), write the foot's solid as a binary STL and the predicted gait as metrics.json.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "gaitlab/io/config.h"
#include "gaitlab/io/results.h"
#include "gaitlab/io/stl.h"
#include "gaitlab/models/curved_foot/foot_design.h"
#include "gaitlab/models/curved_foot/foot_surface.h"
#include "gaitlab/models/curved_foot/walker_config.h"

namespace gaitlab::app {
namespace {

struct DesignArgs {
  std::string walker_file;
  std::string out = "out/design-feet";
  // Mass-property flags override the file's [walker] keys when given.
  std::optional<double> leg_mass, leg_inertia, hip_mass, leg_length, com_below_hip, roll_inertia,
      inner_edge_angle;
  experiments::DesignTargets targets;
  double half_width = 0, half_length = 0;  // 0: chosen from the radii
  double back_depth = 0;                   // 0: 1 cm below the outline's corners
  int cells = 64;
  std::string units = "mm";
};

int execute_design(const DesignArgs& a) {
  experiments::WalkerProperties w;
  if (!a.walker_file.empty()) {
    io::Config config = io::Config::load_file(a.walker_file);
    w = experiments::read_walker(config.has("walker") ? config.table("walker") : config);
    config.finish();
  }
  auto set = [](double& field, const std::optional<double>& flag) {
    if (flag) field = *flag;
  };
  set(w.leg_mass, a.leg_mass);
  set(w.leg_inertia, a.leg_inertia);
  set(w.hip_mass, a.hip_mass);
  set(w.leg_length, a.leg_length);
  set(w.com_below_hip, a.com_below_hip);
  set(w.roll_inertia, a.roll_inertia);
  set(w.inner_edge_angle, a.inner_edge_angle);
  if (w.com_below_hip > w.leg_length) {
    throw UsageError("--com-below-hip = " + std::to_string(w.com_below_hip) +
                     " must not exceed --leg-length = " + std::to_string(w.leg_length));
  }

  experiments::FootDesign d;
  try {
    d = experiments::design_feet(w, a.targets);
  } catch (const experiments::InfeasibleTarget& e) {
    throw UsageError(e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  models::FootSurface::Params fp;
  fp.frontal_radius = d.rf;
  fp.sagittal_radius = d.rs;
  fp.half_width = a.half_width > 0 ? a.half_width : std::min(0.03, 0.5 * d.rf);
  fp.half_length = a.half_length > 0 ? a.half_length : std::min(0.06, 0.5 * d.rs);
  fp.cells_x = a.cells;
  fp.cells_y = 2 * a.cells;
  // Depth of the sole at the outline's corners (NaN if the outline does not fit the radii,
  // which the FootSurface constructor then reports).
  const double corner =
      fp.frontal_radius -
      std::sqrt(fp.frontal_radius * fp.frontal_radius - fp.half_width * fp.half_width) +
      fp.sagittal_radius -
      std::sqrt(fp.sagittal_radius * fp.sagittal_radius - fp.half_length * fp.half_length);
  fp.back_depth = a.back_depth > 0 ? a.back_depth : corner + 0.01;
  std::optional<models::FootSurface> built;
  try {
    built.emplace(fp);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(e.what()) + " (check --half-width, --half-length, --back-depth)");
  }
  const models::FootSurface& foot = *built;
  const auto mesh = foot.mesh();
  const double scale = a.units == "mm" ? 1000.0 : 1.0;

  io::RunWriter writer(a.out);
  writer.write_text("foot.stl",
                    io::binary_stl(mesh, "gaitlab design-feet foot sole, units " + a.units, scale));
  io::Metrics m;
  m.add("rf", d.rf, "m").note = "frontal foot radius";
  m.add("rs", d.rs, "m").note = "sagittal foot radius";
  auto& f = m.add("step_frequency", d.rocking_frequency, "Hz");
  f.reference = a.targets.step_frequency;
  f.reference_source = "target (frontal rocking frequency at the stated peak roll)";
  f.tolerance = 1e-6 * a.targets.step_frequency;
  m.add("step_period", d.step_period, "s").note = "half the rocking period";
  auto& len = m.add("step_length", d.gait.step_length, "m");
  len.reference = a.targets.step_length;
  len.reference_source = "target";
  len.tolerance = 1e-5;
  m.add("forward_speed", d.gait.speed, "m/s");
  m.add("largest_multiplier", d.gait.fixed_point.spectral_radius()).note =
      "of the post-impact step map of the sagittal model (< 1: stable)";
  m.add("slope", a.targets.slope, "rad");
  m.add("roll_amplitude", a.targets.roll_amplitude, "rad");
  m.add("walker_mass", w.total_mass(), "kg");
  m.add("com_height", w.com_height(), "m");
  m.add("foot_half_width", fp.half_width, "m");
  m.add("foot_half_length", fp.half_length, "m");
  m.add("foot_back_depth", fp.back_depth, "m");
  m.add("mesh_triangles", static_cast<double>(mesh.triangles.size()));
  m.add("mesh_watertight", util::is_closed_and_oriented(mesh) ? 1.0 : 0.0);
  auto& vol = m.add("mesh_volume", util::enclosed_volume(mesh), "m^3");
  vol.reference = foot.volume();
  vol.reference_source = "exact integral of the surface over the outline";
  // Linear interpolation on cells hx × hy errs by at most (hx² |z_xx| + hy² |z_yy|)/8 per unit
  // area, |z_xx| <= Rf²/(Rf² − w²)^(3/2) on the outline (and likewise along y).
  {
    const double hx = 2 * fp.half_width / fp.cells_x, hy = 2 * fp.half_length / fp.cells_y;
    auto curvature = [](double r, double h) { return r * r / std::pow(r * r - h * h, 1.5); };
    vol.tolerance = 4 * fp.half_width * fp.half_length *
                    (hx * hx * curvature(fp.frontal_radius, fp.half_width) +
                     hy * hy * curvature(fp.sagittal_radius, fp.half_length)) /
                    8;
  }
  m.add("stl_scale", scale).note = "STL coordinates = metres × stl_scale (" + a.units + ")";
  writer.write_json("metrics.json", m.to_json());
  writer.commit();

  std::cout << "Rf = " << d.rf << " m, Rs = " << d.rs << " m: rocking " << d.rocking_frequency
            << " Hz, step " << 100 * d.gait.step_length << " cm, speed " << 100 * d.gait.speed
            << " cm/s\n"
            << "wrote " << (writer.destination() / "foot.stl").string() << " ("
            << mesh.triangles.size() << " triangles) and metrics.json\n";
  return kExitOk;
}

}  // namespace

Command add_design_feet_command(CLI::App& parent) {
  auto a = std::make_shared<DesignArgs>();
  CLI::App* cmd = parent.add_subcommand(
      "design-feet",
      "Find the foot radii Rf, Rs for a target step frequency and length (thesis 4.3-4.5) and "
      "write the foot as a binary STL");
  cmd->footer(
      "Step frequency is the thesis's: the frontal rocking frequency (one left and one right "
      "step per cycle).\nAn infeasible target exits with code 2 and names the nearest "
      "feasible value.");
  cmd->add_option("--walker", a->walker_file,
                  "TOML file with the walker's mass properties ([walker] table or top-level "
                  "keys leg_mass, leg_inertia, hip_mass, leg_length, com_below_hip, "
                  "roll_inertia, inner_edge_angle); defaults: a Toddler-sized walker")
      ->check(CLI::ExistingFile);
  cmd->add_option("--step-frequency", a->targets.step_frequency, "Target rocking frequency [Hz]")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--step-length", a->targets.step_length, "Target step length [m]")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--slope", a->targets.slope, "Ramp slope [rad], in [0, 0.7)")
      ->check(CLI::Range(0.0, 0.7))
      ->capture_default_str();
  cmd->add_option("--roll-amplitude", a->targets.roll_amplitude,
                  "Peak roll at which the frequency is met [rad]")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  const auto mass = [&](const char* name, std::optional<double>& field, const char* what) {
    cmd->add_option(name, field, what)->check(CLI::NonNegativeNumber);
  };
  mass("--leg-mass", a->leg_mass, "Each leg's mass [kg] (overrides the file)");
  mass("--leg-inertia", a->leg_inertia, "Each leg's pitch inertia about its COM [kg m^2]");
  mass("--hip-mass", a->hip_mass, "Mass at the hip [kg]");
  mass("--leg-length", a->leg_length, "Hip axis to sole [m]");
  mass("--com-below-hip", a->com_below_hip, "Each leg's COM below the hip [m]");
  mass("--roll-inertia", a->roll_inertia, "Whole walker's roll inertia about its COM [kg m^2]");
  mass("--inner-edge-angle", a->inner_edge_angle, "Inner edge angle phi of the feet [rad]");
  cmd->add_option("--half-width", a->half_width, "Foot outline half-width [m] (default auto)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--half-length", a->half_length, "Foot outline half-length [m] (default auto)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--back-depth", a->back_depth,
                  "Depth of the flat back below the sole's top (the centre, z = 0) [m] "
                  "(default: 1 cm below the outline's corners). The STL has the sole on top, "
                  "as milled")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--cells", a->cells, "Mesh cells across the width (twice as many along)")
      ->check(CLI::Range(1, 2048))
      ->capture_default_str();
  cmd->add_option("--units", a->units, "STL units")
      ->check(CLI::IsMember({"mm", "m"}))
      ->capture_default_str();
  cmd->add_option("-o,--out", a->out, "Output folder (replaced only on success)")
      ->capture_default_str();
  return {cmd, [a] { return execute_design(*a); }};
}

}  // namespace gaitlab::app
