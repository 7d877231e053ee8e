#pragma once
/// The downhill simplex of Nelder & Mead (1965), step for step as NLopt 2.7.1 runs its
/// LN_NELDERMEAD without bounds or tolerances (nldrmd.c: reflection 1, expansion 2, contraction
/// and shrink 1/2, the simplex ordered by cost and then by vertex slot, the contraction inside
/// when the reflected point is no better than the worst), so a search gives the same points and
/// costs as NLopt's (tests/optimization/nelder_mead_test.cc compares them). A NaN cost, which
/// NLopt's tree cannot order, is ordered here by its slot alone.
///
/// Written here rather than called from NLopt because NLopt asks for one point at a time and keeps
/// its simplex to itself: this one names, before each evaluation, the points it may ask for
/// after it, so that a sampled objective can run their scenarios in the slots its own scenarios
/// leave idle (SampledObjective::prefetch), which changes no cost.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace gaitlab::optimization {

/// The points a search may evaluate after the next one, the likeliest first.
using NextCandidates = std::function<void(std::span<const std::vector<double>>)>;

/// Minimises f from x0 with NLopt's initial simplex: x0, then vertex i + 1 the best vertex so far
/// plus step e_i. Evaluates f exactly
/// max_evaluations times unless the simplex collapses first (a step would land on the centroid
/// or on the vertex it replaces, NLopt's XTOL_REACHED). Before each evaluation it calls
/// `candidates` (when set) with the points it may evaluate after that one. Exceptions from f
/// propagate. Throws std::invalid_argument for an empty x0, a budget of 0, or a step too small
/// to move a coordinate of x0 (NLopt's failure).
void nelder_mead(const std::function<double(std::span<const double>)>& f, std::vector<double> x0,
                 double step, std::uint64_t max_evaluations, const NextCandidates& candidates = {});

}  // namespace gaitlab::optimization
