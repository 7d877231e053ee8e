#include "gaitlab/experiments/toddler_learning_time.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>

#include <nlohmann/json.hpp>

#include "gaitlab/parallel/mpi.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/util/median.h"

namespace gaitlab::experiments {

namespace w3 = models::walker3d;

namespace {

// The job's seeds, (set, seed), each a slot of runs[set][seed].
using SeedJobs = std::vector<std::pair<std::size_t, std::size_t>>;

// The runs this rank learned (`mine`, indices into `jobs`) shared with every rank (records, w, v
// and visit counts, as JSON text: doubles round-trip exactly).
void share_seed_runs(const parallel::MpiWorld& world, const std::vector<std::size_t>& mine,
                     const SeedJobs& jobs, std::vector<std::vector<w3::SeedRun>>& runs) {
  const auto slot = [&](std::size_t j) -> w3::SeedRun& {
    return runs[jobs.at(j).first][jobs.at(j).second];
  };
  nlohmann::json out = nlohmann::json::array();
  for (const std::size_t i : mine) {
    const w3::SeedRun& r = slot(i);
    out.push_back({{"job", i},
                   {"record", w3::seed_run_to_json(r)},
                   {"w", r.w},
                   {"v", r.v},
                   {"visits", r.visits}});
  }
  for (const std::string& text : world.all_gather_text(out.dump())) {
    for (const auto& j : nlohmann::json::parse(text)) {
      w3::SeedRun& r = slot(j.at("job").get<std::size_t>());
      w3::seed_run_from_json(j.at("record"), r);
      r.w = j.at("w").get<std::vector<double>>();
      r.v = j.at("v").get<std::vector<double>>();
      r.visits = j.at("visits").get<std::vector<std::int64_t>>();
    }
  }
}

// The steps seed i learns, and whether it stops at convergence (learn_seeds).
std::pair<int, bool> seed_steps(const w3::LearningParams& p, const LevelOffSpec& level,
                                std::size_t i) {
  if (i == 0) return {std::max(p.figure_steps, level.steps), false};
  if (level.steps > 0) return {level.steps, false};
  return {p.max_steps, true};
}

}  // namespace

LevelOffSpec read_level_off(io::Config& run) {
  LevelOffSpec s;
  s.steps = static_cast<int>(run.integer("level_steps", s.steps, 0, 10000000));
  s.rule.window = static_cast<int>(run.integer("level_window", s.rule.window, 1, 100000));
  s.rule.final_fraction =
      run.number("level_final_fraction", s.rule.final_fraction, io::Range{0, 1, false, true});
  s.rule.tolerance = run.number("level_tolerance", s.rule.tolerance, io::Range::at_least(0));
  return s;
}

// On --resume the seeds another rank learned learn afresh, to the same result, since each
// seed's learning depends on its seed alone.
std::vector<std::vector<w3::SeedRun>> learn_seed_sets(std::span<const SeedSet> sets,
                                                      const LevelOffSpec& level, RunContext& ctx,
                                                      const std::string& label) {
  const parallel::MpiWorld world;
  std::vector<std::vector<w3::SeedRun>> runs(sets.size());
  SeedJobs jobs;
  std::size_t total_steps = 0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    runs[k].resize(static_cast<std::size_t>(sets[k].params.seeds));
    for (std::size_t i = 0; i < runs[k].size(); ++i) {
      jobs.emplace_back(k, i);
      total_steps += static_cast<std::size_t>(seed_steps(sets[k].params, level, i).first);
    }
  }
  io::Progress progress(label, total_steps);
  const std::string settings = ctx.settings_text({"run.interrupt_after_trials"});
  const std::vector<std::size_t> mine =
      world.share_items(jobs.size(), ctx.threads, [&](std::size_t j) {
        const auto [k, i] = jobs[j];
        const w3::LearningParams& p = sets[k].params;
        control::ToddlerLearnerParams q = p.learner;
        q.learner.seed = ctx.seed * 1000 + i;
        control::ToddlerLearner learner(q);
        const auto [steps, stop_at_convergence] = seed_steps(p, level, i);
        const std::string checkpoint =
            world.rank() == 0 ? ctx.checkpoint_path(sets[k].checkpoint_prefix + "seed-" +
                                                    std::to_string(i) + ".json")
                              : "";
        runs[k][i] = w3::learn_seed(p, q.learner.seed, learner, steps, stop_at_convergence,
                                    {checkpoint, settings}, &progress);
      });
  if (world.size() > 1) share_seed_runs(world, mine, jobs, runs);
  return runs;
}

LearningTimes learning_times(const std::vector<w3::SeedRun>& runs, const LevelOffSpec& level) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto minutes_at = [](const w3::SeedRun& r, int step) {
    return step > 0 ? r.robot_time[static_cast<std::size_t>(step) - 1] / 60 : kNaN;
  };
  LearningTimes t;
  std::vector<double> cs, cm, ls, lm;  // the medians' samples (inf: never)
  for (const auto& r : runs) {
    const bool converged = r.converged_at >= 0;
    t.steps_to_converge.push_back(converged ? r.converged_at : kNaN);
    t.minutes_to_converge.push_back(converged ? minutes_at(r, r.converged_at) : kNaN);
    cs.push_back(converged ? r.converged_at : kInf);
    cm.push_back(converged ? minutes_at(r, r.converged_at) : kInf);
    t.converged += converged;
    if (level.steps == 0) continue;
    const control::LevelOff lo = control::level_off(r.cost, level.rule);
    const bool levelled = lo.step >= 0;
    t.steps_to_level_off.push_back(levelled ? lo.step : kNaN);
    t.minutes_to_level_off.push_back(minutes_at(r, lo.step));
    ls.push_back(levelled ? lo.step : kInf);
    lm.push_back(levelled ? minutes_at(r, lo.step) : kInf);
    t.levelled_off += levelled;
  }
  t.median_steps_to_converge = median(cs);
  t.median_minutes_to_converge = median(cm);
  if (level.steps > 0) {
    t.median_steps_to_level_off = median(ls);
    t.median_minutes_to_level_off = median(lm);
    t.minutes_to_level_off_q25 = quantile(lm, 0.25);
    t.minutes_to_level_off_q75 = quantile(lm, 0.75);
  }
  return t;
}

}  // namespace gaitlab::experiments
