#pragma once
/// Toddler's online actor–critic on the return map (thesis 5.4–5.6; Kimura & Kobayashi 1998).
///
/// The return map is taken where θ_roll = 0 with θ̇_roll > 0; its state x is the roll rate there
/// [rad/s] and the cost is g(x) = ½(x − x_d)² (eq. 5.6). The policy u = π_w(θ, θ̇) = Σ w_i φ_i
/// (5 × 7 overlapping tiles) commands the right ankle roll; the left ankle is its mirror image,
/// u_la = s·π_w(−θ, −θ̇) (s = mirror_sign). The value Ĵ_v(x) = Σ v_i ψ_i(x) (eq. 5.9) has 11
/// tiles in roll rate. During step n (from crossing x_n to crossing x_{n+1}) the policy runs with
/// w' = w + z_n, z_n ~ N(0, σ² I), and b_{i,n} = 1 if φ_i > 0 at any evaluation. At the crossing
/// that ends step n:
///   d_n     = g(x̂_{n+1}) + γ Ĵ_v(x̂_{n+1}) − Ĵ_v(x̂_n)          (5.10, index corrected, see below)
///   e_{i,n} = γ e_{i,n−1} + b_{i,n} z_{i,n}                   (5.11)
///   Δw_i    = −η_w d_n e_{i,n}                                 (5.12)
///   Δv_i    =  η_v d_n ψ_i(x̂_n)                                (5.13)
/// Index correction: the thesis prints d_n = g(x̂_n) + γĴ(x̂_{n+1}) − Ĵ(x̂_n). Its own derivation
/// (5.5) says noise on or after step n is uncorrelated with the cost at x_n, so g(x̂_n) carries no
/// gradient about z_n; the cost that z_n influences is the one at the crossing it produces,
/// g(x̂_{n+1}). Re-deriving the baseline step with Σ_n g(x_{n+1}) e_n − Σ_n Ĵ(x_n) z_n and
/// z_n = e_n − γ e_{n−1} gives exactly d_n above (Ĵ(x) then estimates Σ_{k≥1} γ^{k−1} g(x_k),
/// which is g(x)/(1 − γ) at a fixed point, the initialisation of 5.7). With the printed index
/// and γ = 0 the update would be −η_w (g(x̂_n) − Ĵ(x̂_n)) z_n, which has zero mean: no learning
/// in the thesis's best range γ ∈ [0, 0.2].
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitlab/control/overlapping_tiles.h"
#include "gaitlab/util/random.h"

namespace gaitlab::control {

/// Parameters of the learner; validate() names the first field out of range.
struct ToddlerActorCriticParams {
  double discount = 0.1;        // γ, in [0, 1) (thesis best in [0, 0.2])
  double policy_rate = 1.0;     // η_w (1/σ² of 5.5 absorbed), >= 0
  double value_rate = 0.2;      // η_v, >= 0
  double noise = 0.02;          // σ of the parameter noise z [rad], >= 0
  double desired_rate = 1.0;    // x_d, roll rate on the return map [rad/s]
  double max_command = 0.15;    // |u| limit of the ankle roll command [rad], > 0
  double mirror_sign = -1.0;    // s in u_la = s·π(−θ, −θ̇): ±1
  double roll_limit = 0.2;      // policy tiles span roll in [−roll_limit, roll_limit] [rad]
  double rate_limit = 1.5;      // policy tiles span roll rate in ±rate_limit [rad/s]
  int roll_tiles = 5;           // >= 2
  int rate_tiles = 7;           // >= 2
  double value_rate_max = 2.0;  // value tiles span roll rate in [0, value_rate_max] [rad/s]
  int value_tiles = 11;         // >= 2
  double tile_overlap = 0.75;   // in (0.5, 1]
  std::uint64_t seed = 1;       // z_n is drawn from Rng(seed, kNoiseStream + n)

  /// Throws std::invalid_argument naming the field and its allowed range.
  void validate() const;
};

/// What one update (the end of a step) did.
struct ToddlerUpdate {
  double cost = 0;      // g(x̂_{n+1})
  double td_error = 0;  // d_n
};

/// The actor–critic core: weights, value, eligibility, the current step's noise and activation.
/// It knows nothing of time or the robot; ToddlerLearner feeds it from the state estimate.
class ToddlerActorCritic {
 public:
  static constexpr std::uint64_t kNoiseStream = 0x70dd1e5;

  explicit ToddlerActorCritic(ToddlerActorCriticParams p);

  const ToddlerActorCriticParams& params() const { return p_; }
  const OverlappingTiles<2>& policy_tiles() const { return policy_tiles_; }
  const OverlappingTiles<1>& value_tiles() const { return value_tiles_; }

