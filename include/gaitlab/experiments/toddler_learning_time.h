#pragma once
/// How long Toddler takes to learn to walk, measured over seeds (issue 13, item 4): every seed
/// learns from a blank slate (learn_seeds), and the learning time is reported two ways
/// (learning_times): today's convergence criterion in steps, and the thesis's measure, robot
/// time until the learning curve levels off (control/learning_curve.h). fig5-4 and
/// toddler-sensitivity compose them.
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

/// Learns p.seeds seeds from a blank slate, in parallel on ctx.threads threads and split across
/// MPI ranks (every rank then holds all of them; only rank 0 checkpoints, to
/// `<checkpoint_prefix>seed-<i>.json`). Seed i's learner seed is ctx.seed·1000 + i. Seed 0 (the
/// figure seed) learns max(figure_steps, level.steps) steps; with level.steps > 0 the others
/// learn level.steps, otherwise they stop at convergence or at p.max_steps.
std::vector<models::walker3d::SeedRun> learn_seeds(const models::walker3d::LearningParams& p,
                                                   const LevelOffSpec& level, RunContext& ctx,
                                                   const std::string& checkpoint_prefix,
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
