#pragma once
/// Where a rank other than 0 of an MPI job writes its results, which are discarded (rank 0
/// alone writes the run's folder).
#include <filesystem>

namespace gaitlab::io {

/// The run folder of rank `rank` (>= 1) of an MPI job whose results go to `destination`:
/// `TMP/gaitlab-rank<rank>-<16 hex digits>`, the digits the FNV-1a hash of the destination's
/// absolute, normalised path. It is the same for every run into the same destination, so that
/// the next such run's RunWriter removes the staging folder of a rank that was killed (as it
/// does rank 0's beside the destination). Throws std::invalid_argument when `rank` < 1.
std::filesystem::path rank_scratch_folder(const std::filesystem::path& destination, int rank);

}  // namespace gaitlab::io
