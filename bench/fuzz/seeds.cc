/// gaitlab_fuzz_seeds OUT_DIR: writes the seed inputs of the fuzz targets that no committed file
/// provides, into OUT_DIR/<target>/: a checkpoint of the search checkpoint() reads and one of a
/// Toddler learning session (settings "fuzz"), and an animation.json of a coarse-meshed walker.
/// bench/fuzz/run adds the committed experiment files and data files as the other seeds.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitlab/io/results.h"
#include "gaitlab/models/toddler/learning_session.h"
#include "gaitlab/models/toddler/params.h"
#include "gaitlab/models/toddler/walker.h"
#include "gaitlab/mujoco/animation.h"
#include "gaitlab/optimization/search.h"
#include "targets.h"

namespace fs = std::filesystem;
namespace w3 = gaitlab::models::walker3d;
using namespace gaitlab;

namespace {

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A search of the checkpoint target's settings, stopped after 12 evaluations.
void search_checkpoint(const fs::path& out) {
  optimization::SearchOptions o = fuzz::checkpoint_search_options();
  o.checkpoint = out;
  o.stop_after = 12;
  const auto J = [](std::span<const double> w) { return w[0] * w[0] + 3 * w[1] * w[1]; };
  optimization::minimize(J, fuzz::checkpoint_search_start(), o);
}

/// A learning session of the default parameters, interrupted after 3 trials.
void learning_checkpoint(const fs::path& out) {
  w3::LearningParams p;
  p.interrupt_after_trials = 3;
  control::ToddlerLearner learner(p.learner);
  try {
    w3::learn_seed(p, 1, learner, 1000000, false, {out.string(), "fuzz"}, nullptr);
  } catch (const std::runtime_error&) {
    // interrupted, with the checkpoint written
  }
  if (!fs::exists(out)) throw std::runtime_error("no learning checkpoint was written");
}

/// Half a second of the passive walker with 4 × 4 sole cells, every 0.1 s.
void walker_animation(const fs::path& out) {
  w3::Params p = w3::passive_walker();
  p.mesh_cells_lateral = p.mesh_cells_fore_aft = 4;
  w3::Walker walker(p);
  walker.reset(0.1, 0);
  std::vector<double> times;
  std::vector<std::vector<double>> frames;
  const mjModel* m = walker.model().get();
  for (int k = 0; k <= 5; ++k) {
    if (k > 0) {
      for (int s = 0; s < 100; ++s) walker.step();
    }
    times.push_back(walker.time());
    frames.emplace_back(walker.data()->qpos, walker.data()->qpos + m->nq);
  }
  mujoco::Data scratch(walker.model());
  io::Animation a =
      mujoco::make_animation(m, scratch.get(), times, frames, "passive walker", p.ramp_slope);
  io::Animation::Trace roll{"roll (rad)", {}};
  for (std::size_t k = 0; k < times.size(); ++k) roll.values.push_back(0.01 * k);
  a.traces.push_back(roll);
  io::write_file_atomically(out, a.to_json().dump());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir / "checkpoint");
  fs::create_directories(dir / "animation");
  search_checkpoint(dir / "checkpoint" / "search-checkpoint.json");
  learning_checkpoint(dir / "checkpoint" / "learning-checkpoint.json");
  walker_animation(dir / "animation" / "walker-animation.json");
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) {
      std::printf("%s (%zu bytes)\n", e.path().c_str(), read(e.path()).size());
    }
  }
  return 0;
}
