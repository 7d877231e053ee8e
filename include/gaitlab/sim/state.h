#pragma once
/// Fixed-size state vectors for models, with room for named accessors.
///
/// A model's State is an Eigen fixed-size column vector (or a type derived from one through
/// StateVector, which adds named accessors) so that the integrators do all arithmetic on the
/// stack and the compiler can inline the model's dynamics into the step.
#include <Eigen/Core>

namespace gaitlab::sim {

/// An N-dimensional state vector that derived model states extend with named accessors:
///
///   struct State : sim::StateVector<2> {
///     using StateVector::StateVector;
///     double position() const { return (*this)[0]; }
///   };
///
/// It converts to and from any Eigen expression of the same size.
template <int N>
struct StateVector : Eigen::Matrix<double, N, 1> {
  static_assert(N > 0, "a state has at least one component");
  using Base = Eigen::Matrix<double, N, 1>;
  StateVector() : Base(Base::Zero()) {}
  template <class Derived>
  StateVector(const Eigen::MatrixBase<Derived>& other) : Base(other) {}  // NOLINT: Eigen style
  template <class Derived>
  StateVector& operator=(const Eigen::MatrixBase<Derived>& other) {
    Base::operator=(other);
    return *this;
  }
  template <class... Scalars>
  requires(sizeof...(Scalars) == N && N > 1) explicit StateVector(Scalars... values)
      : Base{static_cast<double>(values)...} {}
};

/// Compile-time dimension of a state type.
template <class State>
inline constexpr int kStateDim = State::RowsAtCompileTime;

}  // namespace gaitlab::sim
