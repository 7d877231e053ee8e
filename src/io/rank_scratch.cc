#include "gaitlab/io/rank_scratch.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "gaitlab/util/fnv1a.h"

namespace gaitlab::io {

std::filesystem::path rank_scratch_folder(const std::filesystem::path& destination, int rank) {
  if (rank < 1) {
    throw std::invalid_argument("rank_scratch_folder: rank " + std::to_string(rank) +
                                " writes the run's own folder (need rank >= 1)");
  }
  std::filesystem::path where = std::filesystem::absolute(destination).lexically_normal();
  if (!where.has_filename()) where = where.parent_path();  // "out/run/" is "out/run"
  char digits[17];
  std::snprintf(digits, sizeof digits, "%016llx",
                static_cast<unsigned long long>(util::fnv1a(where.string())));
  return std::filesystem::temp_directory_path() /
         ("gaitlab-rank" + std::to_string(rank) + "-" + digits);
}

}  // namespace gaitlab::io
