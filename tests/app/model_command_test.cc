// `gaitlab model`: the written MJCF loads in MuJoCo's own loader (as mujoco-testspeed and
// mujoco-simulate load it), and bad input exits 2 without writing a file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <mujoco/mujoco.h>

#include "../support/test_support.h"

namespace {

int run_gaitlab(const std::string& args, std::string* output = nullptr) {
  const auto r = gaitlab::testing_support::run_gaitlab(args);
  if (output) *output = r.output;
  return r.exit_code;
}

TEST(ModelCommand, WritesMjcfThatMujocoLoads) {
  gaitlab::testing_support::TempDir dir;
  for (const char* robot : {"toddler", "passive"}) {
    const auto file = dir.path() / (std::string(robot) + ".xml");
    ASSERT_EQ(run_gaitlab(std::string("model ") + robot + " --out '" + file.string() + "'"), 0);
    std::array<char, 1000> error{};
    mjModel* m = mj_loadXML(file.c_str(), nullptr, error.data(), error.size());
    ASSERT_NE(m, nullptr) << error.data();
    EXPECT_EQ(m->nu, std::string(robot) == "toddler" ? 4 : 0);
    mj_deleteModel(m);
  }
}

TEST(ModelCommand, BadParameterExitsTwoAndWritesNothing) {
  gaitlab::testing_support::TempDir dir;
  const auto file = dir.path() / "bad.xml";
  std::string out;
  EXPECT_EQ(run_gaitlab("model toddler --slope 0.5 --out '" + file.string() + "'", &out), 2);
  EXPECT_NE(out.find("ramp_slope"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(file));
}

}  // namespace
