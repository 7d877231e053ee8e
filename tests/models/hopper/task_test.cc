// The hopper's policy-search task (thesis 6.2–6.4): Raibert's controller hops steadily, the
// zero network is the plain controller, rollouts are deterministic at any thread count, end at
// a fall and respect their step budget, and the drops follow 6.4's distribution.
#include "gaitlab/models/hopper/task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "gaitlab/parallel/parallel_for.h"

namespace gaitlab::experiments {
namespace {

// Steady-gait figures of one trace: mean hop period [s], COM apex [m] and mean forward speed
// [m/s] over the last `hops` touchdown-to-touchdown intervals.
struct Gait {
  double period = 0, apex = 0, speed = 0;
  int hops = 0;
};
Gait steady_gait(const HopperTask& task, const HopperTrace& tr, int hops) {
  std::vector<double> td_t, td_x, apex;
  const auto& h = task.hopper();
  for (const auto& e : tr.result.events) {
    const auto s = e.after.plant();
    if (e.guard == models::HopperLoop::kTouchdown) {
      td_t.push_back(e.t);
      td_x.push_back(h.center_of_mass(s).x());
    } else if (e.guard == models::HopperLoop::kLiftoff) {
      const Eigen::Vector2d c = h.center_of_mass(s);
      const Eigen::Vector2d v = h.linear_momentum(s) / h.parameters().total_mass();
      apex.push_back(c.y() + v.y() * v.y() / (2 * h.parameters().gravity));
    }
  }
  Gait g;
  const int n = static_cast<int>(td_t.size());
  if (n <= hops || static_cast<int>(apex.size()) < hops) return g;
  g.hops = hops;
  g.period = (td_t[n - 1] - td_t[n - 1 - hops]) / hops;
  g.speed = (td_x[n - 1] - td_x[n - 1 - hops]) / (td_t[n - 1] - td_t[n - 1 - hops]);
  g.apex = apex.back();
  return g;
}

TEST(HopperTask, RaibertControllerHopsSteadilyBelowTheCommandedSpeed) {
  HopperTaskOptions o;
  o.horizon = 50;      // the apex climbs from the 1.8 m drop to the steady ~2.05 m over ~30 s
  o.tolerance = 1e-6;  // the figures' tolerance (the search's 1e-4 perturbs the gait by ~5 cm)
  const HopperTask task(o);
  const auto tr = task.trace({}, {0.0, 0.0, 1.8}, 0.01);
  ASSERT_FALSE(tr.rollout.fell);
  ASSERT_FALSE(tr.rollout.budget_hit);
  const Gait g = steady_gait(task, tr, 5);
  ASSERT_EQ(g.hops, 5);
  // Steady: the last hops repeat (period and apex) ...
  const Gait g2 = steady_gait(task, task.trace({}, {0.0, 0.0, 1.8}, 0.01, 40.0), 5);
  EXPECT_NEAR(g.period, g2.period, 0.01);
  EXPECT_NEAR(g.apex, g2.apex, 0.01);
  EXPECT_GT(g.period, 0.5);
  EXPECT_LT(g.period, 1.5);
  EXPECT_GT(g.apex, 1.6);  // m: a real flight above the standing COM height (~1.3 m)
  // ... moving forward, but below the commanded 0.5 m/s with the published k_x = 0.01.
  EXPECT_GT(g.speed, 0.01);
  EXPECT_LT(g.speed, 0.5 * 0.8);
}

TEST(HopperTask, StateMachineFormHopsToo) {
  HopperTaskOptions o;
  o.horizon = 10;
  o.form = models::RaibertForm::kStateMachine;
  const HopperTask task(o);
  const auto tr = task.trace({}, {0.0, 0.0, 1.8}, 0.01);
  ASSERT_FALSE(tr.rollout.fell);
  const Gait g = steady_gait(task, tr, 3);
  ASSERT_EQ(g.hops, 3);
  EXPECT_GT(g.apex, 1.6);
  // The measured stance time replaces the initial T_s = 0.425 s.
  EXPECT_NE(tr.result.x.stance_time(), o.gains.stance_time);
  EXPECT_GT(tr.result.x.stance_time(), 0.1);
  EXPECT_LT(tr.result.x.stance_time(), 1.0);
}

TEST(HopperTask, ZeroWeightsArePlainRaibertAndTheThesisNetworkHas302) {
  const HopperTask task;
  EXPECT_EQ(task.parameter_count(), 302u);
  const std::vector<double> zero(task.parameter_count(), 0.0);
  const HopperInitialCondition ic{0.3, 0.1, 2.5};
  const auto a = task.rollout({}, ic), b = task.rollout(zero, ic);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.steps, b.steps);
  // Non-zero weights change the outcome.
  std::vector<double> w(task.parameter_count(), 0.0);
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = 0.05 * std::sin(1.0 + i);
  EXPECT_NE(task.rollout(w, ic).cost, a.cost);
  EXPECT_THROW(task.rollout(std::vector<double>(5, 0.0), ic), std::invalid_argument);
}

TEST(HopperTask, RolloutsAreTheSameOnAnyNumberOfThreads) {
  const HopperTask task;
  const auto ics = task.sample_initial_conditions(16, 7);
  std::vector<double> w(task.parameter_count());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = 0.02 * std::cos(3.0 * i);
  std::vector<HopperRollout> one(ics.size());
  for (std::size_t k = 0; k < ics.size(); ++k) one[k] = task.rollout(w, ics[k]);
  const auto two =
      parallel::parallel_map(ics.size(), 2, [&](std::size_t k) { return task.rollout(w, ics[k]); });
  for (std::size_t k = 0; k < ics.size(); ++k) {
    EXPECT_EQ(one[k].cost, two[k].cost) << k;
    EXPECT_EQ(one[k].steps, two[k].steps) << k;
    EXPECT_EQ(one[k].fell, two[k].fell) << k;
  }
}

TEST(HopperTask, LargeBodyAngleFallsAndTheRolloutEndsThere) {
  const HopperTask task;
  const auto r = task.rollout({}, {1.4, 0.2, 2.5});
  EXPECT_TRUE(r.fell);
  EXPECT_FALSE(r.budget_hit);
  EXPECT_LT(r.duration, task.options().horizon);
  // Cost of a fall: less time accrues the −1 per second, so it is worse than hopping.
  const auto upright = task.rollout({}, {0.0, 0.0, 2.5});
  EXPECT_FALSE(upright.fell);
  EXPECT_DOUBLE_EQ(upright.duration, task.options().horizon);
  EXPECT_GT(r.cost, upright.cost);
  // The fall is physical: at the end the hip or the body is at the ground.
  const auto tr = task.trace({}, {1.4, 0.2, 2.5}, 0.01);
  const auto pts = task.hopper().points(tr.result.x.plant());
  const double radius = task.hopper().parameters().body_radius;
  EXPECT_NEAR(std::min(pts.hip.y(), pts.body_com.y()), radius, 1e-6);
}

TEST(HopperTask, StepBudgetEndsARolloutAndIsReported) {
  HopperTaskOptions o;
  o.max_steps = 20;
  const HopperTask task(o);
  const auto r = task.rollout({}, {0.0, 0.0, 2.5});
  EXPECT_TRUE(r.budget_hit);
  EXPECT_FALSE(r.fell);
  EXPECT_EQ(r.steps, 20u);
}

TEST(HopperTask, DropsFollowTheThesisDistribution) {
  const HopperTask task;
  const auto ics = task.sample_initial_conditions(2000, 3);
  const auto prefix = task.sample_initial_conditions(10, 3);
  constexpr double kPi = std::numbers::pi;
  double mean_phi = 0, mean_internal = 0;
  for (const auto& ic : ics) {
    EXPECT_GE(ic.body_angle, -kPi);
    EXPECT_LE(ic.body_angle, kPi);
    const double internal = ic.body_angle - ic.leg_angle;
    EXPECT_GE(internal, -kPi / 2 + 0.25);
    EXPECT_LE(internal, kPi / 2 - 0.25);
    EXPECT_EQ(ic.height, 2.5);
    mean_phi += ic.body_angle / ics.size();
    mean_internal += internal / ics.size();
  }
  EXPECT_NEAR(mean_phi, 0, 0.15);  // 4.5 standard errors of U[−π, π] at n = 2000
  EXPECT_NEAR(mean_internal, 0, 0.1);
  for (std::size_t k = 0; k < prefix.size(); ++k) {
    EXPECT_EQ(prefix[k].body_angle, ics[k].body_angle);
    EXPECT_EQ(prefix[k].leg_angle, ics[k].leg_angle);
  }
  EXPECT_NE(task.sample_initial_conditions(1, 4)[0].body_angle, ics[0].body_angle);
  // Dropped at rest with the COM at (0, 2.5 m).
  const auto s = task.initial_state(ics[0]);
  EXPECT_NEAR(task.hopper().center_of_mass(s).y(), 2.5, 1e-12);
  EXPECT_EQ(s.qdot().norm(), 0);
}

TEST(HopperTask, ConvergesAsTheToleranceTightens) {
  auto cost_at = [](double tol) {
    HopperTaskOptions o;
    o.tolerance = tol;
    o.event_tolerance = std::min(1e-9, tol);
    return HopperTask(o).rollout({}, {0.2, 0.1, 2.5}).cost;
  };
  const double ref = cost_at(1e-11);
  const double e6 = std::abs(cost_at(1e-6) - ref), e9 = std::abs(cost_at(1e-9) - ref);
  EXPECT_LT(e9, 1e-5);
  EXPECT_LT(e9, e6);
  EXPECT_LT(e6, 0.1);
}

// HopperTaskOptions::method: DOP853 is another integrator of the same rollout, so at a tight
// tolerance it ends where Dormand–Prince 5(4) does (fall or horizon, the time and the cost);
// fixed-step RK4 at the thesis's 1e-4 s step comes close too.
TEST(HopperTask, Dop853AndRk4RolloutsAgreeWithDormandPrince) {
  auto task_with = [](sim::Method m, double tol, double h) {
    HopperTaskOptions o;
    o.method = m;
    o.tolerance = o.event_tolerance = tol;
    o.fixed_step = h;
    o.max_steps = 10'000'000;
    return HopperTask(o);
  };
  const HopperTask dp5 = task_with(sim::Method::kDormandPrince45, 1e-11, 0);
  const HopperTask dop853 = task_with(sim::Method::kDormandPrince853, 1e-11, 0);
  const HopperTask rk4 = task_with(sim::Method::kRungeKutta4, 1e-9, 1e-4);
  EXPECT_EQ(dop853.simulation_options().integrator.method, sim::Method::kDormandPrince853);
  EXPECT_FALSE(rk4.simulation_options().integrator.adaptive);
  auto ics = dp5.sample_initial_conditions(4, 1);
  ics.push_back({0.2, 0.1, 2.5});
  for (const auto& ic : ics) {
    const HopperRollout a = dp5.rollout({}, ic), b = dop853.rollout({}, ic),
                        c = rk4.rollout({}, ic);
    ASSERT_FALSE(a.budget_hit);
    EXPECT_EQ(a.fell, b.fell);
    EXPECT_NEAR(a.duration, b.duration, 1e-7);
    EXPECT_NEAR(a.cost, b.cost, 1e-6);
    EXPECT_EQ(a.fell, c.fell);
    EXPECT_NEAR(a.duration, c.duration, 1e-3);
    EXPECT_NE(a.steps, b.steps);  // really another integrator
  }
}

TEST(HopperTask, RejectsOptionsOutOfRange) {
  HopperTaskOptions o;
  o.horizon = -1;
  EXPECT_THROW(HopperTask{o}, std::invalid_argument);
  o = HopperTaskOptions{};
  o.gains.k_fp = -3;
  EXPECT_THROW(HopperTask{o}, std::invalid_argument);
  o = HopperTaskOptions{};
  o.network.hidden = 0;
  EXPECT_THROW(HopperTask{o}, std::invalid_argument);
  o = HopperTaskOptions{};
  o.method = sim::Method::kRungeKutta4;  // no error estimate: needs a fixed step
  EXPECT_THROW(HopperTask{o}, std::invalid_argument);
  o.fixed_step = 1e-4;
  EXPECT_NO_THROW(HopperTask{o});
  o.fixed_step = -1e-4;
  EXPECT_THROW(HopperTask{o}, std::invalid_argument);
  o = HopperTaskOptions{};
  o.method = static_cast<sim::Method>(7);
  EXPECT_THROW(HopperTask{o}, std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::experiments
