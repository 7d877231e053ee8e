#include <algorithm>
#include <array>

#include "gaitlab/experiments/experiment.h"
#include "gaitlab/experiments/fig3_2.h"
#include "gaitlab/experiments/fig4_8.h"
#include "gaitlab/experiments/frontal_plane.h"

namespace gaitlab::experiments {
namespace {

// Every experiment gaitlab reproduces, in thesis order. A new capability adds its line here.
constexpr std::array kRegistry{
    Experiment{"fig3-2", "Fig. 3-2", "Return map analysis of the Van der Pol oscillator",
               "fig3-2.py", &run_fig3_2},
    Experiment{"fig4-8", "Fig. 4-8", "Limit cycle of the curved-foot walker on a 0.027 rad slope",
               "fig4-8.py", &run_fig4_8},
    Experiment{"frontal-plane", "Sec. 4.4",
               "Frontal-plane rocking: frequency against Rf, energy lost per impact",
               "frontal-plane.py", &run_frontal_plane},
};

}  // namespace

std::span<const Experiment> registry() { return kRegistry; }

const Experiment* find_experiment(std::string_view name) {
  const auto it = std::find_if(kRegistry.begin(), kRegistry.end(),
                               [&](const Experiment& e) { return e.name == name; });
  return it == kRegistry.end() ? nullptr : &*it;
}

}  // namespace gaitlab::experiments
