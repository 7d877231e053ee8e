#pragma once
/// Bracketed scalar root finding used to locate guard crossings on a step's dense output.
#include <cmath>
#include <limits>
#include <utility>

namespace gaitlab::sim {

/// The located crossing of a bracketed scalar function: `t` is the end of the final bracket on
/// the side where the function has already crossed (its sign at `hi`), so a guard evaluated
/// there has fired; the root lies within `width` (<= the requested tolerance) before it.
struct RootBracket {
  double t;
  double width;
  int evaluations;
};

/// Brent's method (Brent 1973, "Algorithms for Minimization without Derivatives", ch. 4) on
/// phi over [lo, hi], given phi(lo) and phi(hi) of opposite sign (or phi(hi) == 0). Shrinks the
/// bracket to width <= tol (a few evaluations past a bisection count of log2((hi-lo)/tol)).
template <class Phi>
RootBracket locate_root(Phi&& phi, double lo, double hi, double phi_lo, double phi_hi, double tol) {
  const bool after_positive = phi_hi > 0 || (phi_hi == 0 && phi_lo < 0);
  double a = lo, b = hi, c = hi, fa = phi_lo, fb = phi_hi, fc = phi_hi;
  double d = b - a, e = d;
  int evals = 0;
  for (int iter = 0; iter < 200; ++iter) {
    if ((fb > 0 && fc > 0) || (fb < 0 && fc < 0)) {
      c = a;
      fc = fa;
      e = d = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol1 = 2 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.25 * tol;
    const double xm = 0.5 * (c - b);
    if (std::abs(xm) <= tol1 || fb == 0) break;
    if (std::abs(e) >= tol1 && std::abs(fa) > std::abs(fb)) {
      // Inverse quadratic interpolation, or the secant when only two points are distinct.
      double p, q;
      const double s = fb / fa;
      if (a == c) {
        p = 2 * xm * s;
        q = 1 - s;
      } else {
        const double qq = fa / fc, r = fb / fc;
        p = s * (2 * xm * qq * (qq - r) - (b - a) * (r - 1));
        q = (qq - 1) * (r - 1) * (s - 1);
      }
      if (p > 0) q = -q;
      p = std::abs(p);
      if (2 * p < std::min(3 * xm * q - std::abs(tol1 * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = xm;
        e = d;
      }
    } else {
      d = xm;
      e = d;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol1 ? d : (xm > 0 ? tol1 : -tol1);
    fb = phi(b);
    ++evals;
  }
  // The bracket is [b, c] (either order); return its end on the post-crossing side.
  const bool b_after = fb == 0 || ((fb > 0) == after_positive);
  const double t = b_after ? b : c;
  return {t, fb == 0 ? 0.0 : std::abs(c - b), evals};
}

}  // namespace gaitlab::sim
