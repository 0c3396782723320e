#pragma once
// Closed forms of the clamped-free beam shared by the fem and coupling tests: a root finder and
// the frequency determinant of a cantilever with a tip mass and tip rotary inertia.
#include <cmath>
#include <functional>
#include <vector>

namespace pdamp::test
{
  // Roots of f on (lo, hi): scan for sign changes, then bisect to machine precision.
  inline std::vector<double> roots(const std::function<double(double)>& f, double lo, double hi,
                            unsigned int n)
  {
    std::vector<double> r;
    const int           samples = 20000;
    double              x0 = lo, f0 = f(lo);
    for (int i = 1; i <= samples && r.size() < n; ++i)
    {
      const double x1 = lo + (hi - lo) * i / samples, f1 = f(x1);
      if ((f0 < 0.0) != (f1 < 0.0))
      {
        double a = x0, b = x1, fa = f0;
        for (int k = 0; k < 200 && b - a > 1e-15 * b; ++k)
        {
          const double m = 0.5 * (a + b), fm = f(m);
          if ((fm < 0.0) == (fa < 0.0))
            a = m, fa = fm;
          else
            b = m;
        }
        r.push_back(0.5 * (a + b));
      }
      x0 = x1;
      f0 = f1;
    }
    return r;
  }

  // Frequency determinant of a clamped-free beam with tip mass mu = M/(rho A L) and tip rotary
  // inertia j = J/(rho A L^3). From W = C (cosh - cos) + D (sinh - sin) (clamped root) and the
  // tip conditions of Hamilton's principle, EI W''' = -M omega^2 W and EI W'' = J omega^2 W'
  // (with x = L xi/lambda: W''' = -mu lambda W, W'' = j lambda^3 W'). For mu = j = 0 it is
  // -2 (1 + cos cosh), the bare cantilever's equation. Scaled by e^{-2 lambda} to stay O(1).
  inline double tip_mass_determinant(const double lambda, const double mu, const double j)
  {
    const double c = std::cos(lambda), s = std::sin(lambda);
    const double ch = std::cosh(lambda), sh = std::sinh(lambda);
    const double a11 = (sh - s) + mu * lambda * (ch - c);
    const double a12 = (ch + c) + mu * lambda * (sh - s);
    const double a21 = (ch + c) - j * lambda * lambda * lambda * (sh + s);
    const double a22 = (sh + s) - j * lambda * lambda * lambda * (ch - c);
    return (a11 * a22 - a12 * a21) * std::exp(-2.0 * lambda);
  }

} // namespace pdamp::test
