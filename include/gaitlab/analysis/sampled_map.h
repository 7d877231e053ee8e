#pragma once
/// The fixed points of a one-dimensional return map known only from samples (x_k, x_{k+1}),
/// e.g. the section roll rate of successive crossings of simulated or logged trials (thesis
/// 4.5, 5.3: the stability of a gait from the crossings it makes). The samples are binned by
/// x_k into equal bins over [lo, hi]; in each bin the mean step d = x_{k+1} − x_k is taken; a
/// fixed point lies where d changes sign between two bins that hold samples with none between
/// them that does (empty bins are skipped), located by linear interpolation between the bins'
/// centres. It is stable when d falls through
/// zero (the map crosses the diagonal with slope below 1 there) and unstable when d rises.
#include <utility>
#include <vector>

namespace gaitlab::analysis {

/// One fixed point of a sampled map.
struct SampledFixedPoint {
  double x = 0;         // where the mean step is zero (linear interpolation)
  bool stable = false;  // the mean step falls through zero as x rises
};

/// The mean step of each bin, and the fixed points between bins.
struct SampledMap {
  std::vector<double> centres;    // of the bins
  std::vector<double> mean_step;  // mean x_{k+1} − x_k of the samples in each bin (NaN: none)
  std::vector<int> samples;       // in each bin
  std::vector<SampledFixedPoint> fixed_points;  // by increasing x
};

/// Bins `pairs` (x_k, x_{k+1}) into `bins` equal bins over [lo, hi] (samples outside are left
/// out) and locates the fixed points as above. Throws std::invalid_argument unless lo < hi and
/// bins >= 2.
SampledMap sampled_map(const std::vector<std::pair<double, double>>& pairs, double lo, double hi,
                       int bins);

}  // namespace gaitlab::analysis
