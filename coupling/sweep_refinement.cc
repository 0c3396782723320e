#include "coupling/sweep_refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdamp::coupling
{
  namespace
  {
    std::size_t largest(const std::vector<CurvePoint>& c)
    {
      std::size_t p = 0;
      for (std::size_t i = 1; i < c.size(); ++i)
        if (c[i].amplitude > c[p].amplitude)
          p = i;
      return p;
    }

    /// Frequency where the curve between points i and j (adjacent) crosses `level`.
    double crossing(const CurvePoint& a, const CurvePoint& b, const double level)
    {
      if (a.amplitude == b.amplitude)
        return 0.5 * (a.frequency + b.frequency);
      const double s = (level - a.amplitude) / (b.amplitude - a.amplitude);
      return a.frequency + std::clamp(s, 0.0, 1.0) * (b.frequency - a.frequency);
    }
  } // namespace

  CurvePeak curve_peak(const std::vector<CurvePoint>& c)
  {
    CurvePeak r;
    if (c.empty())
      return r;
    const std::size_t p = largest(c), n = c.size();
    r.frequency         = c[p].frequency;
    r.amplitude         = c[p].amplitude;
    r.amplitude_stderr  = c[p].error;
    r.interior          = p > 0 && p + 1 < n;
    r.frequency_bracket = r.interior ? 0.5 * (c[p + 1].frequency - c[p - 1].frequency)
                                     : std::numeric_limits<double>::quiet_NaN();

    const double level = c[p].amplitude / std::sqrt(2.0);
    double       left = std::numeric_limits<double>::quiet_NaN(), right = left;
    for (std::size_t i = p; i-- > 0;)
      if (c[i].amplitude <= level)
      {
        left = crossing(c[i], c[i + 1], level);
        break;
      }
    for (std::size_t i = p + 1; i < n; ++i)
      if (c[i].amplitude <= level)
      {
        right = crossing(c[i - 1], c[i], level);
        break;
      }
    if (std::isfinite(left) && std::isfinite(right))
      r.half_power_width = right - left;
    else if (std::isfinite(left))
      r.half_power_width = 2.0 * (r.frequency - left);
    else if (std::isfinite(right))
      r.half_power_width = 2.0 * (right - r.frequency);
    else
      r.half_power_width = c.back().frequency - c.front().frequency;
    return r;
  }

  std::vector<double> refinement_frequencies(const std::vector<CurvePoint>& c, const RefinementRules& rules)
  {
    std::vector<double> wanted;
    if (c.size() < 2)
      return wanted;
    const CurvePeak   peak = curve_peak(c);
    const std::size_t p    = largest(c);
    const double      h    = rules.peak_resolution * peak.half_power_width;
    const auto halve = [&](const std::size_t i) { wanted.push_back(0.5 * (c[i].frequency + c[i + 1].frequency)); };

    if (peak.interior)
    {
      // Resolved when both neighbours lie within the amplitude resolution of the peak (or their
      // difference is noise): no point between them can then rise above it by more than that.
      const auto level = [&](const std::size_t i) {
        return std::abs(c[p].amplitude - c[i].amplitude) <=
               std::max(2.0 * std::hypot(c[p].error, c[i].error), rules.amplitude_resolution * c[p].amplitude);
      };
      const bool flat = level(p - 1) && level(p + 1);
      if (c[p].frequency - c[p - 1].frequency > h || !flat)
        halve(p - 1);
      if (c[p + 1].frequency - c[p].frequency > h || !flat)
        halve(p);
    }
    for (std::size_t i = 0; i + 1 < c.size(); ++i)
    {
      const double step = std::abs(c[i + 1].amplitude - c[i].amplitude);
      const double noise = 3.0 * std::hypot(c[i].error, c[i + 1].error);
      if (step > rules.jump_fraction * peak.amplitude && step > noise && c[i + 1].frequency - c[i].frequency > h)
        halve(i);
    }

    std::sort(wanted.begin(), wanted.end());
    std::vector<double> kept;
    for (const double f : wanted)
    {
      bool clear = kept.empty() || f - kept.back() >= rules.min_step;
      for (const CurvePoint& q : c)
        clear = clear && std::abs(q.frequency - f) >= rules.min_step;
      if (clear)
        kept.push_back(f);
    }
    return kept;
  }
} // namespace pdamp::coupling
