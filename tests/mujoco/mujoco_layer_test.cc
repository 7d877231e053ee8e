// The MuJoCo layer: loading (with the compiler's message surfaced), named lookup, and exact
// state save/restore.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "gaitlab/mujoco/data.h"
#include "gaitlab/mujoco/model.h"
#include "gaitlab/mujoco/names.h"
#include "gaitlab/mujoco/state.h"

namespace gaitlab::mujoco {
namespace {

constexpr const char* kPendulum = R"(<mujoco>
  <worldbody>
    <body name="bob" pos="0 0 1">
      <joint name="swing" type="hinge" axis="0 1 0" pos="0 0 0.5"/>
      <geom type="sphere" size="0.05" mass="1"/>
    </body>
  </worldbody>
  <actuator><motor name="push" joint="swing"/></actuator>
</mujoco>)";

TEST(MujocoModel, LoadsFromStringAndLooksUpNames) {
  Model m = Model::from_xml_string(kPendulum);
  EXPECT_EQ(m->nq, 1);
  const JointRef j = joint(m.get(), "swing");
  EXPECT_EQ(j.qpos, 0);
  EXPECT_EQ(actuator(m.get(), "push"), 0);
  EXPECT_THROW(joint(m.get(), "no_such_joint"), std::invalid_argument);
}

TEST(MujocoModel, SurfacesTheCompilerMessage) {
  try {
    Model::from_xml_string("<mujoco><worldbody><geom type=\"sphere\"/></worldbody>");
    FAIL() << "a malformed model loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo could not load the model: "), std::string::npos);
    EXPECT_GT(std::string(e.what()).size(),
              std::string("MuJoCo could not load the model: ").size());
  }
  EXPECT_THROW(Model::from_file("/nonexistent/model.xml"), std::runtime_error);
}

TEST(MujocoState, RestoreReproducesTheTrajectoryExactly) {
  Model m = Model::from_xml_string(kPendulum);
  Data d(m);
  d->qpos[0] = 0.3;
  for (int k = 0; k < 100; ++k) d.step();
  const State saved = State::save(m.get(), d.get());
  for (int k = 0; k < 200; ++k) d.step();
  const double q_after = d->qpos[0], v_after = d->qvel[0];
  saved.restore(m.get(), d.get());
  EXPECT_EQ(d->time, saved.time);
  for (int k = 0; k < 200; ++k) d.step();
  EXPECT_EQ(d->qpos[0], q_after);
  EXPECT_EQ(d->qvel[0], v_after);
}

}  // namespace
}  // namespace gaitlab::mujoco
