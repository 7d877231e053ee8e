// The 3D walkers' parameter sets: Toddler's defaults are the robot toddler-calibrate fitted
// (issue 13), as its stored run (docs/results/toddler-calibrate.json) reports it, from the design
// robot it started from; the passive walker is that design robot with its ankles locked.
#include "gaitlab/models/toddler/params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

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
  EXPECT_EQ(w.ramp_slope, 0.027);  // Fig. 4-10's ramp
}

}  // namespace
}  // namespace gaitlab::models::walker3d
