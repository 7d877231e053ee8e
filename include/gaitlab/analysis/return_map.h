#pragma once
/// The numerical return map x[n+1] = r(x[n]) of any simulated model through a Poincaré
/// section (thesis 3.4), in the section's coordinates.
#include <utility>
#include <vector>

#include "gaitlab/analysis/poincare_section.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::analysis {

/// One application of a return map: whether the trajectory came back to the section, where,
/// and after how long. `status` says why not, when it did not (a fall, a time-out, ...).
template <int K>
struct MapResult {
  bool returned = false;
  Eigen::Matrix<double, K, 1> next = Eigen::Matrix<double, K, 1>::Zero();
  double period = 0;  // time from the start to the return [time]
  sim::Status status = sim::Status::kReachedFinalTime;
};

/// A return map: anything callable as map(Coords) -> MapResult<K>. Fixed points, basins and
/// learners are written against this, so analytic maps (e.g. the rimless wheel's) fit too.
template <class Map>
concept ReturnMapLike = requires(const Map& m, const typename Map::Coords& c) {
  typename Map::Coords;
  { m(c) } -> std::convertible_to<MapResult<Map::Coords::RowsAtCompileTime>>;
};

/// The return map of model M through section S, simulated with `options` (options.t_final is
/// the longest time allowed for one return). Copyable and thread-safe to call concurrently.
template <sim::ContinuousModel M, Section<typename M::State> S>
class ReturnMap {
 public:
  using Model = M;
  using State = typename M::State;
  using Coords = typename S::Coords;
  static constexpr int kDim = Coords::RowsAtCompileTime;

  ReturnMap(M model, S section, sim::SimulationOptions options)
      : model_(std::move(model)), section_(std::move(section)), options_(options) {
    options_.sampling = sim::Sampling::kNone;
    options_.record_events = false;
  }

  /// r(c): lift c onto the section, simulate to the next crossing, project back.
  MapResult<kDim> operator()(const Coords& c) const { return from_state(section_.lift(c)); }

  /// The map applied to a full state (not necessarily on the section): the first crossing.
  MapResult<kDim> from_state(const State& x0) const {
    const auto run = simulate_once(x0, options_);
    MapResult<kDim> r;
    r.status = run.status;
    r.period = run.t;
    r.returned = run.status == sim::Status::kStopConditionMet;
    if (r.returned) r.next = section_.project(run.x);
    return r;
  }

  /// One return from c with the trajectory sampled every `interval` (for plots).
  sim::SimulationResult<State> trajectory(const Coords& c, double interval) const {
    sim::SimulationOptions o = options_;
    o.sampling = sim::Sampling::kInterval;
    o.sample_interval = interval;
    o.record_events = true;
    return simulate_once(section_.lift(c), o);
  }

  const M& model() const { return model_; }
  const S& section() const { return section_; }
  const sim::SimulationOptions& options() const { return options_; }

 private:
  sim::SimulationResult<State> simulate_once(const State& x0,
                                             const sim::SimulationOptions& o) const {
    if constexpr (S::kKind == SectionKind::kSurface) {
      const S& sec = section_;
      auto surface = [&sec](double t, const State& x) { return sec.value(t, x); };
      return sim::simulate(model_, x0, 0.0, o,
                           sim::SurfaceStop<decltype(surface)>{surface, sec.direction, 1});
    } else {
      return sim::simulate(model_, x0, 0.0, o, sim::GuardStop{section_.guard, 1});
    }
  }

  M model_;
  S section_;
  sim::SimulationOptions options_;
};

/// Iterates a map n times from c0; stops early when the trajectory does not return. The
/// result starts with c0 (so it has at most n + 1 points).
template <ReturnMapLike Map>
std::vector<typename Map::Coords> iterate(const Map& map, const typename Map::Coords& c0, int n) {
  std::vector<typename Map::Coords> points{c0};
  points.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i < n; ++i) {
    const auto r = map(points.back());
    if (!r.returned) break;
    points.push_back(r.next);
  }
  return points;
}

}  // namespace gaitlab::analysis