  /// Sets w = 0, e = 0 and v so that Ĵ_v(x) ≈ g(x)/(1 − γ) (least squares over the value
  /// domain; thesis 5.7). The step counter and noise stream are kept.
  void reset_to_blank_slate();
  /// Sets w = 0 and e = 0 but keeps v (thesis 5.8: learning with the value estimate kept).
  void reset_policy();

  /// g(x) = ½(x − x_d)² (eq. 5.6).
  double cost(double rate) const;
  /// Ĵ_v(x) (eq. 5.9).
  double value(double rate) const;
  /// The deterministic policy π_w(θ, θ̇), unclamped [rad].
  double policy(double roll, double roll_rate) const;

  /// Begins step n at return-map state x̂_n with its noise drawn from the seeded stream.
  void start_step(double rate);
  /// Begins step n with the given noise z (size() == policy weights), e.g. in a hand check.
  void start_step(double rate, std::span<const double> z);
  /// Whether a step is in progress (between start_step and finish_step / end_episode).
  bool in_step() const { return start_.has_value(); }

  /// Ankle roll commands [rad] with w' = w + z_n; marks the activated tiles in b_n. Outside a
  /// step (no noise drawn) it evaluates w alone and marks nothing.
  struct Command {
    double right = 0;
    double left = 0;
  };
  Command act(double roll, double roll_rate);

  /// Ends the current step at x̂_{n+1} (eqs. 5.10–5.13) and, unless `terminal`, starts the next
  /// step there. The step's cost is g(x̂_{n+1}) + `other_cost`: the part of eq. 5.6 over the
  /// section state's other components when the loop measures them (LoopParams::section_cost).
  /// Throws std::logic_error outside a step.
  ToddlerUpdate finish_step(double next_rate, bool terminal = false, double other_cost = 0);
  /// Ends a step with a terminal cost instead of a return-map state (a fall): d = cost − Ĵ(x̂_n).
  ToddlerUpdate finish_step_with_cost(double terminal_cost);
  /// Drops the step in progress without an update and clears e (new trial after a reset).
  void end_episode();

  std::span<const double> w() const { return w_; }
  std::span<const double> v() const { return v_; }
  std::span<const double> eligibility() const { return e_; }
  std::span<const double> noise() const { return z_; }
  /// Overwrites w or v (a learned policy loaded from file, a test's chosen values).
  void set_w(std::span<const double> w);
  void set_v(std::span<const double> v);
  /// Updates made so far (the learning step count n).
  std::int64_t updates() const { return updates_; }

  /// The whole learning state (w, v, e, z, b, the step's start, counters) as JSON whose numbers
  /// round-trip exactly, and back; from_json throws std::runtime_error on a mismatched shape.
  nlohmann::json to_json() const;
  void from_json(const nlohmann::json& j);

 private:
  void mark(const OverlappingTiles<2>::Active& a);
  ToddlerUpdate update(double next_cost, double next_value_discounted);

  ToddlerActorCriticParams p_;
  OverlappingTiles<2> policy_tiles_;
  OverlappingTiles<1> value_tiles_;
  std::vector<double> w_, v_, e_, z_;
  std::vector<unsigned char> b_;
  std::optional<double> start_;  // x̂_n of the step in progress
  std::int64_t updates_ = 0;
  std::int64_t noise_draws_ = 0;
};

/// Return-map crossings (θ_roll = 0 upward, θ̇_roll > 0) and halts, found from a noisy state
/// estimate sampled at irregular times. A crossing needs the roll to have been below
/// −hysteresis since the last one (noise cannot fire it twice); its time and roll rate are
/// interpolated linearly between the two samples that bracket roll = 0.
struct ReturnMapDetectorParams {
  double hysteresis = 0.01;    // [rad], >= 0
  double still_roll = 0.02;    // |θ| below this ...              [rad], > 0
  double still_rate = 0.1;     // ... and |θ̇| below this ...      [rad/s], > 0
  double still_time = 1.0;     // ... for this long is a halt     [s], > 0
  double max_step_time = 4.0;  // no crossing for this long is a halt too [s], > 0
  void validate() const;
};

/// One detected crossing.
struct Crossing {
  double time = 0;  // [s]
  double rate = 0;  // θ̇_roll at θ_roll = 0 [rad/s]
};

/// Stateful crossing and halt detector (see ReturnMapDetectorParams).
class ReturnMapDetector {
 public:
  explicit ReturnMapDetector(ReturnMapDetectorParams p);
  /// Forgets the history (after a reset of the robot at time t).
  void restart(double t);
  /// Feeds one estimate; returns the crossing it completes, if any.
  std::optional<Crossing> feed(double t, double roll, double roll_rate);
  /// Whether the robot has halted by time t (standing still, or no crossing for too long).
  bool halted(double t) const;

