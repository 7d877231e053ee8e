#include "gaitlab/experiments/fig5_3.h"

#include "gaitlab/experiments/walker_reports.h"
#include "gaitlab/models/toddler/config.h"

namespace gaitlab::experiments {

void run_fig5_3(io::Config& config, RunContext& ctx) {
  control::FeedbackController controller(
      models::walker3d::read_feedback(config.table("controller")));
  record_limit_cycle(config, ctx, controller, "Toddler, feedback controller (Fig. 5-3)");
}

}  // namespace gaitlab::experiments
