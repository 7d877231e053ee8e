#pragma once
/// Python bindings of gaitlab models, header-only, for gaitlab's own module and for a user's
/// module that binds their own C++ model at full speed (docs/python.md). A model struct that
/// satisfies sim::ContinuousModel, sim::HybridModel or control::ControlledModel, with a Params
/// struct whose members carry the defaults, is bound in one statement:
///
///   gaitlab::python::ModelClass<MyWalker>(m, "MyWalker", "doc", {"angle", "rate"})
///       .param("length", &MyWalker::Params::length, "l [m]")
///       .done();
///
/// which gives the Python class MyWalker(**params) with `params`, `defaults()`, `state_names`,
/// `derivative`, `energy` (when the model has one), `guards` (hybrid models), `_simulate`
/// (used by gaitlab.sim.simulate) and `return_map(axis=, offset=, direction=)` (a hyperplane
/// Poincaré section, any state of dimension >= 2), all running the templated C++ simulator
/// with the model's dynamics inlined, the GIL released.
///
/// Conventions (numpy side): float64, batch first, fresh C-contiguous arrays out, any
/// array-like in, a wrong shape a ValueError naming the argument. std::invalid_argument becomes
/// ValueError and std::runtime_error RuntimeError (pybind11's translation). Long calls run on a
/// worker thread with the GIL released (interruptible, parallel_batch) while the calling thread
/// looks for Ctrl-C (PyErr_CheckSignals), which stops them and raises KeyboardInterrupt.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "gaitlab/analysis/basin.h"
#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/analysis/poincare_section.h"
#include "gaitlab/analysis/return_map.h"
#include "gaitlab/control/controlled_model.h"
#include "gaitlab/control/lqr.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/python/arrays.h"
#include "gaitlab/python/interruptible.h"
#include "gaitlab/sim/hybrid_model.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::python {

/// Integrator settings from keyword arguments (the names of sim::SimulationOptions' fields).
inline sim::SimulationOptions simulation_options(double t_final, const py::kwargs& kw) {
  sim::SimulationOptions o;
  o.t_final = t_final;
  for (auto item : kw) {
    const std::string k = py::cast<std::string>(item.first);
    const py::handle v = item.second;
    if (v.is_none()) continue;
    if (k == "rtol")
      o.integrator.rtol = py::cast<double>(v);
    else if (k == "atol")
      o.integrator.atol = py::cast<double>(v);
    else if (k == "max_step")
      o.integrator.max_step = py::cast<double>(v);
    else if (k == "initial_step")
      o.integrator.initial_step = py::cast<double>(v);
    else if (k == "fixed_step") {
      o.integrator.fixed_step = py::cast<double>(v);
      o.integrator.adaptive = false;
    } else if (k == "method") {
      const std::string m = py::cast<std::string>(v);
      if (const auto method = sim::method_named(m)) {
        o.integrator.method = *method;
      } else {
        std::string names;
        for (const auto& [name, _] : sim::kMethodNames) {
          names += (names.empty() ? "'" : ", '") + std::string(name) + "'";
        }
        shape_error("method", "expected one of " + names + ", got '" + m + "'");
      }
    } else if (k == "event_tolerance")
      o.events.time_tolerance = py::cast<double>(v);
    else if (k == "max_events")
      o.events.max_events = py::cast<std::int64_t>(v);
    else if (k == "max_steps")
      o.max_steps = py::cast<std::int64_t>(v);
    else if (k == "sample_interval") {
      o.sampling = sim::Sampling::kInterval;
      o.sample_interval = py::cast<double>(v);
      if (!(o.sample_interval > 0)) shape_error("sample_interval", "must be > 0");
    } else {
      throw py::type_error("unexpected keyword argument '" + k + "'");
    }
  }
  if (!(o.integrator.rtol > 0) || !(o.integrator.atol > 0)) shape_error("rtol/atol", "must be > 0");
  return o;
}

