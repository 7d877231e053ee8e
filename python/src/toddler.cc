/// The cores of gaitlab/Toddler-v0 (ankle set-points in at the control rate, the noisy
/// estimate out) and gaitlab/ToddlerStride-v0 (one step per return-map crossing, as the
/// thesis's learner sees it: 5.4–5.6), both on models::walker3d::Environment::control_step.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>

#include "gaitlab/control/overlapping_tiles.h"
#include "gaitlab/models/toddler/actor_critic.h"
#include "gaitlab/models/toddler/controllers.h"
#include "gaitlab/models/toddler/environment.h"
#include "gaitlab/models/toddler/params.h"
#include "gaitlab/python/bind.h"
#include "module.h"

namespace gaitlab::python {

namespace {

namespace w3 = models::walker3d;

/// The observation of Toddler-v0, 18 components (see kObservationNames).
constexpr int kObservationSize = 18;
const std::array<const char*, kObservationSize> kObservationNames{"roll",
                                                                  "roll_rate",
                                                                  "yaw",
                                                                  "yaw_rate",
                                                                  "left_pitch",
                                                                  "left_pitch_rate",
                                                                  "right_pitch",
                                                                  "right_pitch_rate",
                                                                  "body_pitch",
                                                                  "body_pitch_rate",
                                                                  "left_ankle_roll",
                                                                  "right_ankle_roll",
                                                                  "left_ankle_pitch",
                                                                  "right_ankle_pitch",
                                                                  "left_ankle_roll_rate",
                                                                  "right_ankle_roll_rate",
                                                                  "left_ankle_pitch_rate",
                                                                  "right_ankle_pitch_rate"};

Array observation(const w3::Estimate& e) {
  Array a(kObservationSize);
  double* o = a.mutable_data();
  const double v[] = {e.roll,       e.roll_rate,       e.yaw,         e.yaw_rate,
                      e.left_pitch, e.left_pitch_rate, e.right_pitch, e.right_pitch_rate,
                      e.body_pitch, e.body_pitch_rate};
  std::copy(std::begin(v), std::end(v), o);
  std::copy(e.ankle.begin(), e.ankle.end(), o + 10);
  std::copy(e.ankle_rate.begin(), e.ankle_rate.end(), o + 14);
  return a;
}

/// The robot and loop settings shared by both environments, from keyword arguments: the
/// Toddler of models/toddler/params.h (toddler()) and the EnvironmentOptions defaults, with
/// these names overridable.
struct ToddlerSettings {
  w3::Params robot = w3::toddler();
  w3::EnvironmentOptions loop;
  /// The settings a keyword argument may name, and where each lives.
  using Field = double& (*)(ToddlerSettings&);
  static constexpr std::pair<const char*, Field> kFields[] = {
      {"slope", [](ToddlerSettings& s) -> double& { return s.robot.ramp_slope; }},
      {"sole_friction", [](ToddlerSettings& s) -> double& { return s.robot.sole_friction; }},
      {"timestep", [](ToddlerSettings& s) -> double& { return s.robot.timestep; }},
      {"control_interval", [](ToddlerSettings& s) -> double& { return s.loop.timing.mean; }},
      {"control_interval_spread",
       [](ToddlerSettings& s) -> double& { return s.loop.timing.spread; }},
      {"angle_noise", [](ToddlerSettings& s) -> double& { return s.loop.angle_noise; }},
      {"rate_noise", [](ToddlerSettings& s) -> double& { return s.loop.rate_noise; }},
      {"disturbance_torque",
       [](ToddlerSettings& s) -> double& { return s.loop.disturbance_torque; }},
      {"fall_roll", [](ToddlerSettings& s) -> double& { return s.loop.fall_roll; }},
      {"fall_pitch", [](ToddlerSettings& s) -> double& { return s.loop.fall_pitch; }},
  };
  bool take(const std::string& k, py::handle v) {
    for (const auto& [name, field] : kFields) {
      if (k == name) {
        field(*this) = py::cast<double>(v);
        return true;
      }
    }
    return false;
  }
  py::dict to_dict() const {
    py::dict d;
    ToddlerSettings copy = *this;
    for (const auto& [name, field] : kFields) d[name] = field(copy);
    d["ankle_range"] = robot.ankle_range;
    return d;
  }
};

/// Toddler-v0's core: the environment stepped one control tick at a time.
class ToddlerEnvCore {
 public:
  explicit ToddlerEnvCore(const ToddlerSettings& s)
      : settings_(s), env_(s.robot, s.loop, /*seed=*/0) {}

  /// A new episode from Rng(seed): the robot at `roll`, `roll_rate`, `yaw`, time 0. Returns
  /// the estimate at the first tick.
  Array reset(std::uint64_t seed, double roll, double roll_rate, double yaw) {
    env_.reseed(seed);
    env_.reset(roll, roll_rate, yaw);
    return observation(env_.estimate());
  }

