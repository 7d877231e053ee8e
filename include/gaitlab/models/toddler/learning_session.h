#pragma once
/// An online learning session on Toddler (thesis 5.4–5.8): the actor–critic learner
/// (actor_critic.h) fed through the robot's noisy, irregular control loop, learning trial after
/// trial, each begun by the placing controller of 5.6 (placing_controller.h) in simulated time,
/// evaluated now and then by walking the frozen policy, and checkpointed at trial boundaries. What
/// fig5-4 and toddler-adaptation compose.
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitlab/io/progress.h"
#include "gaitlab/io/results.h"
#include "gaitlab/models/toddler/actor_critic.h"
#include "gaitlab/models/toddler/controllers.h"
#include "gaitlab/models/toddler/environment.h"
#include "gaitlab/models/toddler/placing_controller.h"
#include "gaitlab/util/random.h"

namespace gaitlab::models::walker3d {

/// Stream of the loop's noise and timing in an evaluation (+ evaluation index); trials of
/// learning use kLoopStream + trial.
inline constexpr std::uint64_t kLoopStream = 0x100b000000ULL;
inline constexpr std::uint64_t kEvalStream = 0xe7a1000000ULL;
/// Stream of the disturbance torques D(t) in learning trial k: kDisturbanceStream + k.
inline constexpr std::uint64_t kDisturbanceStream = 0xd15b000000ULL;

/// The control loop the learner sees (thesis 5.2): an interval uniform in mean ± spread and
/// Gaussian noise on the estimated roll and roll rate. Drawn from counter-based streams (not by
/// the environment), so a run restarted at a trial boundary continues bit-identically.
/// Invariant (checked by the reader): 0 <= spread < interval.
struct LoopParams {
  double interval = 0.01;      // mean control interval [s]
  double spread = 0.004;       // [s], < interval
  double angle_noise = 0.002;  // [rad]
  double rate_noise = 0.02;    // [rad/s]
  // The cost of eq. 5.6 over the whole section state (5.3's 9-D x; [learner] cost =
  // "section_state"), not the roll rate alone: the loop adds ½ Σ x̂_i² over the leg and body
  // pitches, the yaw rate and the pitch rates (x^d = 0 there: walking in place, not turning),
  // each estimate with angle_noise or rate_noise, taken at the tick that detects the crossing.
  // Yaw itself is left out: flat ground is symmetric in heading.
  bool section_cost = false;
};

/// Everything a learning session is configured by (the [robot], [learner], [exploration],
/// [loop], [run] and [sagittal] tables of fig5-4 and toddler-adaptation; see config.h).
struct LearningParams {
  Params robot = toddler_on_flat_ground();  // unless the file sets a slope
  control::ToddlerLearnerParams learner;
  LoopParams loop;
  bool measure_desired = true;  // x_d from the passive gait on passive_slope
  double passive_slope = 0.03;  // [rad]
  int seeds = 10;
  int max_steps = 1500;     // learning steps (return-map updates) allowed per seed (level_steps 0)
  int figure_steps = 1000;  // steps the figure seed learns (Fig. 5-7 "after 1000 steps")
  // Learning as on the robot (issue 13): D(t) acts while it learns, every trial begins with
  // the placing controller walking the robot to the chosen section rate in simulated time, and
  // SeedRun keeps robot time (learning, placing, falls with their pick-ups, evaluation walks).
  double learning_disturbance = 0.01;  // std of each component of D(t) (eq. 5.1) [N m], >= 0
  PlacingParams placing;               // the [placing] table
  int check_every = 10;                // steps between evaluations of the deterministic policy
  double eval_time = 15;               // [s] of each evaluation
  std::vector<double> eval_fractions{0.5, 1.5};  // its initial roll rates, in units of x_d
  double tolerance = 0.1;           // converged: fixed point within this fraction of x_d
  int confirm_checks = 3;           // consecutive passing evaluations that make convergence
  int map_trials = 24;              // return-map trials before and after (Fig. 5-7)
  double map_time = 8;              // [s] each
  int table_trials = 42;            // trials of the learned row of table 5.7
  double table_time = 12;           // [s] each
  int bootstrap = 200;              // resamples for the eigenvalue intervals
  double table_disturbance = 0.02;  // std of D(t) on the robot in those trials [N m]
  double standing_time = 15;        // [s] of Fig. 5-5
  double checkpoint_interval = 60;  // simulated seconds between checkpoints [s]
  bool resume = false;  // continue from the checkpoints of an interrupted run (--resume)
  // The sagittal plane under 5.3.3's velocity controller (thesis 5.6 learns with it on).
  std::optional<control::VelocityController::Params> sagittal;
  int interrupt_after_trials = 0;  // > 0: stop (throw) after this many trials (tests resume)
};

/// An environment whose own loop calls the controller at every physics step without noise or
/// disturbance; LearnerLoop decimates and adds the noise of LoopParams itself.
EnvironmentOptions plain_options(const Params& robot);

/// Feeds a ToddlerLearner from the environment through the noisy irregular loop; records the
/// learner's updates, its crossings and its reset requests.
class LearnerLoop : public Controller {
 public:
  /// `placing` and `detector` configure the placing controller (begin_placing).
  LearnerLoop(control::ToddlerLearner& learner, const LoopParams& loop, std::uint64_t seed,
              const PlacingParams& placing = {},
              const control::ReturnMapDetectorParams& detector = {})
      : learner_(learner),
        loop_(loop),
        seed_(seed),
        rng_(seed, kLoopStream),
        placing_(placing, detector) {}

