#include "gaitlab/experiments/table5_7.h"

#include <filesystem>
#include <optional>
#include <string>

#include "gaitlab/experiments/walker_reports.h"
#include "gaitlab/models/toddler/config.h"
#include "gaitlab/models/toddler/policy.h"
#include "gaitlab/parallel/mpi.h"

namespace gaitlab::experiments {

namespace w3 = models::walker3d;

namespace {

// The policy file named by learned.policy ("" for none), read before the trials so that a bad
// file fails fast.
std::optional<w3::ToddlerPolicyFile> read_learned_policy(io::Config& table, std::string& path) {
  path = table.required_string("policy");
  if (path.empty()) return std::nullopt;
  const std::filesystem::path found = input_path(path);
  if (!std::filesystem::exists(found)) {
    throw io::ConfigError("learned.policy: no such file '" + path +
                          "' (a policy file written by fig5-4, or \"\" to omit the row)");
  }
  path = found.string();
  try {
    return w3::ToddlerPolicyFile::load(path);
  } catch (const std::exception& e) {
    throw io::ConfigError(std::string("learned.policy: ") + e.what());
  }
}

// A factory of fresh controllers of type C with parameters p, for run_trials.
template <class C, class P>
w3::ControllerFactory make(const P& p) {
  return [p] { return std::unique_ptr<w3::Controller>(new C(p)); };
}

}  // namespace

void run_table5_7(io::Config& config, RunContext& ctx) {
  w3::Params ramp = w3::toddler();
  ramp.ramp_slope = 0.027;
  ramp = w3::read_walker(config.table("passive"), ramp);
  const w3::Params flat = w3::read_walker(config.table("flat"), w3::toddler_on_flat_ground());
  const auto env = w3::read_environment(config.table("environment"), flat.timestep);
  const w3::TrialSpec spec = w3::read_trials(config.table("trials"), {});
  const auto ff = w3::read_feed_forward(config.table("feed_forward"));
  const auto fb = w3::read_feedback(config.table("feedback"));
  std::string learned;
  const auto policy = read_learned_policy(config.table("learned"), learned);
  ctx.parameters_read();

  const auto passive = w3::run_trials(ramp, env, spec, w3::servos_at_zero, ctx.seed, 1000000,
                                      ctx.threads, "table5-7 passive", parallel::MpiWorld{});
  report_eigenvalues(ctx, "passive", "Toddler, servos at zero, down the ramp", passive, spec,
                     {0.88, 0.88, 0.75, 0.66, 0.66, 0.54, 0.36, 0.32, 0.32}, 21);
  const auto feed_forward =
      w3::run_trials(flat, env, spec, make<control::FeedForwardController>(ff), ctx.seed, 2000000,
                     ctx.threads, "table5-7 feed-forward", parallel::MpiWorld{});
  report_eigenvalues(ctx, "feed_forward", "Toddler, feed-forward oscillator, flat ground",
                     feed_forward, spec, {0.80, 0.60, 0.49, 0.49, 0.36, 0.25, 0.20, 0.20, 0.01},
                     22);
  const auto feedback =
      w3::run_trials(flat, env, spec, make<control::FeedbackController>(fb), ctx.seed, 3000000,
                     ctx.threads, "table5-7 feedback", parallel::MpiWorld{});
  report_eigenvalues(ctx, "feedback", "Toddler, feedback state machine, flat ground", feedback,
                     spec, {0.78, 0.69, 0.69, 0.36, 0.25, 0.20, 0.20, 0.01}, 23);
  // One passive trajectory down the ramp for animation.json.
  const w3::Recording rec = w3::record(ramp, env, nullptr, 0.15, 0, 10, ctx.seed, 5000000);
  write_recording(ctx, ramp, rec, "Toddler, servos at zero, down the ramp (Table 5.7)", "");
  io::Metrics& m = *ctx.metrics;
  if (!policy) {
    m.add("learned_row", 0).note = "omitted: no learned.policy file configured";
    return;
  }
  const auto results =
      w3::run_trials(flat, env, spec, make<w3::ToddlerPolicyController>(*policy), ctx.seed, 4000000,
                     ctx.threads, "table5-7 learned", parallel::MpiWorld{});
  m.add("learned_row", 1).note = "learned policy from " + learned;
  report_eigenvalues(ctx, "learned", "Toddler, learned policy, flat ground", results, spec,
                     {0.74, 0.74, 0.53, 0.53, 0.43, 0.30, 0.30, 0.15, 0.07}, 24);
}

}  // namespace gaitlab::experiments
