#pragma once
/// The experimental stability analysis of the 3D walker (thesis 4.5, 5.7): many noisy trials
/// from random initial rolls, whose section crossings feed the least-squares return-map fit
/// (analysis/fit_return_map.h). Used by fig4-10 and table5-7.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/models/toddler/environment.h"
#include "gaitlab/models/toddler/sensor_pipeline.h"
#include "gaitlab/parallel/distributed_map.h"

namespace gaitlab::models::walker3d {

/// The trials: initial roll of random side uniform in [roll_min, roll_max], roll rate uniform
/// in ±roll_rate_max, each run for `duration`. Invariant: 0 <= roll_min <= roll_max.
struct TrialSpec {
  int trials = 60;
  double roll_min = 0.08, roll_max = 0.2;  // [rad]
  double roll_rate_max = 0.2;              // [rad/s]
  double duration = 25;                    // [s]
  int skip = 3;                            // first crossings left out of the fit
  int resamples = 200;                     // bootstrap resamples
  SensorSpec sensor;                       // the logged sensors and their filter (4.5)
};

/// One trial: its section states in order (true, and as the thesis measured them), whether it
/// fell, its footfalls and distance.
struct TrialResult {
  analysis::Trial crossings;  // true section states, in order
  analysis::Trial sensed;     // from the filtered sensor log (sensor_pipeline.h), in order
  bool fell = false;
  int footfalls = 0;
  double distance = 0;  // forward, along +x [m]
};

/// Mixed into the seed of the trials' sensor logs (a set of streams apart from the others).
inline constexpr std::uint64_t kSensorLogSeed = 0x5e4503a1f11e7ULL;

/// Whether a trial has crossings enough for the return-map fit: skip + 3 (two pairs past the
/// transient, and one more so that its own equilibrium estimate is not the pair itself).
inline bool fittable(const analysis::Trial& t, int skip) {
  return static_cast<int>(t.size()) >= skip + 3;
}

/// The fittable trials of `results` in `of` (&TrialResult::crossings or ::sensed), in order.
std::vector<analysis::Trial> fittable_trials(const std::vector<TrialResult>& results, int skip,
                                             analysis::Trial TrialResult::*of);

/// The fit of the thesis's pipeline (4.5): one equilibrium per trial, its mean, and the
/// first `skip` crossings left out.
analysis::ReturnMapFitOptions thesis_fit_options(int skip);

/// The fit reported beside it on the true state: fixed effects (one equilibrium per trial,
/// fitted jointly with A), the first `skip` crossings left out.
analysis::ReturnMapFitOptions true_state_fit_options(int skip);

/// Makes a fresh controller for each trial (nullptr: the servos at zero).
using ControllerFactory = std::function<std::unique_ptr<Controller>()>;

/// The ControllerFactory of no controller: the servos hold zero (the passive robot).
inline std::unique_ptr<Controller> servos_at_zero() { return nullptr; }

/// Trial i of s: its start drawn from Rng(seed, stream + 2i), its environment from stream +
/// 2i + 1 and its sensor log from Rng(splitmix64(seed ^ kSensorLogSeed), stream + 2i), so it
/// depends on nothing else.
TrialResult run_trial(const Params& p, const EnvironmentOptions& o, const TrialSpec& s,
                      const ControllerFactory& make, std::uint64_t seed, std::uint64_t stream,
                      std::size_t i);

/// A trial as a row of numbers, for gathering across ranks (parallel/distributed_map.h), and
/// back: trial_from_row(trial_to_row(t)) equals t exactly.
parallel::Row trial_to_row(const TrialResult& t);
/// Throws std::invalid_argument on a row that trial_to_row did not write.
TrialResult trial_from_row(std::span<const double> row);

/// Runs trials 0..s.trials−1 (run_trial), each rank of `group` its share on `threads` threads,
/// every rank receiving them all; the results are the same at any thread and rank count.
/// `label` names the progress line.
std::vector<TrialResult> run_trials(
    const Params& p, const EnvironmentOptions& o, const TrialSpec& s, const ControllerFactory& make,
    std::uint64_t seed, std::uint64_t stream, int threads, const std::string& label,
    const parallel::AnyProcessGroup& group = parallel::SingleProcess{});

/// The domain of attraction in initial roll (4.5, Fig. 4-10): the robot started at rest from
/// `points` rolls evenly in [0, roll_max], each run for `duration`.
struct DomainOfAttractionSpec {
  double roll_max = 0.6;              // [rad], in (0, 1.2)
  int points = 25;                    // >= 2
  double duration = 20;               // [s], > 5 (the outcome looks at the last 5 s)
  double boundary_tolerance = 0.001;  // outcome_boundary's bracket width [rad], in (0, 0.1)
  int boundary_repeats = 5;           // bisections of each boundary, each in its own stream, >= 1
  int outcome_repeats = 1;            // releases from each sampled roll for the outcomes' shares
                                      // (the first: the starts above), each in its own streams,
                                      // in [1, 50]
};

/// What became of one start: it walked (>= 4 steps with foot clearance, Environment::
/// clear_steps, in the last 5 s), stood (fewer: at most a rocking with both feet on the
/// ground) or fell.
struct RestingStart {
  enum class Outcome { kStands = 0, kWalks = 1, kFalls = 2 };
  double initial_roll = 0;  // [rad]
  Outcome outcome = Outcome::kStands;
  int footfalls = 0;    // transfers of support over the whole run
  int clear_steps = 0;  // of them, steps with foot clearance
  double distance = 0;  // forward [m]
};

/// One start: the robot released at rest from `roll` [rad] and run for `duration` [s] (> 5) in
/// an environment of Rng(seed, stream).
RestingStart release_at_rest(const Params& p, const EnvironmentOptions& o, double roll,
                             double duration, std::uint64_t seed, std::uint64_t stream);

/// Runs every start of `s`, each rank of `group` its share on `threads` threads; start i is
/// release_at_rest with stream + i. Every rank receives every start, the same at any thread and
/// rank count.
std::vector<RestingStart> domain_of_attraction(
    const Params& p, const EnvironmentOptions& o, const DomainOfAttractionSpec& s,
    std::uint64_t seed, std::uint64_t stream, int threads,
    const parallel::AnyProcessGroup& group = parallel::SingleProcess{});

/// The first change of outcome along `starts` (sorted by initial roll) from `from` to `to`:
/// the index of the first start of outcome `to` right after one of outcome `from`, or -1.
int first_change(const std::vector<RestingStart>& starts, RestingStart::Outcome from,
                 RestingStart::Outcome to);

/// The roll at which the outcome of a release at rest changes, between `below` (whose outcome
/// is `below_outcome`) and `above` [rad] (a different one): bisection until the bracket is at
/// most `s.boundary_tolerance` wide, its midpoint returned. The k-th release runs in stream
/// + k. With D(t) on, the outcome near the boundary is random: this is one boundary point of
/// that random process, reproducible from the seed.
double outcome_boundary(const Params& p, const EnvironmentOptions& o,
                        const DomainOfAttractionSpec& s, double below, double above,
                        RestingStart::Outcome below_outcome, std::uint64_t seed,
                        std::uint64_t stream);

}  // namespace gaitlab::models::walker3d