  /// Holds the ankle set-points to the next tick: (estimate, true section crossings in the
  /// tick as (k, 9) rows, fell).
  py::tuple step(py::handle action) {
    const auto a = to_vector<4>(action, "action");
    const std::size_t before = env_.crossings().size();
    w3::Estimate e;
    {
      py::gil_scoped_release release;
      e = env_.control_step({a[0], a[1], a[2], a[3]});
    }
    std::vector<Eigen::VectorXd> rows;
    for (std::size_t i = before; i < env_.crossings().size(); ++i) {
      rows.push_back(env_.crossings()[i].state);
    }
    const int n = settings_.robot.actuated ? 9 : 7;
    return py::make_tuple(observation(e), rows_to_numpy(rows, n), env_.fallen());
  }

  double time() const { return env_.coordinates().time; }
  const ToddlerSettings& settings() const { return settings_; }
  /// True coordinates (for info and tests): forward position and speed, height.
  py::dict truth() const {
    const auto c = env_.coordinates();
    py::dict d;
    d["roll"] = c.roll;
    d["roll_rate"] = c.roll_rate;
    d["forward"] = c.forward;
    d["forward_speed"] = c.forward_speed;
    d["height"] = c.height;
    d["footfalls"] = env_.footfalls();
    d["clear_steps"] = env_.clear_steps();  // steps with foot clearance
    return d;
  }

 private:
  ToddlerSettings settings_;
  w3::Environment env_;
};

/// ToddlerStride-v0's core: a stride is the run from one return-map crossing to the next,
/// detected from the noisy estimate (control::ReturnMapDetector), under the tile policy of the
/// thesis's learner, u_ra = π_w'(θ̂, θ̂̇), u_la = s·π_w'(−θ̂, −θ̂̇) (actor_critic.h), with the
/// weights w' the action holds for the stride.
class ToddlerStrideCore {
 public:
  ToddlerStrideCore(const ToddlerSettings& s, const control::ToddlerActorCriticParams& learner,
                    const control::ReturnMapDetectorParams& detector)
      : env_(s.robot, s.loop, /*seed=*/0),
        learner_(learner),
        tiles_({{-learner.roll_limit, -learner.rate_limit},
                {learner.roll_limit, learner.rate_limit},
                {learner.roll_tiles, learner.rate_tiles},
                learner.tile_overlap}),
        detector_(detector) {
    learner_.validate();
    detector.validate();
  }

  int weights() const { return tiles_.size(); }

  /// A new episode from Rng(seed): the robot upright (θ = 0) rolling at roll_rate; returns the
  /// estimated roll rate, x̂_0.
  double reset(std::uint64_t seed, double roll_rate) {
    env_.reseed(seed);
    env_.reset(0, roll_rate);
    detector_.restart(0);
    estimate_ = env_.estimate();
    return estimate_.roll_rate;
  }

  /// Runs one stride with weights w: dict(outcome 'crossing' | 'fell' | 'halted', rate (x̂ at
  /// the crossing), time, ticks, section (the true 9-dimensional section state, or empty),
  /// active (the tiles the policy used in the stride)).
  py::dict step(py::handle w) {
    const Eigen::VectorXd weights = to_dynamic_vector(w, "action", tiles_.size());
    std::optional<control::Crossing> crossing;
    const std::size_t before = env_.crossings().size();
    active_.assign(static_cast<std::size_t>(tiles_.size()), false);
    bool halted = false;
    int ticks = 0;
    {
      py::gil_scoped_release release;
      while (!env_.fallen()) {
        const double u_ra = policy(weights, estimate_.roll, estimate_.roll_rate);
        const double u_la =
            learner_.mirror_sign * policy(weights, -estimate_.roll, -estimate_.roll_rate);
        estimate_ = env_.control_step(control::ankle_roll_command(u_ra, u_la));
        ++ticks;
        crossing = detector_.feed(estimate_.time, estimate_.roll, estimate_.roll_rate);
        if (crossing) break;
        if (detector_.halted(estimate_.time)) {
          halted = true;
          break;
        }
      }
    }
    py::dict d;
    d["outcome"] = crossing ? "crossing" : (halted ? "halted" : "fell");
    d["rate"] = crossing ? crossing->rate : 0.0;
    d["time"] = crossing ? crossing->time : estimate_.time;
    d["ticks"] = ticks;
    Eigen::VectorXd section;
    if (env_.crossings().size() > before) section = env_.crossings().back().state;
    d["section"] = to_numpy(section);
    py::array_t<bool> active(static_cast<py::ssize_t>(active_.size()));
    for (std::size_t i = 0; i < active_.size(); ++i) active.mutable_at(i) = active_[i];
    d["active"] = active;
    return d;
  }

  double time() const { return env_.coordinates().time; }