  nlohmann::json to_json() const;
  void from_json(const nlohmann::json& j);

 private:
  ReturnMapDetectorParams p_;
  bool have_prev_ = false, armed_ = false;
  double prev_t_ = 0, prev_roll_ = 0, prev_rate_ = 0;
  double last_moving_ = 0, last_crossing_ = 0;
};

/// The exploration controller's choice of reset states (thesis 5.6): a histogram of visited
/// return-map roll rates over [0, rate_max]; a new initial rate is drawn with bin k chosen with
/// probability ∝ 1/(1 + count_k) (the least visited is the most likely), uniform within it.
class ExplorationResets {
 public:
  /// bins >= 1, rate_max > 0; draws come from Rng(seed, kResetStream + reset index).
  ExplorationResets(int bins, double rate_max, std::uint64_t seed);
  static constexpr std::uint64_t kResetStream = 0xe5e7000000ULL;

  void record(double rate);
  double choose();
  std::span<const std::int64_t> counts() const { return counts_; }
  double rate_max() const { return rate_max_; }

  nlohmann::json to_json() const;
  void from_json(const nlohmann::json& j);

 private:
  std::vector<std::int64_t> counts_;
  double rate_max_;
  std::uint64_t seed_;
  std::int64_t draws_ = 0;
};

/// Parameters of the online learner around the core.
struct ToddlerLearnerParams {
  ToddlerActorCriticParams learner;
  ReturnMapDetectorParams detector;
  double reset_period = 10.0;   // a reset is requested at the first crossing after this [s], > 0
  double fall_cost = 2.0;       // terminal cost of a fall, >= 0
  int visit_bins = 10;          // exploration histogram bins over [0, learner.value_rate_max]
  double min_reset_rate = 0.2;  // lowest initial roll rate a reset asks for [rad/s], >= 0
  bool learn = true;            // false: run the policy w alone, no noise, no updates
  void validate() const;
};

/// Toddler's learning controller as an online component: it sees only (t, θ̂, θ̂̇) at whatever
/// times the control loop runs, returns ankle roll commands, and asks for a reset of the robot
/// (to θ = 0 with a chosen roll rate) when it halts, falls, or has run reset_period seconds.
/// The same object could be fed by a physical robot's estimator.
class ToddlerLearner {
 public:
  explicit ToddlerLearner(ToddlerLearnerParams p);

  /// What one control tick produced.
  struct Tick {
    ToddlerActorCritic::Command command;
    std::optional<Crossing> crossing;     // a return-map point completed on this tick
    std::optional<ToddlerUpdate> update;  // the learning update it triggered
    std::optional<double> reset_rate;     // a reset is requested: the initial roll rate
  };

  /// Starts a trial after the robot was put at θ = 0 with estimated roll rate `rate` at time t.
  void start_trial(double t, double rate);
  /// One control tick with the current estimate. After a reset request, ticks return zero
  /// commands until start_trial. `other_cost` is added to the cost of a step this tick ends
  /// (see ToddlerActorCritic::finish_step).
  Tick tick(double t, double roll, double roll_rate, double other_cost = 0);
  /// The robot fell (the environment's fall detector): a terminal update and a reset request.
  Tick fallen(double t);
  /// The reset the learner would ask for now (used for the very first trial): a draw of the
  /// exploration histogram, at least min_reset_rate.
  double choose_reset() { return reset_rate(); }

  ToddlerActorCritic& core() { return core_; }
  const ToddlerActorCritic& core() const { return core_; }
  const ExplorationResets& resets() const { return resets_; }
  std::int64_t crossings() const { return crossings_; }
  bool waiting_for_reset() const { return waiting_; }

  /// Everything needed to continue bit-identically (core, detector, histogram, timers).
  nlohmann::json to_json() const;
  void from_json(const nlohmann::json& j);
  /// Atomic checkpoint file (io::write_file_atomically) and its reader; load() throws
  /// io::InputError naming the file when it cannot be read or is malformed.
  void save(const std::string& path) const;
  void load(const std::string& path);

 private:
  double reset_rate();

  ToddlerLearnerParams p_;
  ToddlerActorCritic core_;
  ReturnMapDetector detector_;
  ExplorationResets resets_;
  double trial_start_ = 0;
  bool waiting_ = true;
  std::int64_t crossings_ = 0;
};

}  // namespace gaitlab::control
