#include "gaitlab/models/toddler/stability_trials.h"

#include "gaitlab/io/progress.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/util/random.h"

namespace gaitlab::models::walker3d {

std::vector<TrialResult> run_trials(const Params& p, const EnvironmentOptions& o,
                                    const TrialSpec& s, const ControllerFactory& make,
                                    std::uint64_t seed, std::uint64_t stream, int threads,
                                    const std::string& label) {
  io::Progress progress(label, static_cast<std::size_t>(s.trials));
  return parallel::parallel_map(static_cast<std::size_t>(s.trials), threads, [&](std::size_t i) {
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
    progress.advance();
    return t;
  });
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
                                               std::uint64_t stream, int threads) {
  io::Progress progress("domain of attraction", static_cast<std::size_t>(s.points));
  return parallel::parallel_map(static_cast<std::size_t>(s.points), threads, [&](std::size_t i) {
    const double roll = s.roll_max * static_cast<double>(i) / (s.points - 1);
    const RestingStart r = release_at_rest(p, o, roll, s.duration, seed, stream + i);
    progress.advance();
    return r;
  });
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

}  // namespace gaitlab::models::walker3d
