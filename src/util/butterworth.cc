#include "gaitlab/util/butterworth.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gaitlab {

std::vector<double> butterworth_filtfilt(std::vector<double> x, double cutoff, double rate) {
  if (!(cutoff > 0 && cutoff < rate / 2)) {
    throw std::invalid_argument("butterworth_filtfilt: cutoff must be in (0, rate/2)");
  }
  const double w0 = 2 * std::numbers::pi * cutoff / rate;
  for (double q :
       {1 / (2 * std::cos(std::numbers::pi / 8)), 1 / (2 * std::cos(3 * std::numbers::pi / 8))}) {
    const double alpha = std::sin(w0) / (2 * q), c = std::cos(w0), a0 = 1 + alpha;
    const double b0 = (1 - c) / 2 / a0, b1 = (1 - c) / a0, b2 = b0;
    const double a1 = -2 * c / a0, a2 = (1 - alpha) / a0;
    for (int pass = 0; pass < 2; ++pass) {
      double x1 = x.empty() ? 0 : x.front(), x2 = x1, y1 = x1, y2 = x1;
      for (double& v : x) {
        const double y = b0 * v + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
        x2 = x1;
        x1 = v;
        y2 = y1;
        y1 = y;
        v = y;
      }
      std::reverse(x.begin(), x.end());
    }
  }
  return x;
}

}  // namespace gaitlab
