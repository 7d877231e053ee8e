/// The libFuzzer entry point of one target (bench/fuzz/targets.h), compiled once per target
/// with GAITLAB_FUZZ_TARGET set to its name (bench/fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>

#include "targets.h"

#ifndef GAITLAB_FUZZ_TARGET
#error "GAITLAB_FUZZ_TARGET must name a target of bench/fuzz/targets.h"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gaitlab::fuzz::GAITLAB_FUZZ_TARGET({data, size});
  return 0;
}
