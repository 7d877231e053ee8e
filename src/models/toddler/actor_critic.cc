#include "gaitlab/models/toddler/actor_critic.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <Eigen/Dense>

#include "gaitlab/io/json_numbers.h"
#include "gaitlab/io/results.h"

namespace gaitlab::control {

namespace {

void require(bool ok, const char* field, const char* range) {
  if (!ok) throw std::invalid_argument(std::string(field) + " must be " + range);
}

OverlappingTiles<2>::Params policy_grid(const ToddlerActorCriticParams& p) {
  return {{-p.roll_limit, -p.rate_limit},
          {p.roll_limit, p.rate_limit},
          {p.roll_tiles, p.rate_tiles},
          p.tile_overlap};
}

OverlappingTiles<1>::Params value_grid(const ToddlerActorCriticParams& p) {
  return {{0.0}, {p.value_rate_max}, {p.value_tiles}, p.tile_overlap};
}

template <class T>
std::vector<T> read_vector(const nlohmann::json& j, const char* key, std::size_t size) {
  std::vector<T> out;
  if constexpr (std::is_integral_v<T>) {
    out = io::json_integers<T>(j.at(key), key);
  } else {
    out = j.at(key).get<std::vector<T>>();
  }
  if (out.size() != size) {
    throw std::runtime_error(std::string("checkpoint: '") + key + "' has " +
                             std::to_string(out.size()) + " entries, expected " +
                             std::to_string(size));
  }
  return out;
}

}  // namespace

void ToddlerActorCriticParams::validate() const {
  require(discount >= 0 && discount < 1, "discount", "in [0, 1)");
  require(policy_rate >= 0, "policy_rate", ">= 0");
  require(value_rate >= 0, "value_rate", ">= 0");
  require(noise >= 0, "noise", ">= 0");
  require(std::isfinite(desired_rate), "desired_rate", "finite");
  require(max_command > 0, "max_command", "> 0");
  require(mirror_sign == 1.0 || mirror_sign == -1.0, "mirror_sign", "1 or -1");
  require(roll_limit > 0, "roll_limit", "> 0");
  require(rate_limit > 0, "rate_limit", "> 0");
  require(roll_tiles >= 2, "roll_tiles", ">= 2");
  require(rate_tiles >= 2, "rate_tiles", ">= 2");
  require(value_rate_max > 0, "value_rate_max", "> 0");
  require(value_tiles >= 2, "value_tiles", ">= 2");
  require(tile_overlap > 0.5 && tile_overlap <= 1.0, "tile_overlap", "in (0.5, 1]");
}

ToddlerActorCritic::ToddlerActorCritic(ToddlerActorCriticParams p)
    : p_((p.validate(), p)), policy_tiles_(policy_grid(p_)), value_tiles_(value_grid(p_)) {
  const auto n = static_cast<std::size_t>(policy_tiles_.size());
  w_.assign(n, 0.0);
  e_.assign(n, 0.0);
  z_.assign(n, 0.0);
  b_.assign(n, 0);
  v_.assign(static_cast<std::size_t>(value_tiles_.size()), 0.0);
  reset_to_blank_slate();
}

void ToddlerActorCritic::reset_to_blank_slate() {
  reset_policy();
  // Ĵ_v ≈ g/(1 − γ) in the least-squares sense over a fine sample of the value domain: with
  // overlapping normalised tiles no single weight sets Ĵ at a point, so v solves Φ v ≈ target.
  const int samples = 40 * value_tiles_.size();
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(samples, value_tiles_.size());
  Eigen::VectorXd target(samples);
  for (int k = 0; k < samples; ++k) {
    const double x = p_.value_rate_max * k / (samples - 1);
    const auto a = value_tiles_.active(std::array<double, 1>{x});
    for (int c = 0; c < a.count; ++c) phi(k, a.index[c]) = a.feature();
    target(k) = cost(x) / (1 - p_.discount);
  }
  const Eigen::VectorXd v = phi.colPivHouseholderQr().solve(target);
  for (int i = 0; i < value_tiles_.size(); ++i) v_[i] = v(i);
}

void ToddlerActorCritic::reset_policy() {
  std::fill(w_.begin(), w_.end(), 0.0);
  std::fill(e_.begin(), e_.end(), 0.0);
  std::fill(z_.begin(), z_.end(), 0.0);
  std::fill(b_.begin(), b_.end(), 0);
  start_.reset();
}

double ToddlerActorCritic::cost(double rate) const {
  const double err = rate - p_.desired_rate;
  return 0.5 * err * err;
}

double ToddlerActorCritic::value(double rate) const {
  return value_tiles_.value(v_, std::array<double, 1>{rate});
}

double ToddlerActorCritic::policy(double roll, double roll_rate) const {
  return policy_tiles_.value(w_, std::array<double, 2>{roll, roll_rate});
}

void ToddlerActorCritic::start_step(double rate) {
  Rng rng(p_.seed, kNoiseStream + static_cast<std::uint64_t>(noise_draws_));
  ++noise_draws_;
  for (double& zi : z_) zi = p_.noise * rng.normal();
  start_ = rate;
  std::fill(b_.begin(), b_.end(), 0);
}

void ToddlerActorCritic::start_step(double rate, std::span<const double> z) {
  if (z.size() != z_.size()) throw std::invalid_argument("start_step: z has the wrong size");
  std::copy(z.begin(), z.end(), z_.begin());
  start_ = rate;
  std::fill(b_.begin(), b_.end(), 0);
}

void ToddlerActorCritic::mark(const OverlappingTiles<2>::Active& a) {
  for (int c = 0; c < a.count; ++c) b_[a.index[c]] = 1;
}

ToddlerActorCritic::Command ToddlerActorCritic::act(double roll, double roll_rate) {
  const bool noisy = in_step();
  auto evaluate = [&](double th, double thd) {
    const auto a = policy_tiles_.active(std::array<double, 2>{th, thd});
    double s = 0;
    for (int c = 0; c < a.count; ++c) s += w_[a.index[c]] + (noisy ? z_[a.index[c]] : 0.0);
    if (noisy) mark(a);
    return std::clamp(s * a.feature(), -p_.max_command, p_.max_command);
  };
  Command u;
  u.right = evaluate(roll, roll_rate);
  u.left = p_.mirror_sign * evaluate(-roll, -roll_rate);
  return u;
}

ToddlerUpdate ToddlerActorCritic::update(double next_cost, double next_value_discounted) {
  if (!start_) throw std::logic_error("ToddlerActorCritic: no step in progress");
  const double x = *start_;
  ToddlerUpdate r;
  r.cost = next_cost;
  r.td_error = next_cost + next_value_discounted - value(x);  // (5.10)
  for (std::size_t i = 0; i < w_.size(); ++i) {
    e_[i] = p_.discount * e_[i] + (b_[i] ? z_[i] : 0.0);  // (5.11)
    w_[i] -= p_.policy_rate * r.td_error * e_[i];         // (5.12)
  }
  const auto a = value_tiles_.active(std::array<double, 1>{x});
  for (int c = 0; c < a.count; ++c) {
    v_[a.index[c]] += p_.value_rate * r.td_error * a.feature();  // (5.13)
  }
  ++updates_;
  start_.reset();
  return r;
}

ToddlerUpdate ToddlerActorCritic::finish_step(double next_rate, bool terminal, double other_cost) {
  const ToddlerUpdate r = update(cost(next_rate) + other_cost, p_.discount * value(next_rate));
  if (terminal) {
    end_episode();
  } else {
    start_step(next_rate);
  }
  return r;
}

ToddlerUpdate ToddlerActorCritic::finish_step_with_cost(double terminal_cost) {
  const ToddlerUpdate r = update(terminal_cost, 0.0);
  end_episode();
  return r;
}

void ToddlerActorCritic::end_episode() {
  std::fill(e_.begin(), e_.end(), 0.0);
  std::fill(b_.begin(), b_.end(), 0);
  start_.reset();
}

void ToddlerActorCritic::set_w(std::span<const double> w) {
  if (w.size() != w_.size()) throw std::invalid_argument("set_w: wrong number of weights");
  std::copy(w.begin(), w.end(), w_.begin());
}

void ToddlerActorCritic::set_v(std::span<const double> v) {
  if (v.size() != v_.size()) throw std::invalid_argument("set_v: wrong number of weights");
  std::copy(v.begin(), v.end(), v_.begin());
}

nlohmann::json ToddlerActorCritic::to_json() const {
  nlohmann::json j;
  j["w"] = w_;
  j["v"] = v_;
  j["e"] = e_;
  j["z"] = z_;
  j["b"] = b_;
  j["step_start"] = start_ ? nlohmann::json(*start_) : nlohmann::json();
  j["updates"] = updates_;
  j["noise_draws"] = noise_draws_;
  return j;
}

void ToddlerActorCritic::from_json(const nlohmann::json& j) {
  w_ = read_vector<double>(j, "w", w_.size());
  v_ = read_vector<double>(j, "v", v_.size());
  e_ = read_vector<double>(j, "e", e_.size());
  z_ = read_vector<double>(j, "z", z_.size());
  b_ = read_vector<unsigned char>(j, "b", b_.size());
  start_.reset();
  if (!j.at("step_start").is_null()) start_ = j.at("step_start").get<double>();
  updates_ = io::json_integer<std::int64_t>(j.at("updates"), "updates");
  noise_draws_ = io::json_integer<std::int64_t>(j.at("noise_draws"), "noise_draws");
}

void ReturnMapDetectorParams::validate() const {
  require(hysteresis >= 0, "hysteresis", ">= 0");
  require(still_roll > 0, "still_roll", "> 0");
  require(still_rate > 0, "still_rate", "> 0");
  require(still_time > 0, "still_time", "> 0");
  require(max_step_time > 0, "max_step_time", "> 0");
}

ReturnMapDetector::ReturnMapDetector(ReturnMapDetectorParams p) : p_((p.validate(), p)) {}

void ReturnMapDetector::restart(double t) {
  have_prev_ = false;
  armed_ = false;
  last_moving_ = t;
  last_crossing_ = t;
}

std::optional<Crossing> ReturnMapDetector::feed(double t, double roll, double roll_rate) {
  if (std::abs(roll) >= p_.still_roll || std::abs(roll_rate) >= p_.still_rate) last_moving_ = t;
  std::optional<Crossing> out;
  if (have_prev_ && armed_ && prev_roll_ < 0 && roll >= 0) {
    // Linear interpolation between the bracketing samples (the loop interval varies).
    const double s = -prev_roll_ / (roll - prev_roll_);
    out = Crossing{prev_t_ + s * (t - prev_t_), prev_rate_ + s * (roll_rate - prev_rate_)};
    armed_ = false;
    last_crossing_ = t;
  }
  if (roll < -p_.hysteresis) armed_ = true;
  have_prev_ = true;
  prev_t_ = t;
  prev_roll_ = roll;
  prev_rate_ = roll_rate;
  return out;
}

bool ReturnMapDetector::halted(double t) const {
  return t - last_moving_ >= p_.still_time || t - last_crossing_ >= p_.max_step_time;
}

nlohmann::json ReturnMapDetector::to_json() const {
  return {
      {"have_prev", have_prev_},        {"armed", armed_},         {"prev_t", prev_t_},
      {"prev_roll", prev_roll_},        {"prev_rate", prev_rate_}, {"last_moving", last_moving_},
      {"last_crossing", last_crossing_}};
}

void ReturnMapDetector::from_json(const nlohmann::json& j) {
  have_prev_ = j.at("have_prev").get<bool>();
  armed_ = j.at("armed").get<bool>();
  prev_t_ = j.at("prev_t").get<double>();
  prev_roll_ = j.at("prev_roll").get<double>();
  prev_rate_ = j.at("prev_rate").get<double>();
  last_moving_ = j.at("last_moving").get<double>();
  last_crossing_ = j.at("last_crossing").get<double>();
}

ExplorationResets::ExplorationResets(int bins, double rate_max, std::uint64_t seed)
    : rate_max_(rate_max), seed_(seed) {
  require(bins >= 1, "visit_bins", ">= 1");
  require(rate_max > 0, "value_rate_max", "> 0");
  counts_.assign(static_cast<std::size_t>(bins), 0);
}

void ExplorationResets::record(double rate) {
  const int n = static_cast<int>(counts_.size());
  const int k = std::clamp(static_cast<int>(std::floor(rate / rate_max_ * n)), 0, n - 1);
  ++counts_[k];
}

double ExplorationResets::choose() {
  Rng rng(seed_, kResetStream + static_cast<std::uint64_t>(draws_));
  ++draws_;
  double total = 0;
  for (auto c : counts_) total += 1.0 / (1.0 + static_cast<double>(c));
  double pick = rng.uniform() * total;
  std::size_t k = 0;
  for (; k + 1 < counts_.size(); ++k) {
    pick -= 1.0 / (1.0 + static_cast<double>(counts_[k]));
    if (pick < 0) break;
  }
  const double width = rate_max_ / static_cast<double>(counts_.size());
  return (static_cast<double>(k) + rng.uniform()) * width;
}

nlohmann::json ExplorationResets::to_json() const {
  return {{"counts", counts_}, {"draws", draws_}};
}

void ExplorationResets::from_json(const nlohmann::json& j) {
  counts_ = read_vector<std::int64_t>(j, "counts", counts_.size());
  draws_ = io::json_integer<std::int64_t>(j.at("draws"), "draws");
}

void ToddlerLearnerParams::validate() const {
  learner.validate();
  detector.validate();
  require(reset_period > 0, "reset_period", "> 0");
  require(fall_cost >= 0, "fall_cost", ">= 0");
  require(visit_bins >= 1, "visit_bins", ">= 1");
  require(min_reset_rate >= 0 && min_reset_rate < learner.value_rate_max, "min_reset_rate",
          "in [0, value_rate_max)");
}

ToddlerLearner::ToddlerLearner(ToddlerLearnerParams p)
    : p_((p.validate(), p)),
      core_(p_.learner),
      detector_(p_.detector),
      resets_(p_.visit_bins, p_.learner.value_rate_max, p_.learner.seed) {}

double ToddlerLearner::reset_rate() { return std::max(resets_.choose(), p_.min_reset_rate); }

void ToddlerLearner::start_trial(double t, double rate) {
  waiting_ = false;
  trial_start_ = t;
  detector_.restart(t);
  core_.end_episode();
  if (p_.learn) core_.start_step(rate);
}

ToddlerLearner::Tick ToddlerLearner::tick(double t, double roll, double roll_rate,
                                          double other_cost) {
  Tick out;
  if (waiting_) return out;
  out.command = core_.act(roll, roll_rate);
  out.crossing = detector_.feed(t, roll, roll_rate);
  const bool period_over = t - trial_start_ >= p_.reset_period;
  if (out.crossing) {
    ++crossings_;
    resets_.record(out.crossing->rate);
    if (core_.in_step()) {
      out.update = core_.finish_step(out.crossing->rate, period_over, other_cost);
    }
    if (period_over) {
      waiting_ = true;
      out.reset_rate = reset_rate();
    }
  } else if (detector_.halted(t)) {
    // A halt is the standing fixed point of the return map, roll rate 0 (thesis Fig. 5-7).
    if (core_.in_step()) out.update = core_.finish_step(0.0, /*terminal=*/true);
    waiting_ = true;
    out.reset_rate = reset_rate();
  }
  return out;
}

ToddlerLearner::Tick ToddlerLearner::fallen(double /*t*/) {
  Tick out;
  if (core_.in_step()) out.update = core_.finish_step_with_cost(p_.fall_cost);
  core_.end_episode();
  waiting_ = true;
  out.reset_rate = reset_rate();
  return out;
}

nlohmann::json ToddlerLearner::to_json() const {
  nlohmann::json j;
  j["format"] = "gaitlab-toddler-learner-1";
  j["core"] = core_.to_json();
  j["detector"] = detector_.to_json();
  j["resets"] = resets_.to_json();
  j["trial_start"] = trial_start_;
  j["waiting"] = waiting_;
  j["crossings"] = crossings_;
  return j;
}

void ToddlerLearner::from_json(const nlohmann::json& j) {
  if (j.value("format", std::string()) != "gaitlab-toddler-learner-1") {
    throw std::runtime_error("checkpoint: not a gaitlab-toddler-learner-1 file");
  }
  core_.from_json(j.at("core"));
  detector_.from_json(j.at("detector"));
  resets_.from_json(j.at("resets"));
  trial_start_ = j.at("trial_start").get<double>();
  waiting_ = j.at("waiting").get<bool>();
  crossings_ = io::json_integer<std::int64_t>(j.at("crossings"), "crossings");
}

void ToddlerLearner::save(const std::string& path) const {
  io::write_file_atomically(path, to_json().dump(1));
}

void ToddlerLearner::load(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw io::InputError("checkpoint " + path + ": cannot read (" + std::strerror(errno) + ")");
  std::stringstream s;
  s << in.rdbuf();
  try {
    from_json(nlohmann::json::parse(s.str()));
  } catch (const std::exception& e) {
    throw io::InputError("checkpoint " + path + ": " + e.what());
  }
}

}  // namespace gaitlab::control
