#pragma once
/// numpy arrays in and out of the bindings (bind.h): any array-like accepted as float64, shapes
/// checked with a ValueError naming the argument, fresh C-contiguous arrays returned.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gaitlab::python {

namespace py = pybind11;
/// A float64, C-contiguous numpy array (the only kind the bindings return).
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// obj as a float64 C-contiguous array (any array-like: list, tuple, array of another dtype).
inline Array as_array(py::handle obj) { return Array::ensure(obj); }

/// A ValueError `name: message` (pybind11 maps std::invalid_argument to ValueError).
[[noreturn]] inline void shape_error(const char* name, const std::string& message) {
  throw std::invalid_argument(std::string(name) + ": " + message);
}

/// The shape of a as a string like "(3, 2)".
inline std::string shape_string(const Array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// obj as a vector of exactly N components (shape (N,)); a ValueError naming `name` otherwise.
template <int N>
Eigen::Matrix<double, N, 1> to_vector(py::handle obj, const char* name) {
  const Array a = as_array(obj);
  if (a.ndim() != 1 || a.shape(0) != N) {
    shape_error(name, "expected shape (" + std::to_string(N) + ",), got " + shape_string(a));
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = a.at(i);
  return v;
}

/// obj as a dynamic vector (shape (n,), any n >= 1, or n == `size` when size >= 0).
inline Eigen::VectorXd to_dynamic_vector(py::handle obj, const char* name, int size = -1) {
  const Array a = as_array(obj);
  if (a.ndim() != 1 || (size >= 0 && a.shape(0) != size)) {
    shape_error(name, "expected shape (" + (size >= 0 ? std::to_string(size) : "n") + ",), got " +
                          shape_string(a));
  }
  Eigen::VectorXd v(a.shape(0));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) v[i] = a.at(i);
  return v;
}

/// obj as a matrix (shape (rows, cols); -1 leaves a dimension free).
inline Eigen::MatrixXd to_matrix(py::handle obj, const char* name, int rows = -1, int cols = -1) {
  const Array a = as_array(obj);
  if (a.ndim() != 2 || (rows >= 0 && a.shape(0) != rows) || (cols >= 0 && a.shape(1) != cols)) {
    shape_error(name, "expected shape (" + (rows >= 0 ? std::to_string(rows) : "m") + ", " +
                          (cols >= 0 ? std::to_string(cols) : "n") + "), got " + shape_string(a));
  }
  Eigen::MatrixXd m(a.shape(0), a.shape(1));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    for (py::ssize_t j = 0; j < a.shape(1); ++j) m(i, j) = a.at(i, j);
  }
  return m;
}

/// obj as a batch of N-vectors: shape (M, N), or (N,) read as M = 1 (`single` says which).
template <int N>
std::vector<Eigen::Matrix<double, N, 1>> to_batch(py::handle obj, const char* name,
                                                  bool* single = nullptr) {
  const Array a = as_array(obj);
  const bool one = a.ndim() == 1;
  if (single) *single = one;
  if ((a.ndim() != 1 && a.ndim() != 2) || a.shape(a.ndim() - 1) != N) {
    shape_error(name, "expected shape (" + std::to_string(N) + ",) or (m, " + std::to_string(N) +
                          "), got " + shape_string(a));
  }
  const py::ssize_t m = one ? 1 : a.shape(0);
  std::vector<Eigen::Matrix<double, N, 1>> out(static_cast<std::size_t>(m));
  const double* data = a.data();
  for (py::ssize_t i = 0; i < m; ++i) {
    for (int j = 0; j < N; ++j) out[i][j] = data[i * N + j];
  }
  return out;
}

/// A fresh (n,) array of an Eigen column vector.
template <class Derived>
Array to_numpy(const Eigen::MatrixBase<Derived>& v) {
  static_assert(Derived::ColsAtCompileTime == 1, "to_numpy takes vectors; use to_numpy_matrix");
  Array a(static_cast<py::ssize_t>(v.rows()));
  for (Eigen::Index i = 0; i < v.rows(); ++i) a.mutable_at(i) = v(i, 0);
  return a;
}

/// A fresh (rows, cols) array of an Eigen matrix (2-D even when it has one column).
template <class Derived>
Array to_numpy_matrix(const Eigen::MatrixBase<Derived>& v) {
  Array a({static_cast<py::ssize_t>(v.rows()), static_cast<py::ssize_t>(v.cols())});
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    for (Eigen::Index j = 0; j < v.cols(); ++j) a.mutable_at(i, j) = v(i, j);
  }
  return a;
}

/// A fresh (M, N) array of a list of N-vectors.
template <class Vec>
Array rows_to_numpy(const std::vector<Vec>& rows, int n) {
  Array a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(n)});
  double* out = a.mutable_data();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (int j = 0; j < n; ++j) out[i * n + j] = rows[i][j];
  }
  return a;
}

/// A fresh complex (n,) array.
inline py::array_t<std::complex<double>> to_numpy(const Eigen::VectorXcd& v) {
  py::array_t<std::complex<double>> a(static_cast<py::ssize_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) a.mutable_at(i) = v[i];
  return a;
}

}  // namespace gaitlab::python