/// A run as a dict of fresh arrays: t (N,), x (N, n), events (t, guard, before, after),
/// status, the end point and counters. gaitlab.sim wraps it in a SimulationResult.
template <class State>
py::dict result_to_dict(const sim::SimulationResult<State>& r) {
  constexpr int n = State::RowsAtCompileTime;
  py::dict d;
  Array t(static_cast<py::ssize_t>(r.trajectory.t.size()));
  std::copy(r.trajectory.t.begin(), r.trajectory.t.end(), t.mutable_data());
  d["t"] = t;
  d["x"] = rows_to_numpy(r.trajectory.x, n);
  Array et(static_cast<py::ssize_t>(r.events.size()));
  py::array_t<int> eg(static_cast<py::ssize_t>(r.events.size()));
  std::vector<State> before, after;
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    et.mutable_at(i) = r.events[i].t;
    eg.mutable_at(i) = r.events[i].guard;
    before.push_back(r.events[i].before);
    after.push_back(r.events[i].after);
  }
  d["event_t"] = et;
  d["event_guard"] = eg;
  d["event_before"] = rows_to_numpy(before, n);
  d["event_after"] = rows_to_numpy(after, n);
  d["status"] = std::string(sim::to_string(r.status));
  d["t_end"] = r.t;
  d["x_end"] = to_numpy(r.x);
  d["steps"] = r.steps;
  d["rejected_steps"] = r.rejected_steps;
  d["event_count"] = r.event_count;
  return d;
}

/// One simulation of any model (with the GIL released), sampled at every step unless
/// sample_interval is given.
template <sim::ContinuousModel M>
py::dict simulate_to_dict(const M& model, const typename M::State& x0, double t0,
                          sim::SimulationOptions o) {
  if (o.sampling == sim::Sampling::kNone) o.sampling = sim::Sampling::kEveryStep;
  sim::SimulationResult<typename M::State> r;
  {
    py::gil_scoped_release release;
    r = sim::simulate(model, x0, t0, o);
  }
  return result_to_dict(r);
}

/// The crossing direction from its name: "rising", "falling" or "either".
inline sim::Crossing crossing_from_name(const std::string& s) {
  if (s == "rising") return sim::Crossing::kRising;
  if (s == "falling") return sim::Crossing::kFalling;
  if (s == "either") return sim::Crossing::kEither;
  shape_error("direction", "expected 'rising', 'falling' or 'either', got '" + s + "'");
}

inline const char* crossing_name(sim::Crossing c) {
  switch (c) {
    case sim::Crossing::kRising:
      return "rising";
    case sim::Crossing::kFalling:
      return "falling";
    case sim::Crossing::kEither:
      return "either";
  }
  return "either";
}

