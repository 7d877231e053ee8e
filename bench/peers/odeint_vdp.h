#pragma once
/// The strong C++ peer: the Van der Pol return map written directly on Boost.Odeint.
namespace gaitlab::bench {

/// One return of the peer: the crossing velocity and time, and the work it took.
struct OdeintReturn {
  double velocity;  // ẋ at the located crossing (NaN if none within kMaxReturnTime)
  double period;    // crossing time [time]
  int steps;        // accepted dense-output steps
  int bisections;   // dense-output evaluations in the bisection
};

/// From (x, ẋ) = (0, v0): Odeint's dense-output Dormand–Prince 5(4) at rtol = atol = tol until
/// x crosses 0 upward, then bisection on the dense output until the bracket is below tol.
OdeintReturn odeint_vdp_return(double mu, double v0, double tol);

}  // namespace gaitlab::bench
