// The figures of merit of a controlled compass gait: the passive gait's basin by
// actuated_basin agrees with compass_gait_basin's on the same grid (two independent codes); on
// perfectly even ground every walk survives and rough-ground survival does not depend on the
// thread or rank count; the largest push is walked through and a push one resolution larger is not;
// the passive gait's cost of transport is zero and its step length is the model's.
#include "gaitlab/models/compass_gait/actuated_map.h"

#include <gtest/gtest.h>

#include "../../support/thread_group.h"
#include "actuated_support.h"
#include "gaitlab/models/compass_gait/families.h"
#include "gaitlab/models/compass_gait/swing_controller.h"

namespace gaitlab::analysis {
namespace {

sim::SimulationOptions options() { return models::testing::step_options(1e-8); }

const models::CompassGait kRobot;  // fig4-6's walker at 3°

ActuatedCompassGaitMap<models::ZeroTorque> passive() {
  return actuated_map(models::ActuatedCompassGait(kRobot, models::ZeroTorque{}, {}), options());
}

Eigen::Vector4d passive_gait() {
  const Eigen::Vector3d g = compass_gait_gait_at_3deg(CompassGaitPeriodOneGait::kLongPeriod);
  const auto fp = find_fixed_point(passive(), Eigen::Vector4d(g[0], g[1], g[2], 0));
  EXPECT_TRUE(fp.converged);
  return fp.x;
}

TEST(ActuatedMap, PassiveBasinEqualsCompassGaitBasin) {
  ActuatedBasinOptions a;
  a.points = 10;
  const auto ours = actuated_basin(passive(), passive_gait(), a, 2);
  CompassGaitBasinOptions b;
  b.points = 10;
  const auto theirs = compass_gait_basin(kRobot.p, passive_gait().head<3>(), b, options(), 2);
  ASSERT_TRUE(theirs.found);
  EXPECT_GT(ours.fraction, 0);
  // The 9-component state's RMS error norm steps differently from the passive model's 5, so
  // a point on the basin's edge may go either way: allow two of the 1000.
  ASSERT_EQ(ours.result.labels.size(), theirs.labels.size());
  int differ = 0;
  for (std::size_t k = 0; k < theirs.labels.size(); ++k) {
    differ += ours.result.labels[k] != theirs.labels[k] ? 1 : 0;
  }
  EXPECT_LE(differ, 2);
  EXPECT_NEAR(ours.volume, theirs.volume(), 2e-3 * theirs.volume() / theirs.fraction());
}

TEST(ActuatedMap, RoughGroundSurvival) {
  const auto map = passive();
  const auto gait = passive_gait();
  EXPECT_EQ(rough_ground_survival(map, gait, {.sigma = 0, .steps = 20, .trials = 3}, 1), 1.0);
  const RoughGroundOptions rough{.sigma = 0.002, .steps = 30, .trials = 8, .seed = 5};
  const double one = rough_ground_survival(map, gait, rough, 1);
  EXPECT_EQ(one, rough_ground_survival(map, gait, rough, 2));
  for (const int size : {2, 3}) {  // each rank walks its block of the trials
    const auto ranks = testing_support::run_on_ranks(
        size, [&](auto group) { return rough_ground_survival(map, gait, rough, 1, group); });
    for (const double r : ranks) EXPECT_EQ(r, one) << size << " ranks";
  }
  EXPECT_LE(rough_ground_survival(map, gait, {.sigma = 0.02, .steps = 30, .trials = 8}, 2), one)
      << "rougher ground is not easier";
}

TEST(ActuatedMap, LargestPushIsTheEdgeOfRecovery) {
  const auto map = passive();
  const auto gait = passive_gait();
  const PushOptions o{.max_impulse = 20, .resolution = 0.02};
  const double p = largest_push(map, gait, 1, o);
  EXPECT_GT(p, 0);
  EXPECT_LT(p, 20);
  const std::vector<Eigen::Vector4d> attractors{gait};
  const auto recovers = [&](double impulse) {
    const auto x = map.section().lift(gait);
    const auto d = kRobot.swing_terms(x.robot());
    const Eigen::Vector2d dq = models::CompassGait::accelerations(
        {d.h11, d.h12, d.h22, 0, 0}, Eigen::Vector2d(std::cos(x.stance()) * impulse, 0));
    const Eigen::Vector4d c = gait + Eigen::Vector4d(0, dq[0], dq[1], 0);
    return classify_by_iteration(map, c, std::span<const Eigen::Vector4d>(attractors), o.max_steps,
                                 o.tolerance) == 0;
  };
  EXPECT_TRUE(recovers(p));
  EXPECT_FALSE(recovers(p + o.resolution));
}

TEST(ActuatedMap, PassiveStepDoesNoWork) {
  const auto gait = passive_gait();
  const auto w = step_work(passive(), gait);
  EXPECT_EQ(w.cost_of_transport, 0);
  EXPECT_EQ(w.net_work, 0);
  // At heel strike θsw = θ*, θst = 2γ − θ*: the feet are 2l sin(γ − θ*) apart along the slope.
  EXPECT_NEAR(w.distance, 2 * std::sin(kRobot.p.slope - gait[0]) * std::cos(kRobot.p.slope), 1e-6);
}

}  // namespace
}  // namespace gaitlab::analysis
