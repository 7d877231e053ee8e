/// gaitlab.tasks.HopperTask (thesis 6.3–6.4: rollouts and batched costs for policy search from
/// Python) and HopperEnvCore, the stepping of gaitlab/Hopper-v0: a residual (hip torque, leg
/// force) added to Raibert's controller, held over each control interval.
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "gaitlab/models/hopper/task.h"
#include "gaitlab/python/bind.h"
#include "module.h"

namespace gaitlab::python {

namespace {

using experiments::HopperInitialCondition;
using experiments::HopperTask;
using experiments::HopperTaskOptions;

/// Drops from an (n, 3) array of (body_angle, leg_angle, height).
std::vector<HopperInitialCondition> to_drops(py::handle obj) {
  const auto rows = to_batch<3>(obj, "drops");
  std::vector<HopperInitialCondition> out;
  for (const auto& r : rows) out.push_back({r[0], r[1], r[2]});
  return out;
}

py::dict rollout_to_dict(const experiments::HopperRollout& r) {
  py::dict d;
  d["cost"] = r.cost;
  d["duration"] = r.duration;
  d["fell"] = r.fell;
  d["budget_hit"] = r.budget_hit;
  d["steps"] = r.steps;
  return d;
}

/// Weights from an array-like of parameter_count() values, or none (Raibert alone).
std::vector<double> to_weights(const HopperTask& task, py::handle w) {
  if (w.is_none()) return {};
  const Eigen::VectorXd v = to_dynamic_vector(w, "w", static_cast<int>(task.parameter_count()));
  return {v.data(), v.data() + v.size()};
}

/// The Hopper-v0 core: the closed loop u = π_raibert + (τ_scale a_0, 0, F_scale a_1) of the
/// task, the residual a held over each `dt`. The residual is π_w with every weight zero but
/// the output biases, which are a: so a = 0 is Raibert's controller exactly, and the same
/// HopperLoop (events, cost integral, fall) is stepped as in the task's rollouts.
class HopperEnvCore {
 public:
  HopperEnvCore(HopperTaskOptions options, double dt)
      : task_(options), dt_(dt), w_(task_.parameter_count(), 0.0) {
    if (!(dt > 0) || !std::isfinite(dt)) shape_error("dt", "must be > 0");
  }

  /// Starts from drop ic at time 0; returns the plant state.
  Array reset(const HopperInitialCondition& ic) {
    const auto loop = task_.loop(w_);
    x_ = loop.initial(task_.initial_state(ic));
    t_ = 0;
    ended_ = false;
    return to_numpy(x_.plant());
  }

  /// Holds residual (a0, a1) for dt; returns (plant state, cost increment, status): "ok", or
  /// how the episode ended: "fell", or the simulator's status when it stopped otherwise
  /// (e.g. "step-budget-exhausted" under contact chatter; the task's rollouts count those as
  /// budget_hit).
  py::tuple step(double a0, double a1) {
    if (ended_) shape_error("step", "the episode has ended: reset first");
    w_[w_.size() - 2] = a0;
    w_[w_.size() - 1] = a1;
    const auto loop = task_.loop(w_);
    sim::SimulationOptions o = task_.simulation_options();
    o.t_final = t_ + dt_;
    sim::SimulationResult<models::HopperLoop::State> r;
    {
      py::gil_scoped_release release;
      r = sim::simulate(loop, x_, t_, o);
    }
    const double cost = r.x.cost() - x_.cost();
    x_ = r.x;
    t_ = r.t;
    std::string status = "ok";
    if (r.status == sim::Status::kTerminatedByModel) {
      status = "fell";
    } else if (r.status != sim::Status::kReachedFinalTime) {
      status = sim::to_string(r.status);
    }
    ended_ = status != "ok";
    return py::make_tuple(to_numpy(x_.plant()), cost, status);
  }

  double time() const { return t_; }
  const HopperTask& task() const { return task_; }

