// Tests of the [integrator] reader shared by the analytic models' experiments.
#include "gaitlab/io/simulation_config.h"

#include <string>

#include <gtest/gtest.h>

namespace gaitlab::io {
namespace {

TEST(SimulationConfig, ReadsToleranceAndMethod) {
  auto c = Config::from_string("[integrator]\ntolerance = 1e-9\n", "t.toml");
  const sim::SimulationOptions o = read_integrator(c);
  EXPECT_EQ(o.integrator.rtol, 1e-9);
  EXPECT_EQ(o.integrator.atol, 1e-9);
  EXPECT_EQ(o.events.time_tolerance, 1e-9);
  EXPECT_EQ(o.integrator.method, sim::Method::kDormandPrince45);  // the default

  auto d = Config::from_string("[integrator]\ntolerance = 1e-9\nmethod = \"dop853\"\n", "t.toml");
  EXPECT_EQ(read_integrator(d).integrator.method, sim::Method::kDormandPrince853);
  auto p = Config::from_string("[integrator]\ntolerance = 1e-9\nmethod = \"dopri5\"\n", "t.toml");
  EXPECT_EQ(read_integrator(p).integrator.method, sim::Method::kDormandPrince45);
  auto t = Config::from_string("[integrator]\ntolerance = 1e-9\nmethod = \"taylor\"\n", "t.toml");
  EXPECT_EQ(read_integrator(t).integrator.method, sim::Method::kTaylor);
}

TEST(SimulationConfig, RejectsAnUnknownMethodListingTheAllowedOnes) {
  auto c = Config::from_string("[integrator]\ntolerance = 1e-9\nmethod = \"rk45\"\n", "t.toml");
  std::string msg;
  try {
    read_integrator(c);
  } catch (const ConfigError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("key 'integrator.method' = \"rk45\" is not allowed; allowed 'dopri5', "
                     "'dop853', 'taylor'"),
            std::string::npos)
      << msg;
}

}  // namespace
}  // namespace gaitlab::io
