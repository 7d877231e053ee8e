#include "gaitlab/models/compass_gait/step_value_iteration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "gaitlab/parallel/distributed_map.h"

namespace gaitlab::models {
namespace {

control::StateGrid<3> grid_about(const Eigen::Vector3d& gait, const StepValueIterationOptions& o) {
  std::array<control::GridAxis, 3> axes;
  for (int k = 0; k < 3; ++k) {
    axes[k] = {gait[k] - o.half_width[k], gait[k] + o.half_width[k], o.points, false};
  }
  return control::StateGrid<3>(axes);
}

// One backup's data: the successor's stencil, or none (terminal), and the stage cost.
struct Backup {
  control::Stencil<8> stencil{};
  double cost = 0;
  bool terminal = true;
};

}  // namespace

double StepValueIteration::backup(const Eigen::Vector3d& next, double u) const {
  const Eigen::Vector3d z = (next - gait).cwiseQuotient(options.half_width);
  if (!(z.cwiseAbs().maxCoeff() <= 1)) return options.fall_cost;
  double u_max = 0;
  for (double a : actions) u_max = std::max(u_max, std::abs(a));
  const double du = u_max > 0 ? u / u_max : 0.0;
  const auto st = grid.multilinear(next);
  double j = 0;
  for (int k = 0; k < 8; ++k) j += st.weight[k] * value[static_cast<std::size_t>(st.index[k])];
  return z.squaredNorm() + options.action_weight * du * du + options.discount * j;
}

StepPolicy StepValueIteration::policy() const {
  // Shared, not copied: the policy is copied with every copy of its controller.
  return [self = std::make_shared<const StepValueIteration>(*this)](const Eigen::Vector3d& s) {
    double best = std::numeric_limits<double>::infinity(), best_u = 0;
    for (std::size_t a = 0; a < self->actions.size(); ++a) {
      const auto r = self->maps[a](Eigen::Vector4d(s[0], s[1], s[2], 0));
      const double u = self->actions[a];
      const double q = r.returned ? self->backup(r.next.head<3>(), u) : self->options.fall_cost;
      const bool tie = std::abs(q - best) <= 1e-12 * std::max(1.0, std::abs(q));
      if ((q < best && !tie) || (tie && std::abs(u) < std::abs(best_u))) {
        best = std::min(best, q);
        best_u = u;
      }
    }
    return best_u;
  };
}

StepValueIteration solve_step_value_iteration(const CompassGait& robot,
                                              const OscillatorSwingController::Params& p,
                                              const CompassGaitActuators& actuators,
                                              const sim::SimulationOptions& options,
                                              const Eigen::Vector3d& gait,
                                              const StepValueIterationOptions& vi,
                                              const parallel::AnyProcessGroup& group) {
  const auto fail = [](const std::string& field, const std::string& range) {
    throw std::invalid_argument("solve_step_value_iteration: " + field +
                                " is out of range; allowed " + range);
  };
  if (!(vi.half_width.array() > 0).all() || !vi.half_width.allFinite())
    fail("half_width", "(0, inf)");
  if (vi.actions.empty()) fail("actions", "a non-empty list");
  if (!(vi.action_weight >= 0)) fail("action_weight", "[0, inf)");
  if (!(vi.fall_cost > 0)) fail("fall_cost", "(0, inf)");
  if (!(vi.discount > 0 && vi.discount < 1)) fail("discount", "(0, 1)");
  if (!(vi.tolerance > 0)) fail("tolerance", "(0, inf)");
  if (vi.max_sweeps < 1) fail("max_sweeps", "[1, inf)");

  StepValueIteration out{grid_about(gait, vi)};
  out.gait = gait;
  out.actions = vi.actions;
  out.options = vi;
  double u_max = 0;
  for (double u : vi.actions) u_max = std::max(u_max, std::abs(u));
  const std::size_t nodes = static_cast<std::size_t>(out.grid.size());
  const std::size_t na = vi.actions.size();
  for (double u : vi.actions) {
    out.maps.push_back(held_parameter_map(robot, p, actuators, options, u));
  }
  const auto& maps = out.maps;

  // One node's successors under every action, as a row for the ranks: per action the cost,
  // whether it is terminal, and the stencil's 8 indices and 8 weights.
  constexpr std::size_t kWidth = 2 + 2 * 8;
  const auto node_row = [&](std::size_t i) {
    const Eigen::Vector3d s = out.grid.template node<Eigen::Vector3d>(static_cast<std::int32_t>(i));
    parallel::Row row(na * kWidth, 0.0);
    for (std::size_t a = 0; a < na; ++a) {
      double* b = row.data() + a * kWidth;
      b[0] = vi.fall_cost;
      b[1] = 1;
      const auto r = maps[a](Eigen::Vector4d(s[0], s[1], s[2], 0));
      if (!r.returned) continue;
      const Eigen::Vector3d next = r.next.head<3>();
      const Eigen::Vector3d z = (next - gait).cwiseQuotient(vi.half_width);
      if (z.cwiseAbs().maxCoeff() > 1) continue;  // left the grid: lost, as a fall
      const double du = u_max > 0 ? vi.actions[a] / u_max : 0.0;
      b[0] = z.squaredNorm() + vi.action_weight * du * du;
      b[1] = 0;
      const auto stencil = out.grid.multilinear(next);
      for (int k = 0; k < 8; ++k) {
        b[2 + k] = stencil.index[k];
        b[10 + k] = stencil.weight[k];
      }
    }
    return row;
  };
  const auto rows = parallel::distributed_map(
      nodes, vi.threads, node_row, [](std::size_t) {}, group);
  std::vector<std::vector<Backup>> table(nodes, std::vector<Backup>(na));
  for (std::size_t i = 0; i < nodes; ++i) {
    for (std::size_t a = 0; a < na; ++a) {
      const double* b = rows[i].data() + a * kWidth;
      Backup& backup = table[i][a];
      backup.cost = b[0];
      backup.terminal = b[1] != 0;
      for (int k = 0; k < 8; ++k) {
        backup.stencil.index[k] = static_cast<std::int32_t>(b[2 + k]);
        backup.stencil.weight[k] = b[10 + k];
      }
    }
  }
  out.successors = static_cast<long long>(nodes * na);
  for (const auto& row : table) {
    for (const auto& b : row) out.terminal += b.terminal ? 1 : 0;
  }

  out.value.assign(nodes, 0.0);
  out.greedy.assign(nodes, 0);
  std::vector<double> next(nodes);
  for (out.sweeps = 1; out.sweeps <= vi.max_sweeps; ++out.sweeps) {
    double change = 0;
    for (std::size_t i = 0; i < nodes; ++i) {
      double best = std::numeric_limits<double>::infinity();
      int best_a = 0;
      for (std::size_t a = 0; a < na; ++a) {
        const Backup& b = table[i][a];
        double q = b.cost;
        if (!b.terminal) {
          double j = 0;
          for (int k = 0; k < 8; ++k) j += b.stencil.weight[k] * out.value[b.stencil.index[k]];
          q += vi.discount * j;
        }
        // Ties (e.g. every action falls) go to the smallest |u|.
        const bool tie = std::abs(q - best) <= 1e-12 * std::max(1.0, std::abs(q));
        if ((q < best && !tie) ||
            (tie &&
             std::abs(vi.actions[a]) < std::abs(vi.actions[static_cast<std::size_t>(best_a)]))) {
          best = std::min(best, q);
          best_a = static_cast<int>(a);
        }
      }
      next[i] = best;
      out.greedy[i] = best_a;
      change = std::max(change, std::abs(best - out.value[i]));
    }
    out.value.swap(next);
    if (change <= vi.tolerance) {
      out.converged = true;
      break;
    }
  }
  out.sweeps = std::min(out.sweeps, vi.max_sweeps);
  return out;
}

}  // namespace gaitlab::models