  /// A new trial's streams (call before the environment's reset onto the section); returns the
  /// noisy estimate of the initial roll rate the learner starts from.
  double begin_trial(std::uint64_t trial, double rate);
  /// A new trial placed by the robot itself (thesis 5.6), from wherever it is at time t [s]:
  /// the trial's streams restart, the placing controller drives the ankles towards section rate
  /// `target` [rad/s], and at its hand-over crossing the learner's trial starts there (on the
  /// same tick). The learner must be waiting for a reset.
  void begin_placing(std::uint64_t trial, double t, double target);
  /// True while the placing controller has the robot.
  bool placing() const { return placing_active_; }
  /// When the current (or last) placing began [s].
  double placing_began() const { return placing_began_; }
  /// The duration [s] of the placing that ended since the last call, if one did.
  std::optional<double> take_placed();
  AnkleCommand command(const Estimate& x, double t) override;

  std::vector<control::ToddlerUpdate>& updates() { return updates_; }
  /// Every crossing the learner detected from the estimate (kept until cleared).
  std::vector<control::Crossing>& crossings() { return crossings_; }
  std::optional<double>& reset_rate() { return reset_rate_; }

 private:
  control::ToddlerLearner& learner_;
  LoopParams loop_;
  std::uint64_t seed_;
  Rng rng_;
  double next_ = 0;  // time of the next control tick [s]
  AnkleCommand held_{};
  std::vector<control::ToddlerUpdate> updates_;
  std::vector<control::Crossing> crossings_;
  std::optional<double> reset_rate_;
  PlacingController placing_;
  bool placing_active_ = false;
  double placing_began_ = 0;          // [s]
  std::optional<double> placed_for_;  // duration of the placing just ended [s]
};

/// The controller the robot runs around a roll controller: the roll controller alone, or 5.3.3's
/// velocity controller wrapping it when `sagittal` is set (the optional holds that wrapper).
Controller* with_sagittal(const LearningParams& p, Controller& roll,
                          std::optional<control::VelocityController>& sagittal);

/// The deterministic policy w under the noisy loop (no learning, no exploration noise; the
/// learner's resets are ignored: after a halt it holds zero, the passive walker standing).
std::unique_ptr<control::ToddlerLearner> frozen_learner(const LearningParams& p,
                                                        std::span<const double> w);

/// The true crossings of one run of a frozen policy, and whether the robot fell.
struct PolicyRun {
  std::vector<SectionCrossing> crossings;  // from `start` on
  bool fell = false;
  double start = 0;     // [s] the environment's time when the policy took the robot
  double duration = 0;  // [s] walked: the run's length, or until the fall
  double placing = 0;   // [s] robot time before `start`: placing, and pick-ups after its falls
};

/// Runs the frozen policy w from (θ = 0, θ̇ = rate) for `duration` s, its loop noise from stream
/// kEvalStream + index; `observer` sees every physics step.
PolicyRun run_policy(Environment& env, const LearningParams& p, std::span<const double> w,
                     double rate, double duration, std::uint64_t seed, std::uint64_t index,
                     const std::function<void(const Coordinates&)>& observer = {});

/// Runs the frozen policy w for `duration` s once the placing controller (p.placing, thesis 5.6)
/// has walked the robot from standing to the section rate `rate`, in simulated time, on loop
/// stream kEvalStream + index (issue 13 item 4: no teleport onto the section). A fall while
/// placing costs p.placing.pickup_time and placing starts again from standing, at most
/// kPlacingAttempts times; after the last such fall, or a placing that has not handed over
/// within twice its timeout, the run counts as fallen, with duration 0.
PolicyRun run_placed_policy(Environment& env, const LearningParams& p, std::span<const double> w,
                            double rate, double duration, std::uint64_t seed, std::uint64_t index);
inline constexpr int kPlacingAttempts = 3;

/// Whether the frozen policy converges, from each evaluation push (placed by run_placed_policy),
/// to a walking gait whose return-map fixed point (the mean of the last crossings) is within
/// tolerance of x_d; the worst fixed point (farthest from x_d) is reported.
struct Evaluation {
  bool converged = false;
  double fixed_point = std::numeric_limits<double>::quiet_NaN();  // [rad/s], NaN: not walking
  double walked = 0;   // robot time of the evaluation's placings and walks [s] (it stops at the
                       // first failure)
  double placing = 0;  // of which the placings' and their pick-ups' [s]
};

/// Evaluates w from each of p.eval_fractions × x_d for p.eval_time s (loop streams from index).
Evaluation evaluate(Environment& env, const LearningParams& p, std::span<const double> w,
                    std::uint64_t seed, std::uint64_t index);

/// The measured x_d: the mean roll rate at the section of the passive gait down passive_slope.
/// Throws std::runtime_error when the passive robot does not walk down it.
double passive_desired_rate(const LearningParams& p, std::uint64_t seed);

/// One learning run (one seed) and what the experiments report of it.
struct SeedRun {
  std::vector<double> cost;        // g of each update (the fall cost for a fall)
  std::vector<double> sim_time;    // simulated learning time at each update [s]
  std::vector<double> robot_time;  // robot time at each update [s]: learning, placing, pick-ups,
                                   // evaluations
  std::vector<std::array<double, 3>> checks;  // (step, fixed point or NaN, converged)
  int converged_at = -1;  // first step of the first run of confirm_checks passing evaluations
  int streak = 0, streak_start = -1;  // the current run of passing evaluations
  int trials = 0, falls = 0;
  int placing_falls = 0;   // falls while the placing controller had the robot
  double simulated = 0;    // simulated on the learning robot (trials and placing) [s]
  double placing = 0;      // of which the placing controller's [s]
  double robot_clock = 0;  // robot time so far [s] (LearningParams, "Learning as on the robot"):
                           // simulated + pick-ups + evaluating
  double evaluating = 0;   // of which the evaluations' (Evaluation::walked) [s]
  double evaluation_placing = 0;  // of which their placings and pick-ups [s]
  std::vector<double> w, v;
  std::vector<std::int64_t> visits;
};

/// The record of a SeedRun (not w, v, visits: the learner's checkpoint holds those).
nlohmann::json seed_run_to_json(const SeedRun& r);
void seed_run_from_json(const nlohmann::json& j, SeedRun& r);

/// Where learn_seed checkpoints, and the settings its checkpoints must share with the run that
/// resumes them: any text (the experiments give their effective configuration); a checkpoint
/// written under other settings, truncated, corrupt or of another format is refused with an
/// error naming its file.
struct LearningCheckpoint {
  std::string path;      // empty: no checkpoints
  std::string settings;  // compared by its FNV-1a digest
};

/// Where a resumed learn_seed picks up: the initial rate of the trial about to start, the
/// step count of its next evaluation and the robot's state (Environment::state_to_json).
struct LearningResume {
  double next_rate = 0;
  int next_check = 0;
  nlohmann::json robot;
};

/// Reads the text of a learn_seed checkpoint (format "gaitlab-toddler-learning-5") into
/// `learner` and `run`. Throws io::InputError naming checkpoint.path when the text is not such a
/// checkpoint, was written under other settings than checkpoint.settings, or its contents are
/// damaged (then `learner` and `run` may be partly overwritten). learn_seed resumes through it.
LearningResume read_learning_checkpoint(std::string_view text, const LearningCheckpoint& checkpoint,
                                        control::ToddlerLearner& learner, SeedRun& run);

/// Learns on Toddler from the learner's current state (blank, or with a kept value estimate)
/// for up to `max_steps` updates; stops at convergence when `stop_at_convergence`. Checkpoints
/// the learner and the record at trial boundaries to checkpoint.path (if not empty) and resumes
/// from it when p.resume and it exists. At the first trial boundary after
/// util::request_interrupt() it writes the checkpoint and throws util::Interrupted; it throws
/// std::runtime_error after p.interrupt_after_trials trials (> 0), with the checkpoint written.
SeedRun learn_seed(const LearningParams& p, std::uint64_t seed, control::ToddlerLearner& learner,
                   int max_steps, bool stop_at_convergence, const LearningCheckpoint& checkpoint,
                   io::Progress* progress);

/// Pairs (x_n, x_{n+1}) of the roll rate on the return map from p.map_trials trials of the frozen
/// policy w started across [0.2, value_rate_max] (the reset itself is x_0, on the section).
io::CsvTable return_map_pairs(Environment& env, const LearningParams& p, std::span<const double> w,
                              std::uint64_t seed, std::uint64_t stream);

/// The fixed point x* and slope a of a one-dimensional return map by a least-squares line
/// through the pairs with x_n > 0.2 (x_{n+1} = a x_n + b; x* = b/(1 − a)); NaN with < 3 pairs.
std::pair<double, double> fitted_fixed_point(const io::CsvTable& t);

}  // namespace gaitlab::models::walker3d
