/// `gaitlab sim-robot` and `gaitlab bridge`: the simulated Toddler as a robot on LCM, and the
/// online learner against whatever publishes a robot's state (bridge/, thesis 5.4–5.6).
#include <filesystem>
#include <iostream>
#include <limits>

#include "commands.h"
#include "gaitlab/bridge/learner_node.h"
#include "gaitlab/bridge/sim_robot.h"
#include "gaitlab/experiments/experiment.h"
#include "gaitlab/io/results.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/models/toddler/policy.h"

namespace gaitlab::app {

namespace {

namespace w3 = models::walker3d;

nlohmann::json latency_json(const bridge::RemoteStats& s) {
  const auto l = bridge::latency_stats(s.round_trip_us);
  return {{"states", s.states},
          {"answered", s.answered},
          {"stale", s.stale},
          {"late", s.late},
          {"round_trip_median_us", l.median_us},
          {"round_trip_p99_us", l.p99_us},
          {"round_trip_max_us", l.max_us}};
}

// The bus and channel options both commands take.
struct BusFlags {
  std::string url = bridge::kDefaultUrl;
  std::string prefix = bridge::Channels{}.prefix;
};

void add_bus_options(CLI::App& cmd, BusFlags& f) {
  cmd.add_option("--lcm", f.url, "LCM URL (memq:// is in-process only)")->capture_default_str();
  cmd.add_option("--prefix", f.prefix, "Channel prefix (STATE, COMMAND, RESET follow it)")
      ->capture_default_str();
}

}  // namespace

Command add_sim_robot_command(CLI::App& parent) {
  struct Flags {
    BusFlags bus;
    std::uint64_t seed = 1;
    int deadline_ms = 200;
    bridge::SimRobotOptions robot;
    std::string stats;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* cmd = parent.add_subcommand(
      "sim-robot",
      "Run the simulated Toddler as a robot on LCM: publish its state estimate at every control "
      "tick, apply the commands that answer it, and when the learner asks for a trial, walk the "
      "robot to the rate it asks for with the placing controller (thesis 5.6)");
  add_bus_options(*cmd, f->bus);
  cmd->add_option("--seed", f->seed, "Seed of the robot's noise and disturbances")
      ->capture_default_str();
  cmd->add_option("--deadline-ms", f->deadline_ms,
                  "How long a control tick waits for its command before holding the last, in "
                  "[1, 10000]")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--max-time", f->robot.max_time, "Simulated seconds in all, > 0")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--initial-rate", f->robot.initial_rate,
                  "Section roll rate the first trial is placed at [rad/s], in [0, 5]")
      ->check(CLI::Range(0.0, 5.0))
      ->capture_default_str();
  cmd->add_option("--stats", f->stats, "Write the session's message statistics here (JSON)");
  return {cmd, [f] {
            bridge::LcmBus bus(f->bus.url);
            const w3::Params robot = w3::toddler_on_flat_ground();
            w3::Environment env(robot, w3::EnvironmentOptions{}, f->seed);
            bridge::RemoteController remote(bus, {f->bus.prefix}, f->deadline_ms);
            std::cerr << "sim-robot: publishing " << f->bus.prefix << "STATE on " << f->bus.url
                      << "\n";
            const auto r = bridge::run_sim_robot(env, remote, f->robot);
            nlohmann::json j = latency_json(remote.stats());
            j["simulated_s"] = r.simulated;
            j["placing_s"] = r.placing;
            j["robot_time_s"] = r.robot_time(f->robot);
            j["trials"] = r.trials;
            j["falls"] = r.falls;
            j["placing_falls"] = r.placing_falls;
            j["placing_timeouts"] = r.placing_timeouts;
            j["pickups"] = r.pickups;
            j["stopped_by_learner"] = r.stopped_by_learner;
            if (!f->stats.empty()) io::write_file_atomically(f->stats, j.dump(1) + "\n");
            std::cout << j.dump() << "\n";
            return kExitOk;
          }};
}

Command add_bridge_command(CLI::App& parent) {
  struct Flags {
    BusFlags bus;
    std::string config = "experiments/fig5-4.toml";
    std::int64_t steps = 200;
    std::uint64_t seed = 1;
    int idle_ms = 5000;
    std::string out = "out/bridge";
    bool resume = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* cmd = parent.add_subcommand(
      "bridge",
      "Run Toddler's online learner (thesis 5.4-5.6) against whatever publishes the robot's "
      "state on LCM; checkpoints at every reset, resumable");
  add_bus_options(*cmd, f->bus);
  cmd->add_option("--config", f->config,
                  "Experiment file whose [learner] and [exploration] tables configure the "
                  "learner (x_d measured from the passive gait when measure_desired)")
      ->capture_default_str();
  cmd->add_option("--steps", f->steps, "Learning updates to make, in [1, 10^7]")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{10000000}))
      ->capture_default_str();
  cmd->add_option("--seed", f->seed, "Seed of the learner's exploration noise")
      ->capture_default_str();
  cmd->add_option("--idle-timeout-ms", f->idle_ms,
                  "End the session after this long without a state, in [100, 600000]")
      ->check(CLI::Range(100, 600000))
      ->capture_default_str();
  cmd->add_option("--out", f->out, "Folder of the results and the checkpoint")
      ->capture_default_str();
  cmd->add_flag("--resume", f->resume,
                "Continue from OUT.checkpoint.json (written at every reset)");
  return {cmd, [f] {
            io::Config config = io::Config::load_file(experiments::input_path(f->config));
            w3::LearningParams p = w3::read_learning(config);
            if (p.measure_desired) {
              p.learner.learner.desired_rate = w3::passive_desired_rate(p, f->seed);
            }
            p.learner.learner.seed = f->seed;
            control::ToddlerLearner learner(p.learner);
            const std::string checkpoint = f->out + ".checkpoint.json";
            bridge::LcmBus bus(f->bus.url);
            bridge::LearnerNode node(bus, {f->bus.prefix}, learner, checkpoint);
            if (f->resume) node.resume();
            std::cerr << "bridge: learning from " << f->bus.prefix << "STATE on " << f->bus.url
                      << "\n";
            const bool reached = node.serve(f->steps, f->idle_ms);
            io::RunWriter writer(f->out);
            io::CsvTable curve{{"step", "cost"}, {}};
            for (std::size_t k = 0; k < node.costs().size(); ++k) {
              curve.add_row({static_cast<double>(k + 1), node.costs()[k]});
            }
            writer.write_csv("learning_curve.csv", curve);
            w3::ToddlerPolicyFile policy;
            policy.params = p.learner.learner;
            policy.w.assign(learner.core().w().begin(), learner.core().w().end());
            policy.provenance = {{"experiment", "bridge"},
                                 {"lcm", f->bus.url},
                                 {"seed", f->seed},
                                 {"steps", node.costs().size()}};
            writer.write_json("learned_policy.json", policy.to_json());
            nlohmann::ordered_json j{{"steps", node.costs().size()},
                                     {"states", node.states()},
                                     {"trials", node.trials()},
                                     {"falls", node.falls()},
                                     {"reached_steps", reached}};
            writer.write_json("bridge.json", j);
            writer.commit();
            std::cout << j.dump() << "\n";
            return reached ? kExitOk : kExitFailure;
          }};
}

}  // namespace gaitlab::app