/// Binds a return map type (anything analysis::ReturnMapLike) as a Python class with
/// __call__, batch, iterate, find_fixed_point and basin_sweep; `name` must be unique in `m`.
template <class Map>
py::class_<Map> bind_return_map(py::module_& m, const char* name, const char* doc) {
  constexpr int K = Map::Coords::RowsAtCompileTime;
  using Coords = typename Map::Coords;
  py::class_<Map> c(m, name, doc);
  c.def_property_readonly_static(
      "dim", [](py::object) { return K; }, "Dimension of the section's coordinates.");
  c.def(
      "__call__",
      [](const Map& map, py::handle x) {
        const Coords x0 = to_vector<K>(x, "x");
        analysis::MapResult<K> r;
        {
          py::gil_scoped_release release;
          r = map(x0);
        }
        py::dict d;
        d["returned"] = r.returned;
        d["next"] = to_numpy(r.next);
        d["period"] = r.period;
        d["status"] = std::string(sim::to_string(r.status));
        return d;
      },
      py::arg("x"), "r(x): dict(returned, next (K,), period, status).");
  c.def(
      "batch",
      [](const Map& map, py::handle xs, int threads) {
        const auto points = to_batch<K>(xs, "x");
        std::vector<analysis::MapResult<K>> out(points.size());
        parallel_batch(points.size(), threads, [&](std::size_t i) { out[i] = map(points[i]); });
        py::array_t<bool> returned(static_cast<py::ssize_t>(out.size()));
        Array period(static_cast<py::ssize_t>(out.size()));
        std::vector<Coords> next(out.size());
        py::list status;
        for (std::size_t i = 0; i < out.size(); ++i) {
          returned.mutable_at(i) = out[i].returned;
          period.mutable_at(i) = out[i].period;
          next[i] = out[i].next;
          status.append(std::string(sim::to_string(out[i].status)));
        }
        py::dict d;
        d["returned"] = returned;
        d["next"] = rows_to_numpy(next, K);
        d["period"] = period;
        d["status"] = status;
        return d;
      },
      py::arg("x"), py::kw_only(), py::arg("threads") = 1,
      "r at each row of x (M, K), in parallel: dict(returned (M,), next (M, K), period (M,), "
      "status list). Bit-identical at any thread count.");
  c.def(
      "iterate",
      [](const Map& map, py::handle x, int n) {
        const Coords x0 = to_vector<K>(x, "x");
        std::vector<Coords> points;
        {
          py::gil_scoped_release release;
          points = analysis::iterate(map, x0, n);
        }
        return rows_to_numpy(points, K);
      },
      py::arg("x"), py::arg("n"),
      "x, r(x), r(r(x)), ... (at most n + 1 rows; fewer when the map stops returning).");
  c.def(
      "find_fixed_point",
      [](const Map& map, py::handle guess, double tolerance, int max_iterations,
         double relative_step) {
        const Coords g = to_vector<K>(guess, "guess");
        analysis::FixedPointOptions o;
        o.tolerance = tolerance;
        o.max_iterations = max_iterations;
        o.relative_step = relative_step;
        analysis::FixedPoint<K> fp;
        {
          py::gil_scoped_release release;
          fp = analysis::find_fixed_point(map, g, o);
        }
        py::dict d;
        d["converged"] = fp.converged;
        d["x"] = to_numpy(fp.x);
        d["jacobian"] = to_numpy_matrix(fp.jacobian);
        d["eigenvalues"] = to_numpy(fp.eigenvalues);
        d["period"] = fp.period;
        d["residual"] = fp.residual;
        d["iterations"] = fp.iterations;
        d["map_evaluations"] = fp.map_evaluations;
        d["message"] = fp.message;
        return d;
      },
      py::arg("guess"), py::kw_only(), py::arg("tolerance") = 1e-10, py::arg("max_iterations") = 50,
      py::arg("relative_step") = 1e-4,
      "Newton on r(x) − x (analysis::find_fixed_point): dict(converged, x, jacobian, "
      "eigenvalues (by decreasing modulus), period, residual, iterations, message).");
  c.def(
      "basin_sweep",
      [](const Map& map, const std::vector<std::tuple<double, double, int>>& axes,
         py::handle fixed_points, int max_iterations, double tolerance, int threads) {
        if (static_cast<int>(axes.size()) != K) {
          shape_error("axes", "expected " + std::to_string(K) + " (lo, hi, count) triples, got " +
                                  std::to_string(axes.size()));
        }
        analysis::Grid grid;
        std::vector<py::ssize_t> shape;
        for (const auto& [lo, hi, count] : axes) {
          if (count < 1) shape_error("axes", "every count must be >= 1");
          grid.axes.push_back({lo, hi, count});
          shape.push_back(count);
        }
        const auto fps = to_batch<K>(fixed_points, "fixed_points");
        py::array_t<int> labels(shape);
        int* out = labels.mutable_data();
        parallel_batch(grid.size(), threads, [&](std::size_t i) {
          out[i] = analysis::classify_by_iteration(
              map, Coords(grid.point(i)), std::span<const Coords>(fps), max_iterations, tolerance);
        });
        return labels;
      },
      py::arg("axes"), py::arg("fixed_points"), py::kw_only(), py::arg("max_iterations") = 100,
      py::arg("tolerance") = 1e-6, py::arg("threads") = 1,
      "Labels of a grid of initial section points (axes: one (lo, hi, count) per coordinate), "
      "shaped like the grid: the index of the fixed point an iterate comes within tolerance of, "
      "-1 when the map stops returning (a fall), -2 when undecided after max_iterations.");
  return c;
}

/// Whether the model has an energy(x) function.
template <class M>
concept HasEnergy = requires(const M& m, const typename M::State& x) {
  { m.energy(x) } -> std::convertible_to<double>;
};

/// A bound model class: see the file comment. M is the model, P its parameter struct (built
/// value-initialised, so its member initialisers are the defaults), and M must be constructible
/// from P. `params_of` reads P back from a model (default: the member `p`).
template <class M, class P = typename M::Params>
class ModelClass {
 public:
  using State = typename M::State;
  static constexpr int N = State::RowsAtCompileTime;

  ModelClass(py::module_& m, const char* name, const char* doc, std::vector<std::string> state)
      : m_(m), cls_(m, name, doc), name_(name), table_(std::make_shared<Table>()) {
    if (static_cast<int>(state.size()) != N) throw std::logic_error("state names: wrong count");
    table_->state = std::move(state);
    if constexpr (requires(const M& x) { x.p; }) {
      params_of_ = [](const M& x) -> P { return x.p; };
    } else {
      params_of_ = [](const M& x) -> P { return x.parameters(); };
    }
  }

