#include <algorithm>
#include <array>

#include "gaitlab/experiments/experiment.h"
#include "gaitlab/experiments/fig3_2.h"

namespace gaitlab::experiments {
namespace {

// Every experiment gaitlab reproduces, in thesis order. A new capability adds its line here.
constexpr std::array kRegistry{
    Experiment{"fig3-2", "Fig. 3-2", "Return map analysis of the Van der Pol oscillator",
               "fig3-2.py", &run_fig3_2},
};

}  // namespace

std::span<const Experiment> registry() { return kRegistry; }

const Experiment* find_experiment(std::string_view name) {
  const auto it = std::find_if(kRegistry.begin(), kRegistry.end(),
                               [&](const Experiment& e) { return e.name == name; });
  return it == kRegistry.end() ? nullptr : &*it;
}

}  // namespace gaitlab::experiments
