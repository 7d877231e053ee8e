// The 3D walkers' parameter sets: Toddler's defaults are the robot toddler-calibrate fitted
// (issue 13), as its stored run (docs/results/toddler-calibrate.json) reports it, from the design
// robot it started from; the passive walker is that design robot with its ankles locked.
#include "gaitlab/models/toddler/params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitlab/util/random.h"

namespace gaitlab::models::walker3d {
namespace {

nlohmann::json stored_calibration() {
  std::ifstream in(GAITLAB_SOURCE_DIR "/docs/results/toddler-calibrate.json");
  EXPECT_TRUE(in.good());
  return nlohmann::json::parse(in);
}

TEST(ToddlerDefaults, AreTheStoredCalibration) {
  const nlohmann::json run = stored_calibration();
  ASSERT_FALSE(run["quick"].get<bool>());
  const nlohmann::json& m = run["metrics"];
  const nlohmann::json& design = run["config"]["walker"];
  const auto fitted = [&](const std::string& name) {
    return m["fitted_" + name]["value"].get<double>();
  };
  const Params p = toddler();
  // The defaults are written to 6 significant figures (calibrated_walker.toml's).
  const auto expect_fitted = [&](double value, double stored, const char* name) {
    EXPECT_NEAR(value, stored, 5e-6 * std::abs(stored) + 1e-12) << name;
  };
  expect_fitted(p.frontal_radius, fitted("frontal_radius"), "frontal_radius");
  expect_fitted(p.sagittal_radius, fitted("sagittal_radius"), "sagittal_radius");
  expect_fitted(p.foot_outer_lateral, fitted("foot_outer_lateral"), "foot_outer_lateral");
  expect_fitted(p.leg_mass, fitted("leg_mass"), "leg_mass");
  expect_fitted(p.leg_com_below_hip, fitted("leg_com_below_hip"), "leg_com_below_hip");
  expect_fitted(p.computer_com_below_hip, fitted("computer_com_below_hip"),
                "computer_com_below_hip");
  const double scale = fitted("leg_inertia_scale");
  expect_fitted(p.leg_inertia_roll, scale * design["leg_inertia_roll"].get<double>(),
                "leg_inertia_roll");
  expect_fitted(p.leg_inertia_pitch, scale * design["leg_inertia_pitch"].get<double>(),
                "leg_inertia_pitch");
  expect_fitted(p.leg_inertia_yaw, scale * design["leg_inertia_yaw"].get<double>(),
                "leg_inertia_yaw");
  expect_fitted(p.servo_kd, fitted("servo_kd"), "servo_kd");
  expect_fitted(p.rolling_friction, fitted("rolling_friction"), "rolling_friction");
  expect_fitted(p.hip_damping, fitted("hip_damping"), "hip_damping");
  expect_fitted(p.sole_time_constant, fitted("sole_time_constant"), "sole_time_constant");
  EXPECT_EQ(p.contact_condim, 6);  // where rolling friction acts
  // The mass split keeps the design's total (the computer takes what the legs give up).
  const double design_total = 2 * (design["leg_mass"].get<double>() + p.foot_mass + p.arm_mass) +
                              design["computer_mass"].get<double>();
  EXPECT_NEAR(p.total_mass(), design_total, 1e-5);
  // And ψ, the fit's target, is the stored run's.
  EXPECT_NEAR(p.tipping_roll(), m["psi"]["value"].get<double>(), 1e-5);
}

// The bound is the most any distribution of the leg's mass on its frame allows: point masses
// anywhere on it never exceed it, the two ends reach it, and a uniform bar has a third of it.
TEST(ToddlerParams, NoLegWithinItsFrameExceedsTheRollInertiaBound) {
  Params p = toddler();
  const double top = -p.leg_top_above_hip, bottom = p.hip_height - p.ankle_height;  // [m] below
  const auto leg_of = [&](const std::vector<std::pair<double, double>>& masses) {
    double m = 0, moment = 0;
    for (const auto& [mi, z] : masses) m += mi, moment += mi * z;
    const double c = moment / m;
    double inertia = 0;
    for (const auto& [mi, z] : masses) inertia += mi * (z - c) * (z - c);
    p.leg_mass = m;
    p.leg_com_below_hip = c;
    return inertia;
  };
  Rng rng(3, 0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::pair<double, double>> masses;
    for (int k = 0; k < 2 + trial % 5; ++k) {
      masses.push_back({0.05 + rng.uniform(), top + (bottom - top) * rng.uniform()});
    }
    const double inertia = leg_of(masses);
    EXPECT_LE(inertia, p.leg_roll_inertia_bound() * (1 + 1e-12)) << "trial " << trial;
  }
  for (const double share : {0.2, 0.5, 0.8}) {
    const double inertia = leg_of({{share, top}, {1 - share, bottom}});
    EXPECT_NEAR(inertia, p.leg_roll_inertia_bound(), 1e-15) << share;
  }
  const int n = 1000;
  std::vector<std::pair<double, double>> bar;
  for (int k = 0; k < n; ++k) bar.push_back({1.0 / n, top + (bottom - top) * (k + 0.5) / n});
  EXPECT_NEAR(leg_of(bar) / p.leg_roll_inertia_bound(), 1.0 / 3, 1e-5);
  // The calibrated legs and the design's are physical: inside their bound.
  EXPECT_LT(toddler().leg_inertia_roll, toddler().leg_roll_inertia_bound());
  EXPECT_LT(toddler_design().leg_inertia_roll, toddler_design().leg_roll_inertia_bound());
}

TEST(ToddlerDefaults, TheCalibrationStartsFromTheDesignRobot) {
  // toddler_design() is the [walker] table toddler-calibrate started from (its stored run's
  // configuration, which docs.results keeps equal to the committed TOML).
  const nlohmann::json design = stored_calibration()["config"]["walker"];
  const Params d = toddler_design();
  const std::pair<const char*, double Params::*> keys[] = {
      {"frontal_radius", &Params::frontal_radius},
      {"sagittal_radius", &Params::sagittal_radius},
      {"foot_outer_lateral", &Params::foot_outer_lateral},
      {"leg_mass", &Params::leg_mass},
      {"computer_mass", &Params::computer_mass},
      {"leg_com_below_hip", &Params::leg_com_below_hip},
      {"computer_com_below_hip", &Params::computer_com_below_hip},
      {"leg_inertia_roll", &Params::leg_inertia_roll},
      {"leg_inertia_pitch", &Params::leg_inertia_pitch},
      {"leg_inertia_yaw", &Params::leg_inertia_yaw},
      {"servo_kd", &Params::servo_kd},
      {"rolling_friction", &Params::rolling_friction},
      {"hip_damping", &Params::hip_damping},
      {"sole_time_constant", &Params::sole_time_constant}};
  for (const auto& [key, field] : keys) EXPECT_EQ(d.*field, design[key].get<double>()) << key;
  EXPECT_EQ(d.contact_condim, design["contact_condim"].get<int>());
}

TEST(ToddlerDefaults, ThePassiveWalkerIsTheDesignRobotWithItsAnklesLocked) {
  // params.cc: the calibration fits the 4.5 targets on Toddler with its servos at zero, and the
  // locked-ankle walker keeps the design robot's masses, with feet and soles of its own.
  const Params d = toddler_design(), w = passive_walker();
  EXPECT_FALSE(w.actuated);
  EXPECT_NEAR(w.total_mass(), toddler().total_mass(), 1e-5);
  EXPECT_EQ(w.com_height(), d.com_height());
  EXPECT_EQ(w.frontal_radius, 0.32);
  EXPECT_EQ(w.sagittal_radius, 0.60);
  EXPECT_EQ(w.foot_outer_lateral, 0.0815);
  EXPECT_NEAR(w.tipping_roll(), 0.49, 0.01);  // ψ, thesis 4.5
  EXPECT_EQ(w.sole_impedance, 0.5);
  EXPECT_EQ(w.torsional_friction, 0.005);  // feet that slip in yaw
  EXPECT_EQ(w.ramp_slope, 0.027);          // Fig. 4-10's ramp
}

}  // namespace
}  // namespace gaitlab::models::walker3d
