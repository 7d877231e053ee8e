/// gaitlab.control and the return-map fits of gaitlab.analysis: LQR (as pydrake returns it),
/// value iteration on the grid models, and the least-squares return-map fit of thesis 4.5.
#include <cmath>
#include <cstdint>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/control/grid.h"
#include "gaitlab/control/lqr.h"
#include "gaitlab/control/value_iteration.h"
#include "gaitlab/models/double_integrator/double_integrator.h"
#include "gaitlab/models/pendulum/pendulum.h"
#include "gaitlab/python/bind.h"
#include "module.h"

namespace gaitlab::python {

namespace {

/// Grid axes from (min, max, points, periodic) tuples, D of them.
template <int D>
std::array<control::GridAxis, D> grid_axes(
    const std::vector<std::tuple<double, double, int, bool>>& axes) {
  if (static_cast<int>(axes.size()) != D) {
    shape_error("axes", "expected " + std::to_string(D) +
                            " (min, max, points, periodic) tuples, got " +
                            std::to_string(axes.size()));
  }
  std::array<control::GridAxis, D> out;
  for (int d = 0; d < D; ++d) {
    const auto& [lo, hi, points, periodic] = axes[d];
    out[d] = {lo, hi, points, periodic};
  }
  return out;
}

/// Value iteration of plant P with stage costs g(node, action) given as a table (nodes ×
/// actions), computed by the caller from grid_nodes(): the solver's cost callable finds the
/// node by rounding (its argument is always a node) and the action by identity.
template <class P>
py::dict value_iteration(const P& plant,
                         const std::vector<std::tuple<double, double, int, bool>>& axes,
                         py::handle actions_in, py::handle cost_in, double dt, double discount,
                         int substeps, double tolerance, int max_sweeps, int threads,
                         const std::string& interpolation) {
  using State = typename P::State;
  using Input = typename P::Input;
  constexpr int D = State::RowsAtCompileTime;
  constexpr int U = Input::RowsAtCompileTime;
  const control::StateGrid<D> grid(grid_axes<D>(axes));
  const auto raw = to_batch<U>(actions_in, "actions");
  std::vector<Input> actions;
  for (const auto& a : raw) actions.push_back(control::saturate(plant, Input(a)));
  const Eigen::MatrixXd cost =
      to_matrix(cost_in, "cost", grid.size(), static_cast<int>(actions.size()));
  control::ValueIterationOptions o;
  o.dt = dt;
  o.discount = discount;
  o.substeps = substeps;
  o.tolerance = tolerance;
  o.max_sweeps = max_sweeps;
  o.threads = threads;
  if (interpolation == "barycentric") {
    o.interpolation = control::Interpolation::kBarycentric;
  } else if (interpolation != "multilinear") {
    shape_error("interpolation", "expected 'multilinear' or 'barycentric'");
  }
  const auto lookup = [&grid, &actions, &cost](const State& x, const Input& u) {
    std::int32_t index = 0;
    for (int d = 0; d < D; ++d) {
      const auto& a = grid.axis(d);
      index +=
          static_cast<std::int32_t>(std::lround((x[d] - a.min) / a.spacing())) * grid.stride(d);
    }
    int k = 0;
    while (k + 1 < static_cast<int>(actions.size()) && actions[k] != u) ++k;
    return cost(index, k);
  };
  const control::ValueIteration<P> vi(plant, grid, actions, lookup, o);
  const control::ValueIterationResult r = interruptible([&] { return vi.solve(); });
  std::vector<py::ssize_t> shape;
  for (int d = 0; d < D; ++d) shape.push_back(grid.axis(d).points);
  Array J(shape);
  std::copy(r.J.begin(), r.J.end(), J.mutable_data());
  py::array_t<int> index(shape);
  std::copy(r.policy.begin(), r.policy.end(), index.mutable_data());
  std::vector<py::ssize_t> ushape = shape;
  ushape.push_back(U);
  Array policy(ushape);
  double* out = policy.mutable_data();
  for (std::size_t i = 0; i < r.policy.size(); ++i) {
    for (int j = 0; j < U; ++j) out[i * U + j] = actions[r.policy[i]][j];
  }
  py::dict d;
  d["value"] = J;
  d["policy"] = policy;
  d["action_index"] = index;
  d["sweeps"] = r.sweeps;
  d["max_change"] = r.max_change;
  d["converged"] = r.converged;
  return d;
}

template <class P>
void def_value_iteration(py::module_& m, const char* name) {
  m.def(
      name,
      [](const P& plant, const std::vector<std::tuple<double, double, int, bool>>& axes,
         py::handle actions, py::handle cost, double dt, double discount, int substeps,
         double tolerance, int max_sweeps, int threads, const std::string& interpolation) {
        return value_iteration(plant, axes, actions, cost, dt, discount, substeps, tolerance,
                               max_sweeps, threads, interpolation);
      },
      py::arg("plant"), py::arg("axes"), py::arg("actions"), py::arg("cost"), py::kw_only(),
      py::arg("dt"), py::arg("discount"), py::arg("substeps"), py::arg("tolerance"),
      py::arg("max_sweeps"), py::arg("threads"), py::arg("interpolation"));
  m.def((std::string(name) + "_nodes").c_str(),
        [](const P&, const std::vector<std::tuple<double, double, int, bool>>& axes) {
          constexpr int D = P::State::RowsAtCompileTime;
          const control::StateGrid<D> grid(grid_axes<D>(axes));
          Array nodes({static_cast<py::ssize_t>(grid.size()), static_cast<py::ssize_t>(D)});
          double* out = nodes.mutable_data();
          for (std::int32_t i = 0; i < grid.size(); ++i) {
            const auto x = grid.template node<typename P::State>(i);
            for (int d = 0; d < D; ++d) out[i * D + d] = x[d];
          }
          return nodes;
        },
        py::arg("plant"), py::arg("axes"));
}

/// Trials (a list of (T_i, n) arrays) as analysis::Trial lists.
std::vector<analysis::Trial> to_trials(const py::list& trials) {
  std::vector<analysis::Trial> out;
  for (std::size_t j = 0; j < trials.size(); ++j) {
    const Eigen::MatrixXd t = to_matrix(trials[j], "trials");
    analysis::Trial trial;
    for (Eigen::Index i = 0; i < t.rows(); ++i) trial.push_back(t.row(i).transpose());
    out.push_back(std::move(trial));
  }
  return out;
}

analysis::ReturnMapFitOptions fit_options(const std::string& equilibrium, int tail, int skip) {
  analysis::ReturnMapFitOptions o;
  o.tail = tail;
  o.skip = skip;
  if (equilibrium == "fixed_effects")
    o.equilibrium = analysis::EquilibriumEstimate::kFixedEffects;
  else if (equilibrium == "trial_mean")
    o.equilibrium = analysis::EquilibriumEstimate::kTrialMean;
  else if (equilibrium == "tail_mean")
    o.equilibrium = analysis::EquilibriumEstimate::kTailMean;
  else
    shape_error("equilibrium", "expected 'fixed_effects', 'trial_mean' or 'tail_mean'");
  return o;
}

py::dict fit_to_dict(const analysis::ReturnMapFit& f) {
  py::dict d;
  d["a"] = to_numpy_matrix(f.a);
  d["eigenvalues"] = to_numpy(f.eigenvalues);
  d["pairs"] = f.pairs;
  d["trials_used"] = f.trials_used;
  d["residual_rms"] = f.residual_rms;
  d["equilibria"] = rows_to_numpy(f.equilibria, static_cast<int>(f.a.rows()));
  return d;
}

/// (K, S) of an LQR problem as pydrake returns them: the matrices checked for shape (a
/// ValueError naming the argument), the Riccati equation solved by `solve` without the GIL.
template <class Solve>
py::tuple solve_riccati(py::handle A, py::handle B, py::handle Q, py::handle R, Solve solve) {
  const Eigen::MatrixXd a = to_matrix(A, "A"), b = to_matrix(B, "B", a.rows());
  const Eigen::MatrixXd q = to_matrix(Q, "Q", a.rows(), a.rows());
  const Eigen::MatrixXd r = to_matrix(R, "R", b.cols(), b.cols());
  control::LqrSolution s;
  {
    py::gil_scoped_release release;
    s = solve(a, b, q, r);
  }
  return py::make_tuple(to_numpy_matrix(s.K), to_numpy_matrix(s.S));
}

}  // namespace

void init_control(py::module_& m) {
  m.def(
      "lqr",
      [](py::handle A, py::handle B, py::handle Q, py::handle R, double discount_rate) {
        return solve_riccati(A, B, Q, R,
                             [&](const auto&... m) { return control::lqr(m..., discount_rate); });
      },
      py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"), py::arg("discount_rate") = 0.0);
  m.def(
      "dlqr",
      [](py::handle A, py::handle B, py::handle Q, py::handle R, double discount) {
        return solve_riccati(A, B, Q, R,
                             [&](const auto&... m) { return control::dlqr(m..., discount); });
      },
      py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"), py::arg("discount") = 1.0);
  m.def(
      "discretize",
      [](py::handle A, py::handle B, double dt) {
        const Eigen::MatrixXd a = to_matrix(A, "A"), b = to_matrix(B, "B", a.rows());
        const auto [ad, bd] = control::discretize(a, b, dt);
        return py::make_tuple(to_numpy_matrix(ad), to_numpy_matrix(bd));
      },
      py::arg("A"), py::arg("B"), py::arg("dt"));
  def_value_iteration<models::DoubleIntegrator>(m, "value_iteration_double_integrator");
  def_value_iteration<models::Pendulum>(m, "value_iteration_pendulum");

  m.def(
      "fit_linear_return_map",
      [](const py::list& trials, const std::string& equilibrium, int tail, int skip) {
        const auto t = to_trials(trials);
        return fit_to_dict(
            analysis::fit_linear_return_map(t, fit_options(equilibrium, tail, skip)));
      },
      py::arg("trials"), py::kw_only(), py::arg("equilibrium") = "fixed_effects",
      py::arg("tail") = 10, py::arg("skip") = 0);
  m.def(
      "bootstrap_eigenvalues",
      [](const py::list& trials, const std::string& equilibrium, int tail, int skip, int resamples,
         double level, std::uint64_t seed, int threads) {
        const auto t = to_trials(trials);
        const auto o = fit_options(equilibrium, tail, skip);
        analysis::BootstrapEigenvalues b;
        {
          py::gil_scoped_release release;
          b = analysis::bootstrap_eigenvalues(t, o, resamples, level, seed, threads);
        }
        py::dict d = fit_to_dict(b.fit);
        const auto n = static_cast<py::ssize_t>(b.intervals.size());
        Array modulus({n, py::ssize_t{2}}), real({n, py::ssize_t{2}});
        for (py::ssize_t i = 0; i < n; ++i) {
          modulus.mutable_at(i, 0) = b.intervals[i].modulus_low;
          modulus.mutable_at(i, 1) = b.intervals[i].modulus_high;
          real.mutable_at(i, 0) = b.intervals[i].real_low;
          real.mutable_at(i, 1) = b.intervals[i].real_high;
        }
        d["modulus_interval"] = modulus;
        d["real_interval"] = real;
        d["resamples"] = b.resamples;
        d["level"] = b.level;
        return d;
      },
      py::arg("trials"), py::kw_only(), py::arg("equilibrium") = "fixed_effects",
      py::arg("tail") = 10, py::arg("skip") = 0, py::arg("resamples") = 1000,
      py::arg("level") = 0.95, py::arg("seed") = 1, py::arg("threads") = 1);
}

}  // namespace gaitlab::python
