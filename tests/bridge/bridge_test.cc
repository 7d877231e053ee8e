// The hardware bridge over LCM: in-process (memq://) the learner sees every estimate and the robot
// every command, and the session is deterministic; a silent or late learner never blocks the robot
// past its deadline nor changes its command; a session resumes from its checkpoint; and across
// processes over UDP multicast on loopback it learns exactly what it learns in-process.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "../support/test_support.h"
#include "gaitlab/bridge/learner_node.h"
#include "gaitlab/bridge/sim_robot.h"
#include "gaitlab_lcm/toddler_command_t.hpp"
#include "gaitlab_lcm/toddler_reset_t.hpp"
#include "gaitlab_lcm/toddler_state_t.hpp"

namespace gaitlab::bridge {
namespace {

namespace w3 = models::walker3d;

control::ToddlerLearnerParams learner_params() {
  control::ToddlerLearnerParams p;
  p.learner.desired_rate = 0.8;
  p.learner.mirror_sign = 1;
  p.learner.seed = 7;
  return p;
}

struct Session {
  std::vector<double> costs;
  RemoteStats stats;
  SimRobotResult robot;
};

// Robot and learner on one in-process bus until the learner has made `steps` updates.
Session memq_session(std::int64_t steps, const std::string& checkpoint = "", bool resume = false) {
  LcmBus bus("memq://");
  control::ToddlerLearner learner(learner_params());
  LearnerNode node(bus, {}, learner, checkpoint);
  if (resume) node.resume();
  w3::Environment env(w3::toddler_on_flat_ground(), w3::EnvironmentOptions{}, 1);
  RemoteController remote(bus, {}, 1000);
  Session s;
  s.robot = run_sim_robot(env, remote, {},
                          [&] { return static_cast<std::int64_t>(node.costs().size()) >= steps; });
  s.costs = node.costs();
  s.stats = remote.stats();
  return s;
}

TEST(Bridge, InProcessTheLearnerAnswersEveryEstimate) {
  const Session s = memq_session(25);
  ASSERT_GE(s.costs.size(), 25u);
  EXPECT_GT(s.stats.states, 1000);  // ~100 ticks per simulated second
  EXPECT_EQ(s.stats.answered, s.stats.states);
  EXPECT_EQ(s.stats.stale, 0);
  EXPECT_EQ(s.stats.late, 0);
  EXPECT_GE(s.robot.trials, 2);  // the learner's exploration resets were placed
  EXPECT_EQ(s.stats.round_trip_us.size(), static_cast<std::size_t>(s.stats.answered));
}

// What the learner's side of the bus saw: every state and every reset request.
struct BusRecord {
  std::vector<gaitlab_lcm::toddler_state_t> states;
  std::vector<double> requested;  // the reset requests' section roll rates [rad/s]
  void on_state(const lcm::ReceiveBuffer*, const std::string&,
                const gaitlab_lcm::toddler_state_t* m) {
    states.push_back(*m);
  }
  void on_reset(const lcm::ReceiveBuffer*, const std::string&,
                const gaitlab_lcm::toddler_reset_t* m) {
    if (!m->stop) requested.push_back(m->roll_rate);
  }
};

TEST(Bridge, EachTrialIsPlacedByTheRobotInSimulatedTimeNotTeleported) {
  // Issue 13 item 4 on the bridge: the robot's clock runs on through every hand-over that
  // follows no fall (a reset onto the section would restart it), the learner's first estimate of
  // a trial is the placing controller's hand-over crossing (θ near 0, rising), and placing took
  // simulated time.
  LcmBus bus("memq://");
  BusRecord record;
  bus.lcm().subscribe(Channels{}.state(), &BusRecord::on_state, &record);
  bus.lcm().subscribe(Channels{}.reset(), &BusRecord::on_reset, &record);
  control::ToddlerLearner learner(learner_params());
  LearnerNode node(bus, {}, learner);
  w3::Environment env(w3::toddler_on_flat_ground(), w3::EnvironmentOptions{}, 1);
  RemoteController remote(bus, {}, 1000);
  const SimRobotOptions options;
  const SimRobotResult r = run_sim_robot(
      env, remote, options, [&] { return static_cast<std::int64_t>(node.costs().size()) >= 25; });
  ASSERT_GE(r.trials, 3);
  EXPECT_GT(r.placing, 0.5 * r.trials);  // at least half a second of placing per trial
  EXPECT_LT(r.placing, r.simulated);
  EXPECT_EQ(r.robot_time(options), r.simulated + r.pickups * options.placing.pickup_time);
  EXPECT_EQ(r.pickups, r.falls + r.placing_falls);
  int handovers = 0, restarts = 0;
  for (std::size_t k = 1; k < record.states.size(); ++k) {
    const auto& before = record.states[k - 1];
    const auto& first = record.states[k];
    if (first.trial == before.trial) continue;
    EXPECT_EQ(first.trial, before.trial + 1) << k;
    EXPECT_LT(std::abs(first.roll), 0.05) << "trial " << first.trial;  // at the section
    EXPECT_GT(first.roll_rate, 0) << "trial " << first.trial;
    if (before.fallen) continue;  // stood up by a person: the clock restarts
    // A fall or a timeout while placing also has the robot stood up (no state is sent while
    // placing, so `before` is the last trial's); each such pickup restarts the clock once.
    if (first.t < before.t) {
      ++restarts;
      continue;
    }
    EXPECT_GT(first.t, before.t + 0.5) << "trial " << first.trial;  // walked there
    ++handovers;
  }
  EXPECT_LE(restarts, r.placing_falls + r.placing_timeouts);
  EXPECT_GE(handovers, 1);
  EXPECT_GE(record.requested.size(), static_cast<std::size_t>(r.trials - 1));
}

TEST(Bridge, APlacingThatNeverHandsOverIsGivenUpAndALearnersStopIsHeard) {
  // With no kick the standing robot never rocks, so placing never reaches a crossing: each
  // placing is given up after twice its timeout, the robot stood up and placed again, and the
  // session ends at max_time. A learner's stop sent meanwhile ends it at the next give-up.
  SimRobotOptions o;
  o.placing.kick_amplitude = 0;
  o.placing.timeout = 2;
  o.max_time = 30;
  {
    LcmBus bus("memq://");
    w3::Environment env(w3::toddler_on_flat_ground(), w3::EnvironmentOptions{}, 1);
    RemoteController remote(bus, {}, 100);
    const SimRobotResult r = run_sim_robot(env, remote, o);
    EXPECT_EQ(r.trials, 0);
    EXPECT_GE(r.placing_timeouts, 6);  // 30 s in placings of 4 s
    EXPECT_EQ(r.pickups, r.placing_timeouts);
    EXPECT_NEAR(r.simulated, 30, 0.5);
    EXPECT_GE(r.placing, 4.0 * r.placing_timeouts);
    EXPECT_LE(r.placing, 4.2 * r.placing_timeouts);
    EXPECT_FALSE(r.stopped_by_learner);
  }
  LcmBus bus("memq://");
  w3::Environment env(w3::toddler_on_flat_ground(), w3::EnvironmentOptions{}, 1);
  RemoteController remote(bus, {}, 100);
  gaitlab_lcm::toddler_reset_t stop{};
  stop.stop = true;
  bus.lcm().publish(Channels{}.reset(), &stop);
  o.max_time = std::numeric_limits<double>::infinity();
  const SimRobotResult r = run_sim_robot(env, remote, o);
  EXPECT_TRUE(r.stopped_by_learner);
  EXPECT_EQ(r.placing_timeouts, 1);
}

TEST(Bridge, InProcessSessionsAreDeterministic) {
  const Session a = memq_session(15), b = memq_session(15);
  EXPECT_EQ(a.costs, b.costs);
}

TEST(Bridge, WithoutALearnerTheRobotHoldsItsCommandAndCountsStaleTicks) {
  LcmBus bus("memq://");
  w3::Environment env(w3::toddler_on_flat_ground(), w3::EnvironmentOptions{}, 1);
  RemoteController remote(bus, {}, 5);
  env.reset(0, 0.8);
  const auto start = std::chrono::steady_clock::now();
  env.run(0.2, &remote);  // ~20 ticks of 5 ms each at most
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(remote.stats().answered, 0);
  EXPECT_EQ(remote.stats().stale, remote.stats().states);
  EXPECT_GT(remote.stats().states, 10);
  EXPECT_LT(seconds, 5.0);  // bounded by the deadline, not blocked
}

TEST(Bridge, ALateCommandIsDroppedNotApplied) {
  LcmBus bus("memq://");
  RemoteController remote(bus, {}, 5);
  w3::Estimate x;
  EXPECT_EQ(remote.command(x, 0).left_roll, 0.0);  // seq 1: no answer, stale
  gaitlab_lcm::toddler_command_t late{};
  late.state_seq = 1;  // answers the first state, after its deadline
  late.left_roll = 0.3;
  bus.lcm().publish(Channels{}.command(), &late);
  const auto c = remote.command(x, 0.01);  // seq 2: the late answer arrives while waiting
  EXPECT_EQ(c.left_roll, 0.0);
  EXPECT_EQ(remote.stats().late, 1);
  EXPECT_EQ(remote.stats().stale, 2);
}

TEST(Bridge, ASessionResumesFromItsCheckpoint) {
  testing_support::TempDir dir;
  const std::string checkpoint = (dir.path() / "learner.json").string();
  const Session first = memq_session(12, checkpoint);
  ASSERT_TRUE(std::filesystem::exists(checkpoint));
  // Written at the last reset request: a prefix of the first session's record.
  const auto saved = nlohmann::json::parse(testing_support::read_file(checkpoint))
                         .at("costs")
                         .get<std::vector<double>>();
  ASSERT_FALSE(saved.empty());
  ASSERT_LE(saved.size(), first.costs.size());
  EXPECT_TRUE(std::equal(saved.begin(), saved.end(), first.costs.begin()));
  // A new process (a new learner and robot) continues from it to 24 updates in all.
  const Session resumed = memq_session(24, checkpoint, /*resume=*/true);
  ASSERT_GE(resumed.costs.size(), 24u);
  EXPECT_TRUE(std::equal(saved.begin(), saved.end(), resumed.costs.begin()));
  EXPECT_GE(resumed.robot.trials, 2);  // it asked the robot for a fresh trial
}

// Two processes on UDP multicast (loopback): `gaitlab sim-robot` publishes, this test learns.
// With the learner subscribed before the robot starts and a generous deadline, no tick is
// stale, so the session is exactly the in-process one.
TEST(Bridge, AcrossProcessesOverUdpItLearnsWhatItLearnsInProcess) {
  const std::string prefix = "GAITLAB_TEST_" + std::to_string(::getpid()) + "_";
  const std::string url = "udpm://239.255.76.67:7667?ttl=0";
  std::unique_ptr<LcmBus> bus;
  try {
    bus = std::make_unique<LcmBus>(url);
  } catch (const std::exception& e) {
    GTEST_SKIP() << "no multicast on this machine: " << e.what();
  }
  control::ToddlerLearner learner(learner_params());
  LearnerNode node(*bus, {prefix}, learner);
  testing_support::TempDir dir;
  const auto stats = dir.path() / "robot.json";
  std::thread robot([&] {
    testing_support::run_command(testing_support::single_quoted(GAITLAB_BINARY) +
                                 " sim-robot --lcm '" + url + "' --prefix " + prefix +
                                 " --deadline-ms 2000 --max-time 300 --stats " + stats.string());
  });
  const bool reached = node.serve(15, 10000);
  robot.join();
  ASSERT_TRUE(reached);
  const Session in_process = memq_session(15);
  const std::size_t n = std::min(node.costs().size(), in_process.costs.size());
  ASSERT_GE(n, 15u);
  for (std::size_t k = 0; k < 15; ++k) EXPECT_EQ(node.costs()[k], in_process.costs[k]) << k;
  const auto j = nlohmann::json::parse(testing_support::read_file(stats));
  EXPECT_EQ(j.at("stale").get<int>(), 0);
  EXPECT_TRUE(j.at("stopped_by_learner").get<bool>());
  EXPECT_GT(j.at("round_trip_median_us").get<double>(), 0);
  std::cout << "round trip over UDP loopback: median " << j.at("round_trip_median_us")
            << " µs, p99 " << j.at("round_trip_p99_us") << " µs\n";
}

}  // namespace
}  // namespace gaitlab::bridge
