#include <algorithm>
#include <array>

#include "gaitlab/experiments/cart_pole_lqr.h"
#include "gaitlab/experiments/compass_gait_atlas.h"
#include "gaitlab/experiments/compass_gait_control.h"
#include "gaitlab/experiments/experiment.h"
#include "gaitlab/experiments/fig2_1.h"
#include "gaitlab/experiments/fig2_2.h"
#include "gaitlab/experiments/fig2_3.h"
#include "gaitlab/experiments/fig3_2.h"
#include "gaitlab/experiments/fig4_10.h"
#include "gaitlab/experiments/fig4_3.h"
#include "gaitlab/experiments/fig4_4.h"
#include "gaitlab/experiments/fig4_6.h"
#include "gaitlab/experiments/fig4_8.h"
#include "gaitlab/experiments/fig5_2.h"
#include "gaitlab/experiments/fig5_3.h"
#include "gaitlab/experiments/fig5_4.h"
#include "gaitlab/experiments/fig6_2.h"
#include "gaitlab/experiments/fig6_3.h"
#include "gaitlab/experiments/fig6_4.h"
#include "gaitlab/experiments/frontal_plane.h"
#include "gaitlab/experiments/hopper_search.h"
#include "gaitlab/experiments/table5_7.h"
#include "gaitlab/experiments/toddler_adaptation.h"
#include "gaitlab/experiments/toddler_calibrate.h"
#include "gaitlab/experiments/toddler_sensitivity.h"

namespace gaitlab::experiments {
namespace {

// Every experiment gaitlab reproduces, in thesis order. A new capability adds its line here.
constexpr std::array kRegistry{
    Experiment{"fig2-1", "Fig. 2-1", "Value iteration vs discounted LQR on the double integrator",
               "fig2_1", &run_fig2_1},
    Experiment{"fig2-2", "Fig. 2-2", "An optimal limit cycle of the double integrator", "fig2_2",
               &run_fig2_2},
    Experiment{"fig2-3", "Fig. 2-3", "Value iteration on the torque-limited pendulum", "fig2_3",
               &run_fig2_3},
    Experiment{"cart-pole-lqr", "Sec. 2.2", "LQR balancing the cart-pole (beyond the thesis)",
               "cart_pole_lqr", &run_cart_pole_lqr},
    Experiment{"fig3-2", "Fig. 3-2", "Return map analysis of the Van der Pol oscillator", "fig3_2",
               &run_fig3_2},
    Experiment{"fig4-3", "Fig. 4-3", "Limit cycle trajectory of the rimless wheel", "fig4_3",
               &run_fig4_3, true},
    Experiment{"fig4-4", "Fig. 4-4",
               "Return map, fixed points, basins and bifurcation of the rimless wheel", "fig4_4",
               &run_fig4_4},
    Experiment{"fig4-6", "Fig. 4-6",
               "Compass gait limit cycle, fixed point, basin slice and period-doubling diagram",
               "fig4_6", &run_fig4_6, true},
    Experiment{"compass-gait-atlas", "Sec. 7.2",
               "Compass gait bifurcation atlas: gait families, period-doubling cascade and flip "
               "curves in slope, mass ratio and length ratio (beyond the thesis)",
               "compass_gait_atlas", &run_compass_gait_atlas, true},
    Experiment{"compass-gait-control", "Sec. 7.2",
               "Actively controlled compass gait: oscillator synchronization with a contraction "
               "check, against step-to-step LQR, value iteration and the passive gait (beyond "
               "the thesis)",
               "compass_gait_control", &run_compass_gait_control},
    Experiment{"fig4-8", "Fig. 4-8", "Limit cycle of the curved-foot walker on a 0.027 rad slope",
               "fig4_8", &run_fig4_8, true},
    Experiment{"frontal-plane", "Sec. 4.4",
               "Frontal-plane rocking: frequency against Rf, energy lost per impact",
               "frontal_plane", &run_frontal_plane},
    Experiment{"fig4-10", "Fig. 4-10",
               "The 3D passive walker in MuJoCo: traces, roll limit cycle, return-map "
               "eigenvalues, domain of attraction",
               "fig4_10", &run_fig4_10, true},
    Experiment{"toddler-calibrate", "Secs. 4.5, 5.1",
               "Toddler calibrated to the thesis's measurements, stage 1: geometry and masses "
               "against the passive gait (0.8 Hz, 6.5 cm, x_d) and ψ (beyond the thesis)",
               "toddler_calibrate", &run_toddler_calibrate},
    Experiment{"fig5-2", "Fig. 5-2", "Toddler's limit cycle under the feed-forward controller",
               "fig5_2", &run_fig5_2, true},
    Experiment{"fig5-3", "Fig. 5-3", "Toddler's limit cycle under the feedback controller",
               "fig5_3", &run_fig5_3, true},
    Experiment{"fig5-4", "Figs. 5-4 to 5-7",
               "Toddler learns to walk: learning curve, roll from standing, learned policy, "
               "return maps, steps to converge over seeds",
               "fig5_4", &run_fig5_4},
    Experiment{"table5-7", "Table 5.7",
               "Return-map eigenvalues of Toddler: passive, feed-forward, feedback (and learned)",
               "table5_7", &run_table5_7, true},
    Experiment{"toddler-adaptation", "Sec. 5.7-5.8",
               "A learned Toddler policy under a mid-run change of slope or sole friction; "
               "learning again with the value estimate kept",
               "toddler_adaptation", &run_toddler_adaptation},
    Experiment{"toddler-sensitivity", "Sec. 5.6",
               "Which physical property makes walking hard to learn: Toddler's learning time "
               "against each calibrated loss and servo parameter (beyond the thesis)",
               "toddler_sensitivity", &run_toddler_sensitivity},
    Experiment{"fig6-2", "Fig. 6-2",
               "Raibert's hopper controller falls from a large body angle; its steady gait",
               "fig6_2", &run_fig6_2, true},
    Experiment{"hopper-search", "Sec. 6.4",
               "Policy search for the hopper: simplex vs CMA-ES vs SPSA-Adam on one budget",
               "hopper_search", &run_hopper_search},
    Experiment{"fig6-3", "Fig. 6-3",
               "The augmented hopper controller from the start where Raibert's falls", "fig6_3",
               &run_fig6_3, true},
    Experiment{"fig6-4", "Fig. 6-4",
               "Regions of stability of the Raibert and the augmented hopper controllers", "fig6_4",
               &run_fig6_4},
};

}  // namespace

std::span<const Experiment> registry() { return kRegistry; }

const Experiment* find_experiment(std::string_view name) {
  const auto it = std::find_if(kRegistry.begin(), kRegistry.end(),
                               [&](const Experiment& e) { return e.name == name; });
  return it == kRegistry.end() ? nullptr : &*it;
}

}  // namespace gaitlab::experiments
