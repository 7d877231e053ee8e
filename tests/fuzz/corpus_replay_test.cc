// The committed fuzz corpora (bench/fuzz/corpus/<target>/, the regression inputs of every
// finding among them) replayed through the fuzz targets' bodies: each input is accepted or
// refused with the reader's documented error, so nothing escapes.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz/targets.h"

namespace gaitlab::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus_files(std::string_view target) {
  std::vector<fs::path> files;
  const fs::path dir = fs::path(GAITLAB_FUZZ_CORPUS_DIR) / target;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::uint8_t> bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FuzzCorpusReplay : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzCorpusReplay, EveryInputIsAcceptedOrRefusedAsDocumented) {
  const Target& target = GetParam();
  const auto files = corpus_files(target.name);
  ASSERT_FALSE(files.empty()) << "no corpus at " << GAITLAB_FUZZ_CORPUS_DIR << "/" << target.name;
  for (const auto& file : files) {
    const std::vector<std::uint8_t> data = bytes_of(file);
    EXPECT_NO_THROW(target.run(data)) << file;
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzCorpusReplay,
                         ::testing::ValuesIn(targets().begin(), targets().end()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace gaitlab::fuzz
