#include "dem/hertz_tsuji_normal.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace pdamp::dem
{
  double restitution_of_alpha(const double alpha)
  {
    // x'' = -x^(3/2) - alpha x^(1/4) x' from x = 0 at unit speed; the undamped contact lasts
    // 3.22 time units. Step 1e-4: the restitution to 1e-6 (x^(1/4) is not smooth at the ends;
    // halving the step moves it by less than that).
    const double h     = 1e-4;
    const auto   accel = [alpha](const double x, const double v) {
      const double xp = x > 0.0 ? x : 0.0;
      return -xp * std::sqrt(xp) - alpha * std::sqrt(std::sqrt(xp)) * v;
    };
    double x = 0.0, v = 1.0;
    // 1000 time units: an overdamped contact creeps back to x = 0 and never rebounds.
    for (long i = 0; i < 10000000; ++i)
    {
      const double k1x = v, k1v = accel(x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
      const double x1 = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      const double v1 = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
      if (i > 0 && x1 <= 0.0)
      {
        // The end: the speed where x crosses 0, by linear interpolation within the step.
        const double s = x / (x - x1);
        return -(v + s * (v1 - v));
      }
      x = x1;
      v = v1;
    }
    return 0.0;
  }

  double restitution_alpha(const double e)
  {
    if (!(e > 0.0 && e <= 1.0))
      throw std::invalid_argument("material/restitution = " + std::to_string(e) + ": must lie in (0, 1]");
    if (e == 1.0)
      return 0.0;
    // One solve per value: a run builds a few laws, a stepper two.
    static std::map<double, double> solved;
    if (const auto found = solved.find(e); found != solved.end())
      return found->second;
    // e(alpha) falls from 1 at alpha = 0; the bracket grows until it holds e.
    double lo = 0.0, hi = 1.0;
    while (restitution_of_alpha(hi) > e)
      hi *= 2.0;
    for (int i = 0; i < 60 && hi - lo > 1e-12 * hi; ++i)
    {
      const double mid = 0.5 * (lo + hi);
      (restitution_of_alpha(mid) > e ? lo : hi) = mid;
    }
    return solved[e] = 0.5 * (lo + hi);
  }
} // namespace pdamp::dem
