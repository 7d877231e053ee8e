// gaitlab_bench: Google Benchmark's main, with the build recorded in the output's context;
// `gaitlab_bench hopper-work-precision ...` runs the hopper's work–precision table instead
// (hopper_work_precision.cc, in this binary because it links MuJoCo).
#include <benchmark/benchmark.h>

#include <cstring>

#include "gaitlab/version.h"
#include "hopper_work_precision.h"

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "hopper-work-precision") == 0) {
    return gaitlab::bench::hopper_work_precision_main(argc - 1, argv + 1);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("gaitlab_git", gaitlab::kGitDescribe);
  benchmark::AddCustomContext("gaitlab_compiler", gaitlab::kCompiler);
  benchmark::AddCustomContext("gaitlab_build_type", gaitlab::kBuildType);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