  /// Registers parameter `name` (a double, int or bool member of P).
  template <class T>
  ModelClass& param(const char* name, T P::*field, const char* doc = "") {
    table_->params.push_back({name, doc, [field](P& p, py::handle v) { p.*field = py::cast<T>(v); },
                              [field](const P& p) { return py::cast(p.*field); }});
    return *this;
  }

  /// Defines everything (call last); returns the class for model-specific additions.
  py::class_<M>& done() {
    auto table = table_;
    const std::string name = name_;
    auto params_of = params_of_;
    cls_.def(
        py::init([table, name](const py::kwargs& kw) {
          P p{};
          for (auto item : kw) {
            const std::string k = py::cast<std::string>(item.first);
            const auto it = std::find_if(table->params.begin(), table->params.end(),
                                         [&](const Param& q) { return q.name == k; });
            if (it == table->params.end()) {
              throw py::type_error(name + "() got an unexpected keyword argument '" + k + "'");
            }
            it->set(p, item.second);
          }
          return M(p);
        }),
        ("A " + name + " with parameters as keyword arguments (defaults: defaults()).").c_str());
    cls_.def_property_readonly(
        "params",
        [table, params_of](const M& x) {
          py::dict d;
          const P p = params_of(x);
          for (const auto& q : table->params) d[q.name.c_str()] = q.get(p);
          return d;
        },
        "The parameters, as a dict.");
    cls_.def_static(
        "defaults",
        [table]() {
          py::dict d;
          const P p{};
          for (const auto& q : table->params) d[q.name.c_str()] = q.get(p);
          return d;
        },
        "The default parameters (the C++ Params struct's member initialisers).");
    cls_.def_static(
        "parameter_docs",
        [table]() {
          py::dict d;
          for (const auto& q : table->params) d[q.name.c_str()] = q.doc;
          return d;
        },
        "Each parameter's unit and range, from the C++ header.");
    cls_.def_property_readonly_static(
        "state_names", [table](py::object) { return py::tuple(py::cast(table->state)); },
        "Names of the state's components, in order.");
    cls_.def_property_readonly_static(
        "dim", [](py::object) { return N; }, "State dimension.");
    cls_.def("__repr__", [table, name, params_of](const M& x) {
      std::string s = name + "(";
      const P p = params_of(x);
      for (std::size_t i = 0; i < table->params.size(); ++i) {
        s += (i ? ", " : "") + table->params[i].name + "=" +
             py::cast<std::string>(py::repr(table->params[i].get(p)));
      }
      return s + ")";
    });
    define_dynamics();
    return cls_;
  }

 private:
  struct Param {
    std::string name, doc;
    std::function<void(P&, py::handle)> set;
    std::function<py::object(const P&)> get;
  };
  struct Table {
    std::vector<Param> params;
    std::vector<std::string> state;
  };