 private:
  /// π_w(θ, θ̇): the mean of the active tiles' weights, clamped to ±max_command; marks the
  /// tiles it used (the learner's b_n of eq. 5.11).
  double policy(const Eigen::VectorXd& w, double roll, double rate) {
    const auto a = tiles_.active(std::array<double, 2>{roll, rate});
    double s = 0;
    for (int c = 0; c < a.count; ++c) {
      s += w[a.index[c]];
      active_[static_cast<std::size_t>(a.index[c])] = true;
    }
    return std::clamp(s * a.feature(), -learner_.max_command, learner_.max_command);
  }

  w3::Environment env_;
  control::ToddlerActorCriticParams learner_;
  control::OverlappingTiles<2> tiles_;
  control::ReturnMapDetector detector_;
  w3::Estimate estimate_;
  std::vector<bool> active_;  // tiles the policy used during the current stride
};

ToddlerSettings settings_from(const py::kwargs& kw, const char* name,
                              control::ToddlerActorCriticParams* learner = nullptr,
                              control::ReturnMapDetectorParams* detector = nullptr) {
  ToddlerSettings s;
  for (auto item : kw) {
    const std::string k = py::cast<std::string>(item.first);
    if (s.take(k, item.second)) continue;
    if (learner && k == "desired_rate")
      learner->desired_rate = py::cast<double>(item.second);
    else if (learner && k == "max_command")
      learner->max_command = py::cast<double>(item.second);
    else if (learner && k == "mirror_sign")
      learner->mirror_sign = py::cast<double>(item.second);
    else if (detector && k == "still_time")
      detector->still_time = py::cast<double>(item.second);
    else if (detector && k == "max_step_time") {
      detector->max_step_time = py::cast<double>(item.second);
    } else {
      throw py::type_error(std::string(name) + "() got an unexpected keyword argument '" + k + "'");
    }
  }
  return s;
}

}  // namespace

void init_toddler(py::module_& m) {
  py::class_<ToddlerEnvCore>(m, "ToddlerEnvCore", "The stepping core of Toddler-v0.")
      .def(py::init([](const py::kwargs& kw) {
        return std::make_unique<ToddlerEnvCore>(settings_from(kw, "ToddlerEnvCore"));
      }))
      .def("reset", &ToddlerEnvCore::reset, py::arg("seed"), py::arg("roll"),
           py::arg("roll_rate") = 0.0, py::arg("yaw") = 0.0)
      .def("step", &ToddlerEnvCore::step, py::arg("action"))
      .def_property_readonly("time", &ToddlerEnvCore::time)
      .def_property_readonly("settings",
                             [](const ToddlerEnvCore& e) { return e.settings().to_dict(); })
      .def("truth", &ToddlerEnvCore::truth)
      .def_property_readonly_static("observation_names", [](py::object) {
        py::list l;
        for (const char* n : kObservationNames) l.append(n);
        return py::tuple(l);
      });

  py::class_<ToddlerStrideCore>(m, "ToddlerStrideCore", "The stepping core of ToddlerStride-v0.")
      .def(py::init([](const py::kwargs& kw) {
        control::ToddlerActorCriticParams learner;
        learner.mirror_sign = 1;  // the thesis's u_la = π(−θ, −θ̇), as fig5-4 runs it
        control::ReturnMapDetectorParams detector;
        const ToddlerSettings s = settings_from(kw, "ToddlerStrideCore", &learner, &detector);
        return std::make_unique<ToddlerStrideCore>(s, learner, detector);
      }))
      .def_property_readonly("weights", &ToddlerStrideCore::weights)
      .def("reset", &ToddlerStrideCore::reset, py::arg("seed"), py::arg("roll_rate"))
      .def("step", &ToddlerStrideCore::step, py::arg("w"))
      .def_property_readonly("time", &ToddlerStrideCore::time)
      .def_static("learner_defaults", []() {
        const control::ToddlerActorCriticParams p;
        const control::ReturnMapDetectorParams d;
        const control::ToddlerLearnerParams l;
        py::dict out;
        out["discount"] = p.discount;
        out["policy_rate"] = p.policy_rate;
        out["value_rate"] = p.value_rate;
        out["noise"] = p.noise;
        out["max_command"] = p.max_command;
        out["roll_limit"] = p.roll_limit;
        out["rate_limit"] = p.rate_limit;
        out["roll_tiles"] = p.roll_tiles;
        out["rate_tiles"] = p.rate_tiles;
        out["value_rate_max"] = p.value_rate_max;
        out["value_tiles"] = p.value_tiles;
        out["tile_overlap"] = p.tile_overlap;
        out["still_time"] = d.still_time;
        out["max_step_time"] = d.max_step_time;
        out["fall_cost"] = l.fall_cost;
        out["min_reset_rate"] = l.min_reset_rate;
        out["reset_period"] = l.reset_period;
        return out;
      });
}

}  // namespace gaitlab::python
