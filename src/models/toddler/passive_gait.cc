#include "gaitlab/models/toddler/passive_gait.h"

#include <stdexcept>

#include "gaitlab/models/toddler/environment.h"

namespace gaitlab::models::walker3d {

PassiveGait measure_passive_start(const Params& p, const PassiveGaitSpec& s, double roll) {
  if (!(s.window > 0 && s.window < s.duration)) {
    throw std::invalid_argument("measure_passive_gait: need 0 < window < duration");
  }
  EnvironmentOptions quiet;
  quiet.angle_noise = 0;
  quiet.rate_noise = 0;
  quiet.disturbance_torque = 0;
  Environment env(p, quiet, 1);
  env.reset(roll);
  PassiveGait r;
  r.starts = 1;
  if (!env.run(s.duration - s.window, nullptr)) {
    r.fell = 1;
    return r;
  }
  const int footfalls = env.footfalls();
  const double forward = env.coordinates().forward;
  const std::size_t first = env.crossings().size();
  if (!env.run(s.window, nullptr)) {
    r.fell = 1;
    return r;
  }
  const int steps = env.footfalls() - footfalls;
  const auto& x = env.crossings();
  if (steps < 4 || x.size() < first + 2) return r;
  r.walked = 1;
  r.step_length = (env.coordinates().forward - forward) / steps;
  const double span = x.back().at.time - x[first].at.time;
  r.frequency = static_cast<double>(x.size() - first - 1) / span;
  double sum = 0;
  for (std::size_t k = first; k < x.size(); ++k) sum += x[k].at.roll_rate;
  r.section_roll_rate = sum / static_cast<double>(x.size() - first);
  return r;
}

parallel::Row passive_start_to_row(const PassiveGait& g) {
  return {double(g.walked), double(g.fell), g.frequency, g.step_length, g.section_roll_rate};
}

PassiveGait passive_start_from_row(std::span<const double> row) {
  if (row.size() != 5) throw std::invalid_argument("passive_start_from_row: not 5 numbers");
  return {.starts = 1,
          .walked = static_cast<int>(row[0]),
          .fell = static_cast<int>(row[1]),
          .frequency = row[2],
          .step_length = row[3],
          .section_roll_rate = row[4]};
}

PassiveGait measure_passive_gait(const Params& p, const PassiveGaitSpec& s, int threads,
                                 const parallel::AnyProcessGroup& group) {
  if (s.initial_rolls.empty()) throw std::invalid_argument("measure_passive_gait: no start");
  const auto rows = parallel::distributed_map(
      s.initial_rolls.size(), threads,
      [&](std::size_t i) {
        return passive_start_to_row(measure_passive_start(p, s, s.initial_rolls[i]));
      },
      [](std::size_t) {}, group);
  std::vector<PassiveGait> runs;
  for (const auto& row : rows) runs.push_back(passive_start_from_row(row));
  return combine_passive_starts(runs);
}

PassiveGait combine_passive_starts(std::span<const PassiveGait> runs) {
  PassiveGait g;
  g.starts = static_cast<int>(runs.size());
  for (const PassiveGait& r : runs) {
    g.fell += r.fell;
    if (!r.walked) continue;
    ++g.walked;
    g.frequency += r.frequency;
    g.step_length += r.step_length;
    g.section_roll_rate += r.section_roll_rate;
  }
  if (g.walked > 0) {
    g.frequency /= g.walked;
    g.step_length /= g.walked;
    g.section_roll_rate /= g.walked;
  }
  return g;
}

}  // namespace gaitlab::models::walker3d
