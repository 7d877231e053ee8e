#include "gaitlab/sim/simulate.h"

namespace gaitlab::sim {

std::string_view to_string(Status s) {
  switch (s) {
    case Status::kReachedFinalTime:
      return "reached-final-time";
    case Status::kStopConditionMet:
      return "stop-condition-met";
    case Status::kTerminatedByModel:
      return "terminated-by-model";
    case Status::kZenoChatter:
      return "zeno-chatter";
    case Status::kStepSizeUnderflow:
      return "step-size-underflow";
    case Status::kNonFiniteState:
      return "non-finite-state";
    case Status::kEventBudgetExhausted:
      return "event-budget-exhausted";
    case Status::kStepBudgetExhausted:
      return "step-budget-exhausted";
  }
  return "unknown";
}

}  // namespace gaitlab::sim
