// One root finder for the library: Brent's method (R. P. Brent, "Algorithms for Minimization
// without Derivatives", 1973, ch. 4: bisection safeguarding secant and inverse quadratic
// interpolation) in double, over any callable.
#pragma once

#include <algorithm>
#include <cmath>

namespace flightsim {

// A root of f in [a, b], where fa = f(a) and fb = f(b) have opposite signs, to
// 2 eps |x| + rel_tol |x| + abs_tol / 2 (eps the double's epsilon): Brent's zeroin, at most 200
// evaluations (each iteration shrinks the bracket by at least half every few).
template <typename F>
double BrentRoot(const F& f, double a, double b, double fa, double fb, double rel_tol,
                 double abs_tol) {
  double c = a, fc = fa, d = b - a, e = d;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if ((fb > 0) == (fc > 0)) c = a, fc = fa, d = e = b - a;
    if (std::abs(fc) < std::abs(fb)) a = b, b = c, c = a, fa = fb, fb = fc, fc = fa;
    const double tol = (2.0 * 2.2e-16 + rel_tol) * std::abs(b) + 0.5 * abs_tol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0) return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * m * s, q = 1.0 - s;  // secant
      } else {                         // inverse quadratic interpolation
        q = fa / fc, r = fb / fc;
        p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0) q = -q;
      p = std::abs(p);
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d, d = p / q;
      } else {
        d = m, e = m;
      }
    } else {
      d = m, e = m;
    }
    a = b, fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

}  // namespace flightsim
