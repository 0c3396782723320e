#include "dem/impact_bound.h"

#include "core/invalid_parameter.h"
#include "dem/contact_law_registry.h"
#include "dem/impact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdamp::dem
{
  namespace
  {
    constexpr double inf = std::numeric_limits<double>::infinity();

    /// Speeds of the restitution curve: 6 per decade from 1 mm/s to 31.6 m/s. A resolved wall
    /// impact at 30 m/s overlaps ~3 % of R (Hertz, v^0.8), inside the overlap guard's 10 %.
    std::vector<double> curve_speeds()
    {
      std::vector<double> v;
      for (int k = 0; k <= 27; ++k)
        v.push_back(1e-3 * std::pow(10.0, k / 6.0));
      return v;
    }

    /// Speeds are scanned on a geometric grid of this ratio, then bisected to this relative width.
    constexpr double scan_ratio = 1.005, bisected = 1e-10;

    /**
     * @brief The largest w in (0, top] with gains(w), found from above (inf when gains(top)): a
     * scan down from top to the first gaining grid point, then bisection in its cell. A gaining
     * stretch narrower than a cell above it could be missed; the pumping's gain falls smoothly
     * with w (v + phi(w + v) - w, phi's slope e < 1).
     */
    template <class Gains>
    double largest_root(const Gains& gains, const double top)
    {
      if (gains(top))
        return inf;
      double hi = top, lo = top / scan_ratio;
      while (lo > 1e-9 && !gains(lo))
      {
        hi = lo;
        lo /= scan_ratio;
      }
      if (lo <= 1e-9)
        return 0.0;
      while (hi - lo > bisected * hi)
      {
        const double mid = 0.5 * (lo + hi);
        (gains(mid) ? lo : hi) = mid;
      }
      return hi;
    }

    /**
     * @brief The least x >= x0 with f(x) <= x for a non-decreasing f (the limit of x -> f(x)
     * from x0), scanned up from x0 and bisected; inf if none up to top.
     */
    template <class F>
    double least_fixed_point(const F& f, const double x0, const double top)
    {
      double lo = x0, hi = x0;
      while (f(hi) > hi)
      {
        if (hi > top)
          return inf;
        lo = hi;
        hi *= scan_ratio;
      }
      if (hi == x0)
        return x0;
      while (hi - lo > bisected * hi)
      {
        const double mid = 0.5 * (lo + hi);
        (f(mid) > mid ? lo : hi) = mid;
      }
      return hi;
    }
  } // namespace

  WallRestitution::WallRestitution(const MaterialParameters& material, const std::vector<double>& diameters)
    : speed_(curve_speeds())
  {
    if (diameters.empty())
      reject_parameter("particles/count", 0, "no sphere to bound the impacts of");
    const auto [lo, hi] = std::minmax_element(diameters.begin(), diameters.end());
    std::vector<double> sizes{*lo};
    if (*hi > *lo)
      sizes.push_back(*hi);
    e_.assign(speed_.size(), 0.0);
    for (const double d : sizes)
    {
      // The law's collision time of this sphere, for the measuring step.
      Particles one;
      one.add(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.5 * d, material.density);
      StepperSetup setup;
      setup.material    = material;
      setup.inside_size = Eigen::Vector3d::Constant(4.0 * d);
      const auto probe  = make_stepper(std::move(one), setup);
      for (std::size_t k = 0; k < speed_.size(); ++k)
      {
        ImpactParameters impact;
        impact.speed = speed_[k];
        const double dt = probe->collision_time(speed_[k]) / 100.0;
        e_[k]           = std::max(e_[k], run_impact(impact, material, d, dt).restitution);
      }
    }
    // Below the first speed e <= 1 (the step is resolved there), so a rebound of at most the
    // impact speed itself: the running maximum starts at speed_[0].
    rebound_.resize(speed_.size());
    double best = speed_.front();
    for (std::size_t k = 0; k < speed_.size(); ++k)
      rebound_[k] = best = std::max(best, e_[k] * speed_[k]);
  }

  WallRestitution::WallRestitution(const double e) : speed_(curve_speeds()), e_(speed_.size(), e)
  {
    if (!(e >= 0.0 && e < 1.0))
      reject_parameter("restitution", e, "must lie in [0, 1)");
    rebound_.resize(speed_.size());
    for (std::size_t k = 0; k < speed_.size(); ++k)
      rebound_[k] = std::max(speed_.front(), e * speed_[k]);
  }

  double WallRestitution::operator()(const double speed) const
  {
    if (speed <= speed_.front())
      return e_.front();
    if (speed >= speed_.back())
      return e_.back();
    const auto   k = static_cast<std::size_t>(std::upper_bound(speed_.begin(), speed_.end(), speed) - speed_.begin()) - 1;
    const double s = std::log(speed / speed_[k]) / std::log(speed_[k + 1] / speed_[k]);
    return e_[k] + s * (e_[k + 1] - e_[k]);
  }

  double WallRestitution::largest_rebound(const double speed) const
  {
    if (speed <= speed_.front())
      return speed;
    if (speed > speed_.back())
      return speed; // nothing measured: e <= 1 is all that is known
    // Between two samples e varies by well under 1 % while v grows by 47 %: e v rises, and its
    // value at `speed` with the samples' running maximum is the maximum up to it.
    const auto k = static_cast<std::size_t>(std::upper_bound(speed_.begin(), speed_.end(), speed) - speed_.begin()) - 1;
    return std::max(rebound_[k], (*this)(speed) * speed);
  }

  ImpactSpeeds largest_impact_speeds(const CavityShaking& c, const double gap, const double gravity,
                                     const WallRestitution& e)
  {
    if (!(c.speed >= 0.0) || !std::isfinite(c.speed))
      reject_parameter("cavity speed", c.speed, "must be finite and not negative");
    if (!(c.amplitude >= 0.0) || !std::isfinite(c.amplitude))
      reject_parameter("cavity amplitude", c.amplitude, "must be finite and not negative");
    if (!(gap >= 0.0) || !std::isfinite(gap))
      reject_parameter("cavity gap", gap, "must be finite and not negative");
    const double v = c.speed, g = std::abs(gravity), top = e.largest_speed();
    const double z_max = 2.0 * g * (gap + 2.0 * c.amplitude); // 2 g x the ground-frame height range
    ImpactSpeeds out{inf, inf};

    // Ground frame. With w = sqrt(q - 2 g z) the speed at an impact, next(q, z) <= q reads
    // v + phi(w + v) <= w: q* = w*^2 + z_max keeps every impact at w >= w*, the largest speed
    // where a rebound can still gain (v + phi(w + v) > w); from rest (q = z_max) no flight gets
    // beyond it. For a constant e, w* = (1 + e)/(1 - e) v.
    const auto gains = [&](const double w) { return v + e.largest_rebound(w + v) > w; };
    const double w_star = largest_root(gains, top - v); // w + v within the measured speeds
    if (w_star <= top)
    {
      const double u = std::sqrt(w_star * w_star + z_max);
      out          = {u + v, 2.0 * u};
    }

    // Cavity frame: S, the largest relative impact speed, is the least S >= next(0) with
    // max over sigma <= phi(S) of next(sigma) <= S. next(sigma) over a cell [s0, s1] of a grid is
    // bounded by the ground-frame flight from s1, or, for a crossing (s0^2 > 2 G gap), by the
    // energy bound at s1 and the velocity change over the longest crossing time, that from s0.
    const double G        = g + c.omega * v;
    const double crossing = 2.0 * G * gap;
    const auto   ground   = [&](const double s) { return v + std::sqrt((s + v) * (s + v) + z_max); };
    const auto   cell = [&](const double s0, const double s1) {
      double n = ground(s1);
      if (s0 * s0 > crossing && G > 0.0)
      {
        const double T = (s0 - std::sqrt(s0 * s0 - crossing)) / G;
        n = std::min({n, std::sqrt(s1 * s1 + crossing), s1 + g * T + std::min(2.0 * v, c.omega * v * T)});
      }
      return n;
    };
    // Cells from 0 to sigma: a geometric grid from sigma / 1e6 up (the first cell from 0).
    constexpr int       n_s = 256;
    std::vector<double> at(n_s + 1);
    for (int j = 0; j <= n_s; ++j)
      at[j] = std::pow(1e-6, 1.0 - double(j) / n_s);
    const auto next = [&](const double sigma) {
      double worst = cell(0.0, sigma * at[0]);
      for (int j = 0; j < n_s; ++j)
        worst = std::max(worst, cell(sigma * at[j], sigma * at[j + 1]));
      return worst;
    };
    const double s = least_fixed_point([&](const double x) { return next(e.largest_rebound(x)); }, ground(0.0), top);
    if (s <= top)
    {
      out.wall = std::min(out.wall, s);
      out.pair = std::min(out.pair, 2.0 * s);
    }
    return out;
  }
} // namespace pdamp::dem
