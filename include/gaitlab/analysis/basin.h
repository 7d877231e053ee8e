#pragma once
/// Basins of attraction (thesis Figs. 4-4, 6-4): sweep a grid of initial conditions, classify
/// each by its outcome, in parallel. The result is the same at any thread count.
#include <cmath>
#include <cstddef>
#include <map>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "gaitlab/analysis/return_map.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/parallel/process_group.h"

namespace gaitlab::analysis {

/// Evenly spaced values lo, ..., hi (count >= 1; count == 1 gives lo).
struct GridAxis {
  double lo = 0;
  double hi = 1;
  int count = 1;
  double at(int i) const { return count == 1 ? lo : lo + (hi - lo) * i / (count - 1); }
};

/// A rectangular grid of initial conditions; points are numbered row-major (the last axis
/// varies fastest).
struct Grid {
  std::vector<GridAxis> axes;

  std::size_t size() const {
    std::size_t n = 1;
    for (const auto& a : axes) n *= static_cast<std::size_t>(a.count);
    return axes.empty() ? 0 : n;
  }
  /// The coordinates of point `flat` (0 <= flat < size()).
  Eigen::VectorXd point(std::size_t flat) const {
    Eigen::VectorXd p(static_cast<Eigen::Index>(axes.size()));
    for (std::size_t k = axes.size(); k-- > 0;) {
      const auto c = static_cast<std::size_t>(axes[k].count);
      p[static_cast<Eigen::Index>(k)] = axes[k].at(static_cast<int>(flat % c));
      flat /= c;
    }
    return p;
  }
};

/// Outcome labels shared by classifiers; attractors are numbered from 0.
inline constexpr int kDidNotReturn = -1;  // the trajectory left the section for good (a fall)
inline constexpr int kUndecided = -2;     // no attractor reached within the iteration budget

/// The labels of a sweep, one per grid point, with counts per label.
struct BasinResult {
  Grid grid;
  std::vector<int> labels;

  std::map<int, std::size_t> counts() const {
    std::map<int, std::size_t> c;
    for (int l : labels) ++c[l];
    return c;
  }
  double fraction(int label) const {
    if (labels.empty()) return 0;
    const auto c = counts();
    const auto it = c.find(label);
    return it == c.end() ? 0.0 : static_cast<double>(it->second) / labels.size();
  }
};

/// Classifies every grid point with classify(const Eigen::VectorXd&) -> int on `threads`
/// threads; on_done(k) is called (from worker threads) after each chunk of k points.
///
/// With a process group of several ranks (parallel/process_group.h; MpiWorld across machines)
/// each rank classifies its block of the points in SpreadOrder, so each samples the whole grid
/// and a basin whose cost varies across the grid does not leave one rank waiting on the other,
/// and every rank receives all the labels; on_done counts the other ranks' points once, after
/// the gather. The labels do not depend on the thread or rank count.
template <class Classify, class OnDone = void (*)(std::size_t),
          parallel::ProcessGroup Group = parallel::SingleProcess>
BasinResult basin_sweep(
    const Grid& grid, Classify&& classify, int threads, OnDone on_done = [](std::size_t) {},
    const Group& group = {}) {
  constexpr std::size_t kChunk = 64;
  const std::size_t n = grid.size();
  const bool alone = group.size() == 1;
  const parallel::Block mine = parallel::block_of(n, group.rank(), group.size());
  const parallel::SpreadOrder order(alone ? 0 : n);
  const auto item = [&](std::size_t position) { return alone ? position : order[position]; };
  std::vector<int> labels(mine.size());
  const std::size_t chunks = (mine.size() + kChunk - 1) / kChunk;
  parallel::parallel_for(chunks, threads, [&](std::size_t c) {
    const std::size_t end = std::min(mine.size(), (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i) {
      labels[i] = classify(grid.point(item(mine.begin + i)));
    }
    on_done(end - c * kChunk);
  });
  if (alone) return {grid, std::move(labels)};
  const std::vector<int> by_position = group.all_gather(std::span<const int>(labels), n);
  BasinResult result{grid, std::vector<int>(n)};
  for (std::size_t j = 0; j < n; ++j) result.labels[order[j]] = by_position[j];
  if (n > mine.size()) on_done(n - mine.size());
  return result;
}

/// Label of c under iteration of `map`: the index of the first fixed point within `tolerance`
/// (max-norm) of an iterate, kDidNotReturn when the map fails, kUndecided after
/// max_iterations.
template <ReturnMapLike Map>
int classify_by_iteration(const Map& map, typename Map::Coords c,
                          std::span<const typename Map::Coords> fixed_points, int max_iterations,
                          double tolerance) {
  for (int n = 0; n <= max_iterations; ++n) {
    for (std::size_t k = 0; k < fixed_points.size(); ++k) {
      if ((c - fixed_points[k]).cwiseAbs().maxCoeff() <= tolerance) return static_cast<int>(k);
    }
    if (n == max_iterations) break;
    const auto r = map(c);
    if (!r.returned) return kDidNotReturn;
    c = r.next;
  }
  return kUndecided;
}

}  // namespace gaitlab::analysis
