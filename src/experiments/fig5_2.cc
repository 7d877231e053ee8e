#include "gaitlab/experiments/fig5_2.h"

#include "gaitlab/experiments/walker_reports.h"
#include "gaitlab/models/toddler/config.h"

namespace gaitlab::experiments {

void run_fig5_2(io::Config& config, RunContext& ctx) {
  control::FeedForwardController controller(
      models::walker3d::read_feed_forward(config.table("controller")));
  record_limit_cycle(config, ctx, controller, "Toddler, feed-forward controller (Fig. 5-2)");
}

}  // namespace gaitlab::experiments
