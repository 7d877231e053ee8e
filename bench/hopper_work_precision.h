#pragma once
// The hopper's work–precision measurement (issue 15), a command of gaitlab_bench (the target
// that links MuJoCo): bench/hopper_work_precision.cc.

namespace gaitlab::bench {

/// `gaitlab_bench hopper-work-precision [--quick] [--csv FILE] [--event-tolerance-equal]`,
/// argv[0] being "hopper-work-precision". Returns the process's exit code.
int hopper_work_precision_main(int argc, char** argv);

}  // namespace gaitlab::bench
