#include "gaitlab/models/toddler/stability_trials.h"

#include <stdexcept>

#include "gaitlab/io/progress.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/util/random.h"

namespace gaitlab::models::walker3d {

TrialResult run_trial(const Params& p, const EnvironmentOptions& o, const TrialSpec& s,
                      const ControllerFactory& make, std::uint64_t seed, std::uint64_t stream,
                      std::size_t i) {
  Rng r(seed, stream + 2 * i);
  const double side = r.uniform() < 0.5 ? -1.0 : 1.0;
  const double roll = side * r.uniform(s.roll_min, s.roll_max);
  const double rate = r.uniform(-s.roll_rate_max, s.roll_rate_max);
  Environment env(p, o, seed, stream + 2 * i + 1);
  env.reset(roll, rate);
  auto controller = make();
  SensorLog log(s.sensor, o.angle_noise, o.rate_noise, splitmix64(seed ^ kSensorLogSeed),
                stream + 2 * i);
  TrialResult t;
  t.fell = !env.run(s.duration, controller.get(),
                    [&](const Coordinates& c) { log.observe(c, p.timestep); });
  for (const auto& c : env.crossings()) t.crossings.push_back(c.state);
  t.sensed = log.section_states(p.actuated);
  t.footfalls = env.footfalls();
  t.distance = env.coordinates().forward;
  return t;
}

namespace {

// A Trial in a row: its length, its states' dimension, then the states one after another.
void append(parallel::Row& row, const analysis::Trial& trial) {
  row.push_back(static_cast<double>(trial.size()));
  row.push_back(trial.empty() ? 0.0 : static_cast<double>(trial.front().size()));
  for (const auto& x : trial) row.insert(row.end(), x.data(), x.data() + x.size());
}

analysis::Trial take(std::span<const double> row, std::size_t& at) {
  const auto need = [&](std::size_t k) {
    if (at + k > row.size()) throw std::invalid_argument("trial_from_row: the row is too short");
  };
  need(2);
  const auto count = static_cast<std::size_t>(row[at]);
  const auto dim = static_cast<Eigen::Index>(row[at + 1]);
  at += 2;
  need(count * static_cast<std::size_t>(dim));
  analysis::Trial trial(count);
  for (auto& x : trial) {
    x = Eigen::Map<const Eigen::VectorXd>(row.data() + at, dim);
    at += static_cast<std::size_t>(dim);
  }
  return trial;
}

}  // namespace

parallel::Row trial_to_row(const TrialResult& t) {
  parallel::Row row{t.fell ? 1.0 : 0.0, static_cast<double>(t.footfalls), t.distance};
  append(row, t.crossings);
  append(row, t.sensed);
  return row;
}

TrialResult trial_from_row(std::span<const double> row) {
  if (row.size() < 3) throw std::invalid_argument("trial_from_row: the row is too short");
  TrialResult t;
  t.fell = row[0] != 0;
  t.footfalls = static_cast<int>(row[1]);
  t.distance = row[2];
  std::size_t at = 3;
  t.crossings = take(row, at);
  t.sensed = take(row, at);
  if (at != row.size()) throw std::invalid_argument("trial_from_row: the row is too long");
  return t;
}

std::vector<TrialResult> run_trials(const Params& p, const EnvironmentOptions& o,
                                    const TrialSpec& s, const ControllerFactory& make,
                                    std::uint64_t seed, std::uint64_t stream, int threads,
                                    const std::string& label,
                                    const parallel::AnyProcessGroup& group) {
  const auto n = static_cast<std::size_t>(s.trials);
  io::Progress progress(label, n);
  const auto rows = parallel::distributed_map(
      n, threads,
      [&](std::size_t i) { return trial_to_row(run_trial(p, o, s, make, seed, stream, i)); },
      [&](std::size_t) { progress.advance(); }, group);
  progress.advance(n - progress.done());
  std::vector<TrialResult> trials;
  trials.reserve(n);
  for (const auto& row : rows) trials.push_back(trial_from_row(row));
  return trials;
}

RestingStart release_at_rest(const Params& p, const EnvironmentOptions& o, double roll,
                             double duration, std::uint64_t seed, std::uint64_t stream) {
  RestingStart r;
  r.initial_roll = roll;
  Environment e(p, o, seed, stream);
  e.reset(roll, 0);
  int at_window = -1;
  const bool up = e.run(duration, nullptr, [&](const Coordinates& c) {
    if (at_window < 0 && c.time >= duration - 5) at_window = e.clear_steps();
  });
  const int late_steps = at_window >= 0 ? e.clear_steps() - at_window : 0;
  r.outcome = !up               ? RestingStart::Outcome::kFalls
              : late_steps >= 4 ? RestingStart::Outcome::kWalks
                                : RestingStart::Outcome::kStands;
  r.footfalls = e.footfalls();
  r.clear_steps = e.clear_steps();
  r.distance = e.coordinates().forward;
  return r;
}

std::vector<RestingStart> domain_of_attraction(const Params& p, const EnvironmentOptions& o,
                                               const DomainOfAttractionSpec& s, std::uint64_t seed,
                                               std::uint64_t stream, int threads,
                                               const parallel::AnyProcessGroup& group) {
  const auto n = static_cast<std::size_t>(s.points);
  io::Progress progress("domain of attraction", n);
  const auto rows = parallel::distributed_map(
      n, threads,
      [&](std::size_t i) -> parallel::Row {
        const double roll = s.roll_max * static_cast<double>(i) / (s.points - 1);
        const RestingStart r = release_at_rest(p, o, roll, s.duration, seed, stream + i);
        return {r.initial_roll, static_cast<double>(r.outcome), static_cast<double>(r.footfalls),
                static_cast<double>(r.clear_steps), r.distance};
      },
      [&](std::size_t) { progress.advance(); }, group);
  progress.advance(n - progress.done());
  std::vector<RestingStart> starts(n);
  for (std::size_t i = 0; i < n; ++i) {
    const parallel::Row& row = rows[i];
    starts[i] = {row[0], static_cast<RestingStart::Outcome>(static_cast<int>(row[1])),
                 static_cast<int>(row[2]), static_cast<int>(row[3]), row[4]};
  }
  return starts;
}

int first_change(const std::vector<RestingStart>& starts, RestingStart::Outcome from,
                 RestingStart::Outcome to) {
  for (std::size_t i = 1; i < starts.size(); ++i) {
    if (starts[i - 1].outcome == from && starts[i].outcome == to) return static_cast<int>(i);
  }
  return -1;
}

double outcome_boundary(const Params& p, const EnvironmentOptions& o,
                        const DomainOfAttractionSpec& s, double below, double above,
                        RestingStart::Outcome below_outcome, std::uint64_t seed,
                        std::uint64_t stream) {
  for (std::uint64_t k = 0; above - below > s.boundary_tolerance; ++k) {
    const double mid = 0.5 * (below + above);
    if (release_at_rest(p, o, mid, s.duration, seed, stream + k).outcome == below_outcome) {
      below = mid;
    } else {
      above = mid;
    }
  }
  return 0.5 * (below + above);
}

std::vector<analysis::Trial> fittable_trials(const std::vector<TrialResult>& results, int skip,
                                             analysis::Trial TrialResult::*of) {
  std::vector<analysis::Trial> trials;
  for (const auto& r : results) {
    if (fittable(r.*of, skip)) trials.push_back(r.*of);
  }
  return trials;
}

analysis::ReturnMapFitOptions thesis_fit_options(int skip) {
  analysis::ReturnMapFitOptions o;
  o.skip = skip;
  o.equilibrium = analysis::EquilibriumEstimate::kTrialMean;
  return o;
}

analysis::ReturnMapFitOptions true_state_fit_options(int skip) {
  analysis::ReturnMapFitOptions o;
  o.skip = skip;
  return o;
}

}  // namespace gaitlab::models::walker3d
