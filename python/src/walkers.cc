/// The compass gait with a hip torque, for gaitlab/CompassGait-v0: CompassGaitHipTorque (the
/// model) and CompassGaitEnvCore (its stepping at the control interval).
#include <array>
#include <cmath>

#include "gaitlab/models/compass_gait/compass_gait.h"
#include "gaitlab/python/bind.h"
#include "module.h"

namespace gaitlab::python {

namespace {

using models::CompassGait;

/// The compass gait of models/compass_gait (thesis 4.2) with a torque τ [N m] at the hip,
/// acting on the swing leg and, reacting, on the stance leg: generalised forces
/// Q = (−τ, +τ) on (θst, θsw), so its power is τ(θ̇sw − θ̇st) and τ > 0 swings the leg forward.
/// With H(q) q̈ = rhs(q, q̇) the passive equations of the header, q̈ = q̈_passive + H⁻¹Q,
///   H = [(m_h + m)l² + ma²   −mlb c;  −mlb c   mb²],  c = cos(θst − θsw).
/// Guards and resets are the passive model's (the impact is instantaneous: τ is finite).
struct CompassGaitHipTorque {
  using State = CompassGait::State;
  static constexpr std::array<sim::Crossing, 2> kGuardDirections = CompassGait::kGuardDirections;

  CompassGait gait;
  double torque = 0;  // τ [N m]

  State derivative(double t, const State& x) const {
    State dx = gait.derivative(t, x);
    const auto& p = gait.p;
    const double m = p.leg_mass, l = p.leg_length;
    const double h11 = (p.hip_mass + m) * l * l + m * p.a * p.a;
    const double h12 = -m * l * p.b * std::cos(x.stance() - x.swing());
    const double h22 = m * p.b * p.b;
    const double inv_det = 1.0 / (h11 * h22 - h12 * h12);
    const double q1 = -torque, q2 = torque;
    dx[2] += (h22 * q1 - h12 * q2) * inv_det;
    dx[3] += (h11 * q2 - h12 * q1) * inv_det;
    return dx;
  }
  std::array<double, 2> guards(double t, const State& x) const { return gait.guards(t, x); }
  sim::Reset<State> reset(int guard, double t, const State& x) const {
    return gait.reset(guard, t, x);
  }
};

/// The stepping of CompassGait-v0: the torque held over one control interval.
class CompassGaitEnvCore {
 public:
  CompassGaitEnvCore(const CompassGait& gait, double dt) : model_{gait, 0.0}, dt_(dt) {
    if (!(dt > 0) || !std::isfinite(dt)) shape_error("dt", "must be > 0");
    options_.record_events = true;
  }

  void reset(py::handle x) {
    x_ = CompassGait::State(to_vector<5>(x, "x"));
    t_ = 0;
    fallen_ = false;
  }

  /// Holds τ for dt: (state, heel strikes in the interval, fell).
  py::tuple step(double torque) {
    if (fallen_) shape_error("step", "the walker fell: reset first");
    model_.torque = torque;
    options_.t_final = t_ + dt_;
    sim::SimulationResult<CompassGait::State> r;
    {
      py::gil_scoped_release release;
      r = sim::simulate(model_, x_, t_, options_);
    }
    int strikes = 0;
    for (const auto& e : r.events) strikes += e.guard == CompassGait::kHeelStrike;
    x_ = r.x;
    t_ = r.t;
    fallen_ = r.status == sim::Status::kTerminatedByModel;
    if (!fallen_ && r.status != sim::Status::kReachedFinalTime) {
      // Zeno chatter or a budget: a walker that has stopped walking; end like a fall.
      fallen_ = true;
    }
    return py::make_tuple(to_numpy(x_), strikes, fallen_);
  }

  const CompassGaitHipTorque& model() const { return model_; }
  double time() const { return t_; }

 private:
  CompassGaitHipTorque model_;
  double dt_;
  sim::SimulationOptions options_;
  CompassGait::State x_;
  double t_ = 0;
  bool fallen_ = false;
};

}  // namespace

void init_walkers(py::module_& m) {
  py::class_<CompassGaitHipTorque>(m, "CompassGaitHipTorque",
                                   "The compass gait with a hip torque τ (Q = (−τ, τ)).")
      .def(py::init([](const CompassGait& g, double torque) {
             return CompassGaitHipTorque{g, torque};
           }),
           py::arg("gait"), py::arg("torque") = 0.0)
      .def_readwrite("torque", &CompassGaitHipTorque::torque)
      .def(
          "derivative",
          [](const CompassGaitHipTorque& model, py::handle x, double t) {
            return to_numpy(model.derivative(t, CompassGait::State(to_vector<5>(x, "x"))));
          },
          py::arg("x"), py::arg("t") = 0.0)
      .def(
          "_simulate",
          [](const CompassGaitHipTorque& model, py::handle x0, double t_final, double t0,
             const py::kwargs& kw) {
            return simulate_to_dict(model, CompassGait::State(to_vector<5>(x0, "x0")), t0,
                                    simulation_options(t_final, kw));
          },
          py::arg("x0"), py::arg("t_final"), py::arg("t0") = 0.0)
      .def(
          "energy",
          [](const CompassGaitHipTorque& model, py::handle x) {
            return model.gait.energy(CompassGait::State(to_vector<5>(x, "x")));
          },
          py::arg("x"));

  py::class_<CompassGaitEnvCore>(m, "CompassGaitEnvCore", "The stepping core of CompassGait-v0.")
      .def(py::init<const CompassGait&, double>(), py::arg("gait"), py::arg("dt"))
      .def("reset", &CompassGaitEnvCore::reset, py::arg("x"))
      .def("step", &CompassGaitEnvCore::step, py::arg("torque"))
      .def_property_readonly("time", &CompassGaitEnvCore::time);
}

}  // namespace gaitlab::python