  void define_dynamics() {
    if constexpr (sim::ContinuousModel<M>) {
      cls_.def(
          "derivative",
          [](const M& model, py::handle x, double t) {
            bool single = false;
            const auto xs = to_batch<N>(x, "x", &single);
            std::vector<State> out(xs.size());
            for (std::size_t i = 0; i < xs.size(); ++i) out[i] = model.derivative(t, State(xs[i]));
            return single ? to_numpy(out[0]) : rows_to_numpy(out, N);
          },
          py::arg("x"), py::arg("t") = 0.0, "ẋ = f(t, x) at x of shape (n,) or a batch (m, n).");
      cls_.def(
          "_simulate",
          [](const M& model, py::handle x0, double t_final, double t0, const py::kwargs& kw) {
            return simulate_to_dict(model, State(to_vector<N>(x0, "x0")), t0,
                                    simulation_options(t_final, kw));
          },
          py::arg("x0"), py::arg("t_final"), py::arg("t0") = 0.0);
      if constexpr (N >= 2) {
        using Section = analysis::HyperplaneSection<State>;
        using Map = analysis::ReturnMap<M, Section>;
        const std::string map_name = name_ + "HyperplaneMap";
        bind_return_map<Map>(m_, map_name.c_str(),
                             "The return map of a hyperplane section x[axis] = offset.");
        cls_.def(
            "return_map",
            [](const M& model, int axis, double offset, const std::string& direction, double t_max,
               const py::kwargs& kw) {
              if (axis < 0 || axis >= N) shape_error("axis", "out of range");
              return Map(model, Section{axis, offset, crossing_from_name(direction)},
                         simulation_options(t_max, kw));
            },
            py::kw_only(), py::arg("axis") = 0, py::arg("offset") = 0.0,
            py::arg("direction") = "rising", py::arg("t_max") = 100.0,
            "The return map through the section x[axis] = offset crossed in `direction` (its "
            "coordinates: the other components, in order); t_max is the longest return allowed; "
            "keyword arguments as for gaitlab.sim.simulate (rtol, atol, ...).");
      }
    } else if constexpr (control::ControlledModel<M>) {
      using Input = typename M::Input;
      constexpr int U = Input::RowsAtCompileTime;
      cls_.def_property_readonly_static(
          "input_dim", [](py::object) { return U; }, "Input dimension.");
      cls_.def(
          "derivative",
          [](const M& model, py::handle x, py::handle u, double t) {
            bool single = false;
            const auto xs = to_batch<N>(x, "x", &single);
            const Input uu = to_vector<U>(u, "u");
            std::vector<State> out(xs.size());
            for (std::size_t i = 0; i < xs.size(); ++i) {
              out[i] = model.derivative(t, State(xs[i]), uu);
            }
            return single ? to_numpy(out[0]) : rows_to_numpy(out, N);
          },
          py::arg("x"), py::arg("u"), py::arg("t") = 0.0,
          "ẋ = f(t, x, u) at x of shape (n,) or a batch (m, n), input u (m,).");
      cls_.def(
          "_simulate",
          [](const M& model, py::handle x0, double t_final, double t0, py::handle u,
             const py::kwargs& kw) {
            const Input uu = u.is_none() ? Input::Zero() : Input(to_vector<U>(u, "u"));
            return simulate_to_dict(control::HeldInput<M>{model, uu}, State(to_vector<N>(x0, "x0")),
                                    t0, simulation_options(t_final, kw));
          },
          py::arg("x0"), py::arg("t_final"), py::arg("t0") = 0.0, py::arg("u") = py::none());
      cls_.def(
          "linearize",
          [](const M& model, py::handle x0, py::handle u0, double h) {
            const auto lin = control::linearize(model, State(to_vector<N>(x0, "x0")),
                                                Input(to_vector<U>(u0, "u0")), h);
            return py::make_tuple(to_numpy_matrix(lin.A), to_numpy_matrix(lin.B));
          },
          py::arg("x0"), py::arg("u0"), py::arg("h") = 1e-6,
          "(A, B) of ẋ ≈ f(x0, u0) + A(x − x0) + B(u − u0), central differences.");
    }
    if constexpr (HasEnergy<M>) {
      cls_.def(
          "energy",
          [](const M& model, py::handle x) -> py::object {
            bool single = false;
            const auto xs = to_batch<N>(x, "x", &single);
            if (single) return py::float_(model.energy(State(xs[0])));
            Array e(static_cast<py::ssize_t>(xs.size()));
            for (std::size_t i = 0; i < xs.size(); ++i)
              e.mutable_at(i) = model.energy(State(xs[i]));
            return e;
          },
          py::arg("x"), "Total mechanical energy [J] at x (n,) or each row of (m, n).");
    }
    if constexpr (sim::HybridModel<M>) {
      cls_.def(
          "guards",
          [](const M& model, py::handle x, double t) {
            const auto g = model.guards(t, State(to_vector<N>(x, "x")));
            Array a(static_cast<py::ssize_t>(g.size()));
            for (std::size_t i = 0; i < g.size(); ++i) a.mutable_at(i) = g[i];
            return a;
          },
          py::arg("x"), py::arg("t") = 0.0, "The guard values at x.");
      cls_.def_property_readonly_static(
          "guard_directions",
          [](py::object) {
            py::list l;
            for (auto d : M::kGuardDirections) l.append(crossing_name(d));
            return py::tuple(l);
          },
          "Crossing direction of each guard.");
      cls_.def(
          "reset",
          [](const M& model, int guard, py::handle x, double t) {
            if (guard < 0 || guard >= static_cast<int>(M::kGuardDirections.size())) {
              shape_error("guard", "out of range");
            }
            const auto r = model.reset(guard, t, State(to_vector<N>(x, "x")));
            return py::make_tuple(to_numpy(r.state), r.action == sim::ResetAction::kTerminate);
          },
          py::arg("guard"), py::arg("x"), py::arg("t") = 0.0,
          "The reset of `guard` at x: (new state, terminates).");
    }
  }

  py::module_& m_;
  py::class_<M> cls_;
  std::string name_;
  std::shared_ptr<Table> table_;
  std::function<P(const M&)> params_of_;
};

}  // namespace gaitlab::python
