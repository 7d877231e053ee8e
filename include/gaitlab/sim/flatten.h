#pragma once
/// GAITLAB_FLATTEN: `[[gnu::flatten]]` on an integrator's step attempt, so that the model's
/// derivative is inlined into it (dopri5.h says why). Sanitized builds (CMake's
/// GAITLAB_SANITIZE defines GAITLAB_NO_FLATTEN) leave it out: GCC took over 25 minutes to
/// instrument one translation unit's flattened steps with ASan and UBSan.
#ifdef GAITLAB_NO_FLATTEN
#define GAITLAB_FLATTEN
#else
#define GAITLAB_FLATTEN [[gnu::flatten]]
#endif
