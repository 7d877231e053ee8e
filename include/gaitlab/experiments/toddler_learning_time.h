#pragma once
/// How long Toddler takes to learn to walk, measured over seeds (issue 13, item 4): every seed
/// learns from a blank slate (learn_seed_sets), and the learning time is reported two ways
/// (learning_times): today's convergence criterion in steps, and the thesis's measure, robot
/// time until the learning curve levels off (control/learning_curve.h). fig5-4 and
/// toddler-sensitivity compose them.
#include <span>
#include <string>
#include <vector>

#include "gaitlab/control/learning_curve.h"
#include "gaitlab/experiments/experiment.h"
#include "gaitlab/models/toddler/learning_session.h"

namespace gaitlab::experiments {

/// The thesis's measure of learning time: every seed learns `steps` steps (past convergence)
/// and its learning curve's level-off is timed in robot time.
struct LevelOffSpec {
  int steps = 0;  // > 0: every seed learns this many steps, no stop at convergence
  control::LevelOffRule rule;
};

/// Reads level_steps, level_window, level_final_fraction and level_tolerance from `run`.
LevelOffSpec read_level_off(io::Config& run);

/// One set of seeds to learn: the robot, learner and seed count, and where its checkpoints go.
struct SeedSet {
  models::walker3d::LearningParams params;
  std::string checkpoint_prefix;  // rank 0 checkpoints seed i to `<prefix>seed-<i>.json`
};

/// Learns every seed of every set from a blank slate as one job: on ctx.threads threads of each
/// MPI rank, the ranks taking the next seed whenever a thread is free (MpiWorld::share_items;
/// seeds' learning times differ, so fixed blocks left ranks waiting); every rank then holds
/// them all, runs[set][seed], and only rank 0 checkpoints. Seed i of a set has the learner seed
/// ctx.seed·1000 + i. Seed 0 (the figure seed) learns max(figure_steps, level.steps) steps; with
/// level.steps > 0 the others learn level.steps, otherwise they stop at convergence or at
/// max_steps. The runs depend on neither the thread nor the rank count.
std::vector<std::vector<models::walker3d::SeedRun>> learn_seed_sets(std::span<const SeedSet> sets,
                                                                    const LevelOffSpec& level,
                                                                    RunContext& ctx,
                                                                    const std::string& label);

/// Each seed's learning time and the medians (a seed that never converged or levelled off
/// counts as infinitely slow in the medians, NaN in its own entry).
struct LearningTimes {
  std::vector<double> steps_to_converge, minutes_to_converge;    // per seed
  std::vector<double> steps_to_level_off, minutes_to_level_off;  // per seed (level.steps > 0)
  double median_steps_to_converge = 0, median_minutes_to_converge = 0;
  double median_steps_to_level_off = 0, median_minutes_to_level_off = 0;
  double minutes_to_level_off_q25 = 0, minutes_to_level_off_q75 = 0;  // the seeds' quartiles
  int converged = 0, levelled_off = 0;
};

/// The learning times of `runs` under `level` (the level-off entries stay empty when
/// level.steps is 0).
LearningTimes learning_times(const std::vector<models::walker3d::SeedRun>& runs,
                             const LevelOffSpec& level);

}  // namespace gaitlab::experiments
