// gaitlab_bench: Google Benchmark's main, with the build recorded in the output's context.
#include <benchmark/benchmark.h>

#include "gaitlab/version.h"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("gaitlab_git", gaitlab::kGitDescribe);
  benchmark::AddCustomContext("gaitlab_compiler", gaitlab::kCompiler);
  benchmark::AddCustomContext("gaitlab_build_type", gaitlab::kBuildType);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
