/// The slow path: a model written in Python (an object with derivative(t, x) and, for a hybrid
/// model, guards(t, x), reset(i, t, x) and guard_directions) simulated by gaitlab's own
/// integrator and event location. Every derivative is a Python call with the GIL held, so it
/// is ~100× slower than a bound C++ model (docs/python.md shows how to bind one).
#include <array>
#include <utility>

#include "gaitlab/python/bind.h"
#include "module.h"

namespace gaitlab::python {

namespace {

/// A Python object as a sim::HybridModel with N states and K guards (K = 0: continuous).
template <int N, int K>
struct PythonModel {
  using State = sim::StateVector<N>;
  py::object obj;

  // noinline: a Python call gains nothing from being inlined, and the integrator's step
  // (flattened, sim/dopri5.h) would otherwise inline all of pybind11's call machinery.
  [[gnu::noinline]] State derivative(double t, const State& x) const {
    return State(to_vector<N>(obj.attr("derivative")(t, to_numpy(x)), "derivative(t, x)"));
  }
  std::array<double, K> guards(double t, const State& x) const {
    const Eigen::Matrix<double, K, 1> g =
        to_vector<K>(obj.attr("guards")(t, to_numpy(x)), "guards(t, x)");
    std::array<double, K> out;
    for (int i = 0; i < K; ++i) out[i] = g[i];
    return out;
  }
  sim::Reset<State> reset(int guard, double t, const State& x) const {
    const py::object r = obj.attr("reset")(guard, t, to_numpy(x));
    if (py::isinstance<py::tuple>(r)) {
      const auto tup = r.cast<py::tuple>();
      return {State(to_vector<N>(tup[0], "reset(i, t, x)[0]")),
              py::cast<bool>(tup[1]) ? sim::ResetAction::kTerminate : sim::ResetAction::kContinue};
    }
    return {State(to_vector<N>(r, "reset(i, t, x)")), sim::ResetAction::kContinue};
  }
};

/// The simulator reads kGuardDirections at compile time; a Python model's directions are known
/// only at run time, so every guard is declared rising here and a falling guard is negated
/// (g falls through zero exactly when −g rises through it).
template <int N, int K>
struct DirectedPythonModel {
  using State = sim::StateVector<N>;
  static constexpr std::array<sim::Crossing, K> kGuardDirections = [] {
    std::array<sim::Crossing, K> d{};
    d.fill(sim::Crossing::kRising);
    return d;
  }();
  PythonModel<N, K> model;
  std::array<double, K> sign{};  // +1 for a rising guard, −1 for a falling one

  State derivative(double t, const State& x) const { return model.derivative(t, x); }
  std::array<double, K> guards(double t, const State& x) const {
    auto g = model.guards(t, x);
    for (int i = 0; i < K; ++i) g[i] *= sign[i];  // a falling guard rises when negated
    return g;
  }
  sim::Reset<State> reset(int guard, double t, const State& x) const {
    return model.reset(guard, t, x);
  }
};

template <int N, int K>
py::dict simulate_python(py::object obj, py::handle x0, double t0,
                         const sim::SimulationOptions& o) {
  if constexpr (K == 0) {
    struct Continuous {
      using State = sim::StateVector<N>;
      PythonModel<N, 0> model;
      State derivative(double t, const State& x) const { return model.derivative(t, x); }
    };
    Continuous m{{obj}};
    sim::SimulationOptions opt = o;
    if (opt.sampling == sim::Sampling::kNone) opt.sampling = sim::Sampling::kEveryStep;
    return result_to_dict(
        sim::simulate(m, typename Continuous::State(to_vector<N>(x0, "x0")), t0, opt));
  } else {
    DirectedPythonModel<N, K> m{{obj}, {}};
    const py::list dirs = obj.attr("guard_directions");
    if (static_cast<int>(dirs.size()) != K) shape_error("guard_directions", "one per guard");
    for (int i = 0; i < K; ++i) {
      const auto d = crossing_from_name(py::cast<std::string>(dirs[i]));
      if (d == sim::Crossing::kEither) {
        shape_error("guard_directions", "'either' is not supported for Python models");
      }
      m.sign[i] = d == sim::Crossing::kRising ? 1.0 : -1.0;
    }
    sim::SimulationOptions opt = o;
    if (opt.sampling == sim::Sampling::kNone) opt.sampling = sim::Sampling::kEveryStep;
    return result_to_dict(sim::simulate(
        m, typename DirectedPythonModel<N, K>::State(to_vector<N>(x0, "x0")), t0, opt));
  }
}

constexpr int kMaxStates = 6;
constexpr int kMaxGuards = 2;

template <int N, int K>
py::dict dispatch(int n, int k, py::object obj, py::handle x0, double t0,
                  const sim::SimulationOptions& o) {
  if (n == N && k == K) return simulate_python<N, K>(obj, x0, t0, o);
  if constexpr (K < kMaxGuards) {
    return dispatch<N, K + 1>(n, k, obj, x0, t0, o);
  } else if constexpr (N < kMaxStates) {
    return dispatch<N + 1, 0>(n, k, obj, x0, t0, o);
  } else {
    shape_error("model", "Python models need 1 to " + std::to_string(kMaxStates) +
                             " states and 0 to " + std::to_string(kMaxGuards) + " guards");
  }
}

}  // namespace

void init_python_model(py::module_& m) {
  m.def(
      "simulate_python_model",
      [](py::object model, py::handle x0, double t_final, double t0, const py::kwargs& kw) {
        const int n = static_cast<int>(as_array(x0).size());
        const int k = py::hasattr(model, "guards")
                          ? static_cast<int>(py::len(model.attr("guard_directions")))
                          : 0;
        return dispatch<1, 0>(n, k, model, x0, t0, simulation_options(t_final, kw));
      },
      py::arg("model"), py::arg("x0"), py::arg("t_final"), py::arg("t0") = 0.0,
      "Simulates a model written in Python (the GIL held throughout): see gaitlab.sim.");
}

}  // namespace gaitlab::python