 private:
  HopperTask task_;
  double dt_;
  std::vector<double> w_;
  models::HopperLoop::State x_;
  double t_ = 0;
  bool ended_ = false;
};

HopperTaskOptions task_options(const py::kwargs& kw) {
  HopperTaskOptions o;
  for (auto item : kw) {
    const std::string k = py::cast<std::string>(item.first);
    const py::handle v = item.second;
    if (k == "horizon")
      o.horizon = py::cast<double>(v);
    else if (k == "tolerance")
      o.tolerance = py::cast<double>(v);
    else if (k == "event_tolerance")
      o.event_tolerance = py::cast<double>(v);
    else if (k == "max_steps")
      o.max_steps = py::cast<std::int64_t>(v);
    else if (k == "drop_height")
      o.drop_height = py::cast<double>(v);
    else if (k == "form") {
      const std::string f = py::cast<std::string>(v);
      if (f == "state_machine")
        o.form = models::RaibertForm::kStateMachine;
      else if (f != "autonomous")
        shape_error("form", "expected 'autonomous' or 'state_machine'");
    } else if (k == "k_x")
      o.gains.k_x = py::cast<double>(v);
    else if (k == "desired_speed")
      o.gains.desired_speed = o.cost.speed = py::cast<double>(v);
    else if (k == "hidden")
      o.network.hidden = py::cast<int>(v);
    else
      throw py::type_error("HopperTask() got an unexpected keyword argument '" + k + "'");
  }
  return o;
}

}  // namespace

void init_hopper(py::module_& m) {
  py::class_<HopperTask>(m, "HopperTask",
                         "The hopper's policy-search task (thesis 6.3–6.4): u = π_raibert + π_w, "
                         "cost C = ∫(α g − 1) dt to a fall or the horizon.")
      .def(py::init([](const py::kwargs& kw) { return HopperTask(task_options(kw)); }),
           "Keyword arguments: horizon, tolerance, event_tolerance, max_steps, drop_height, "
           "form ('autonomous' or 'state_machine'), k_x, desired_speed, hidden.")
      .def_property_readonly("parameter_count", &HopperTask::parameter_count,
                             "Number of weights of π_w (302 for 25 hidden units).")
      .def(
          "sample_drops",
          [](const HopperTask& t, std::size_t n, std::uint64_t seed) {
            const auto ics = t.sample_initial_conditions(n, seed);
            std::vector<Eigen::Vector3d> rows;
            for (const auto& ic : ics) rows.emplace_back(ic.body_angle, ic.leg_angle, ic.height);
            return rows_to_numpy(rows, 3);
          },
          py::arg("n"), py::arg("seed"),
          "n drops of 6.4's distribution as an (n, 3) array (body_angle, leg_angle, height); "
          "drop k depends only on (seed, k).")
      .def(
          "rollout",
          [](const HopperTask& t, py::handle w, py::handle drop) {
            const auto weights = to_weights(t, w);
            const auto d = to_vector<3>(drop, "drop");
            experiments::HopperRollout r;
            {
              py::gil_scoped_release release;
              r = t.rollout(weights, {d[0], d[1], d[2]});
            }
            return rollout_to_dict(r);
          },
          py::arg("w"), py::arg("drop"),
          "One rollout with weights w (None: Raibert alone) from drop (body_angle, leg_angle, "
          "height): dict(cost, duration, fell, budget_hit, steps).")
      .def(
          "trace",
          [](const HopperTask& t, py::handle w, py::handle drop, double interval, double duration) {
            const auto weights = to_weights(t, w);
            const auto d = to_vector<3>(drop, "drop");
            experiments::HopperTrace r;
            {
              py::gil_scoped_release release;
              r = t.trace(weights, {d[0], d[1], d[2]}, interval, duration);
            }
            py::dict out = result_to_dict(r.result);
            out["rollout"] = rollout_to_dict(r.rollout);
            return out;
          },
          py::arg("w"), py::arg("drop"), py::arg("sample_interval") = 0.01,
          py::arg("duration") = 0.0,
          "A rollout with its closed-loop trajectory (15 components: the plant's 11, the cost, "
          "the controller's memory) sampled every sample_interval.")
      .def(
          "cost_batch",
          [](const HopperTask& t, py::handle W, py::handle drops, int threads) {
            const auto n = static_cast<int>(t.parameter_count());
            const Eigen::MatrixXd w = to_matrix(W, "W", -1, n);
            const auto ics = to_drops(drops);
            if (ics.empty()) shape_error("drops", "needs at least one drop");
            const std::size_t M = static_cast<std::size_t>(w.rows()), D = ics.size();
            // Row-major copies: one contiguous weight vector per policy.
            std::vector<std::vector<double>> rows(M);
            for (std::size_t i = 0; i < M; ++i) {
              rows[i].resize(n);
              for (int j = 0; j < n; ++j) rows[i][j] = w(static_cast<Eigen::Index>(i), j);
            }
            std::vector<double> costs(M * D);
            parallel_batch(M * D, threads, [&](std::size_t k) {
              costs[k] = t.rollout(rows[k / D], ics[k % D]).cost;
            });
            Array out(static_cast<py::ssize_t>(M));
            for (std::size_t i = 0; i < M; ++i) {
              double s = 0;
              for (std::size_t k = 0; k < D; ++k) s += costs[i * D + k];  // index order
              out.mutable_at(i) = s / static_cast<double>(D);
            }
            return out;
          },
          py::arg("W"), py::arg("drops"), py::kw_only(), py::arg("threads") = 1,
          "The mean cost over `drops` (n, 3) of each row of W (M, parameter_count), in "
          "parallel: shape (M,), summed in drop order, so bit-identical at any thread count.");

  py::class_<HopperEnvCore>(m, "HopperEnvCore", "The stepping core of gaitlab/Hopper-v0.")
      .def(py::init([](double dt, const py::kwargs& kw) {
             return std::make_unique<HopperEnvCore>(task_options(kw), dt);
           }),
           py::arg("dt"))
      .def(
          "reset",
          [](HopperEnvCore& e, py::handle drop) {
            const auto d = to_vector<3>(drop, "drop");
            return e.reset({d[0], d[1], d[2]});
          },
          py::arg("drop"))
      .def("step", &HopperEnvCore::step, py::arg("torque"), py::arg("force"),
           "Holds the residual (in units of the network's output scales) for dt: (state, "
           "cost increment, status 'ok' | 'fell' | the simulator's status).")
      .def_property_readonly("time", &HopperEnvCore::time)
      .def_property_readonly("horizon",
                             [](const HopperEnvCore& e) { return e.task().options().horizon; })
      .def_property_readonly(
          "torque_scale",
          [](const HopperEnvCore& e) { return e.task().options().network.torque_scale; })
      .def_property_readonly("force_scale", [](const HopperEnvCore& e) {
        return e.task().options().network.force_scale;
      });
}

}  // namespace gaitlab::python
