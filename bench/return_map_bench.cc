// gaitlab's Van der Pol return map (thesis 3.4) against the peers in bench/peers/: the same
// problem (vdp_setup.h), tolerance 1e-10 for the integration and for the crossing.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <benchmark/benchmark.h>

#include "gaitlab/analysis/poincare_section.h"
#include "gaitlab/analysis/return_map.h"
#include "gaitlab/models/van_der_pol/van_der_pol.h"
#include "gaitlab/sim/simulate.h"
#include "peers/odeint_vdp.h"
#include "vdp_setup.h"

namespace gaitlab::bench {
namespace {

using models::VanDerPol;
using State = VanDerPol::State;
using Section = analysis::HyperplaneSection<State>;
using Coords = Section::Coords;

sim::SimulationOptions vdp_options(sim::Method method = sim::Method::kDormandPrince45) {
  sim::SimulationOptions o;
  o.integrator.method = method;
  o.t_final = kMaxReturnTime;
  o.integrator.rtol = kTolerance;
  o.integrator.atol = kTolerance;
  o.events.time_tolerance = kTolerance;
  return o;
}

const Section kSection{0, 0.0, sim::Crossing::kRising};

// r(v0) through analysis::ReturnMap (no event log, no samples): what fixed points, basins and
// learners call; with the given integration method.
void vdp_return_map(benchmark::State& state, sim::Method method) {
  const analysis::ReturnMap map(VanDerPol({kMu}), kSection, vdp_options(method));

  // Outside the timed loop: the same starts through the peer, so the comparison is of equal
  // answers. The counters carry both values at the fixed point and the largest difference.
  double max_diff = 0, steps = 0, evals = 0;
  const sim::SimulationOptions o = map.options();
  for (double v0 : kStarts) {
    const auto ours = map(Coords(v0));
    const OdeintReturn peer = odeint_vdp_return(kMu, v0, kTolerance);
    max_diff =
        std::max(max_diff, ours.returned ? std::abs(ours.next[0] - peer.velocity) : INFINITY);
    const auto run = sim::simulate(
        map.model(), kSection.lift(Coords(v0)), 0.0, o,
        sim::SurfaceStop{[](double, const State& x) { return x[0]; }, sim::Crossing::kRising, 1});
    steps += run.steps + run.rejected_steps;
    evals += run.derivative_evaluations;
  }
  if (!(max_diff < 1e-6)) state.SkipWithError("gaitlab and Odeint disagree by more than 1e-6");

  for (auto _ : state) {
    for (double v0 : kStarts) {
      auto r = map(Coords(v0));
      benchmark::DoNotOptimize(r);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kStarts.size()));
  const double n = kStarts.size();
  state.counters["return_velocity"] = map(Coords(kStarts[kFixedPointStart])).next[0];
  state.counters["odeint_return_velocity"] =
      odeint_vdp_return(kMu, kStarts[kFixedPointStart], kTolerance).velocity;
  state.counters["max_abs_diff_vs_odeint"] = max_diff;
  state.counters["steps_per_return"] = steps / n;  // attempted: accepted + rejected
  state.counters["rhs_evals_per_return"] = evals / n;
}

// DP5, the default method.
void BM_GaitlabVdpReturnMap(benchmark::State& state) {
  vdp_return_map(state, sim::Method::kDormandPrince45);
}
BENCHMARK(BM_GaitlabVdpReturnMap)->Repetitions(5)->ReportAggregatesOnly(true);

// The Taylor method (sim/taylor.h) from the model's jet: rhs_evals_per_return counts each jet
// and each step's end-point derivative as one evaluation.
void BM_GaitlabVdpReturnMapTaylor(benchmark::State& state) {
  vdp_return_map(state, sim::Method::kTaylor);
}
BENCHMARK(BM_GaitlabVdpReturnMapTaylor)->Repetitions(5)->ReportAggregatesOnly(true);

// The same return through sim::simulate with a SurfaceStop and the event log kept
// (record_events = true): the crossing is located to 1e-10 and logged with its state.
void BM_GaitlabVdpReturnMapWithEventLog(benchmark::State& state) {
  const VanDerPol vdp({kMu});
  sim::SimulationOptions o = vdp_options();
  o.record_events = true;
  const auto stop =
      sim::SurfaceStop{[](double, const State& x) { return x[0]; }, sim::Crossing::kRising, 1};
  double logged = 0;
  for (auto _ : state) {
    for (double v0 : kStarts) {
      auto r = sim::simulate(vdp, State(0.0, v0), 0.0, o, stop);
      logged += static_cast<double>(r.events.size());
      benchmark::DoNotOptimize(r);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kStarts.size()));
  const auto r = sim::simulate(vdp, State(0.0, kStarts[kFixedPointStart]), 0.0, o, stop);
  state.counters["return_velocity"] = r.events.empty() ? NAN : r.events.back().after[1];
  state.counters["events_logged_per_return"] =
      logged / static_cast<double>(state.iterations() * kStarts.size());
}
BENCHMARK(BM_GaitlabVdpReturnMapWithEventLog)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace gaitlab::bench
