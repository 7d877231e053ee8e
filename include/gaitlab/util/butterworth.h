#pragma once
/// Zero-phase low-pass filtering of a uniformly sampled signal, as the thesis filters Fig. 4-10
/// (4.5: a 4th-order Butterworth at 8 Hz on 100 Hz data). Written here: two biquads, where
/// Debian's DSP libraries would add a dependency for one filter.
#include <vector>

namespace gaitlab {

/// The 4th-order Butterworth low-pass with cutoff `cutoff` [Hz] at sample rate `rate` [Hz]
/// (two RBJ biquads with the Butterworth Q's), run forward and backward (zero phase, the
/// magnitude response squared). Each pass starts at rest on its first sample, so a constant
/// signal is returned unchanged. Requires 0 < cutoff < rate / 2.
std::vector<double> butterworth_filtfilt(std::vector<double> x, double cutoff, double rate);

}  // namespace gaitlab
