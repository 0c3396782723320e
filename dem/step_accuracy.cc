#include "dem/step_accuracy.h"

#include "core/invalid_parameter.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pdamp::dem
{
  namespace
  {
    /// Steps per contact of the envelope (docs/speed-accuracy/impacts.md).
    constexpr std::array<double, 17> steps_table = {3, 4, 5, 6, 8, 10, 13, 16, 20, 25, 32, 40, 50, 64, 80, 100, 128};
    // Worst relative error of 1 - e^2 at n or more steps per contact, measured by
    // `scripts/speed_accuracy.py --parts a` (2026-12-17: walls and pairs, 0.79 / 1.59 / 6.35 mm,
    // 0.05-1 m/s in 9 speeds, dt 10 ns - 1 us and t_c / 2 ... t_c / 32, reference dt 2.5 ns).
    // The sizes collapse on t_c / dt but for olson's coarse end: a step of several relaxation
    // times tau1 (6.35 mm at <= 8 steps) loses more, and the envelope keeps that worst case.
    constexpr std::array<double, 17> olson_midpoint = {0.658, 0.592, 0.431, 0.272, 0.142, 0.103,
                                                       0.0435, 0.0329, 0.0249, 0.0186, 0.00878, 0.0048,
                                                       0.00369, 0.00242, 0.00135, 0.000781, 0.000451};
    constexpr std::array<double, 17> olson_exact = {0.724, 0.578, 0.408, 0.268, 0.137, 0.0972,
                                                    0.0411, 0.0319, 0.0237, 0.0179, 0.00839, 0.00456,
                                                    0.00349, 0.00234, 0.00131, 0.000763, 0.000447};
    constexpr std::array<double, 17> hertz_mindlin = {0.256, 0.163, 0.117, 0.0893, 0.0577, 0.0407,
                                                      0.0311, 0.0222, 0.0186, 0.0133, 0.00982, 0.00728,
                                                      0.00561, 0.00411, 0.00307, 0.00254, 0.00182};

    // The envelope is the worst of the measured impacts; impacts between them (other speeds and
    // sizes, tests/dem/step_accuracy_test.cc) exceeded a first 4-speed envelope by up to 13 %
    // (1.59 mm hertz-mindlin pair at 0.5 m/s: 0.34 % against 0.30 %) and this 9-speed one by
    // 3.4 %, because the error at a given step depends on where the samples fall in the
    // contact. The prediction carries a margin above both.
    constexpr double envelope_margin = 1.25;

    const std::array<double, 17>& envelope(const MaterialParameters& m)
    {
      if (m.contact_law == "hertz-mindlin")
        return hertz_mindlin;
      return m.olson_increment == OlsonIncrement::exact ? olson_exact : olson_midpoint;
    }

    /// log-log interpolation between entries k and k + 1 of (x, y) at x.
    double loglog(const std::array<double, 17>& x, const std::array<double, 17>& y, std::size_t k, double at)
    {
      const double s = std::log(at / x[k]) / std::log(x[k + 1] / x[k]);
      return y[k] * std::pow(y[k + 1] / y[k], s);
    }
  } // namespace

  double predicted_impact_error(const MaterialParameters& material, const double steps)
  {
    const auto& e = envelope(material);
    const auto& n = steps_table;
    if (!(steps >= n.front()))
      return 1.0;
    for (std::size_t k = 0; k + 1 < n.size(); ++k)
      if (steps <= n[k + 1])
        return std::min(1.0, envelope_margin * loglog(n, e, k, steps));
    // Beyond 128 steps: the slope of the last measured decade (32 -> 128 steps).
    const double slope = std::log(e[16] / e[10]) / std::log(n[16] / n[10]);
    return envelope_margin * e[16] * std::pow(steps / n[16], slope);
  }

  double steps_for_accuracy(const MaterialParameters& material, double accuracy)
  {
    if (!(accuracy > 0.0 && accuracy < 1.0))
      reject_parameter("time/accuracy", accuracy, "must lie between 0 and 1");
    const auto& e = envelope(material);
    const auto& n = steps_table;
    accuracy /= envelope_margin;
    if (accuracy >= e.front())
      return n.front();
    for (std::size_t k = 0; k + 1 < n.size(); ++k)
      if (e[k + 1] <= accuracy && e[k + 1] < e[k])
      {
        // Invert the log-log segment k.
        const double s = std::log(accuracy / e[k]) / std::log(e[k + 1] / e[k]);
        return n[k] * std::pow(n[k + 1] / n[k], s);
      }
    const double slope = std::log(e[16] / e[10]) / std::log(n[16] / n[10]);
    return n[16] * std::pow(accuracy / e[16], 1.0 / slope);
  }
} // namespace pdamp::dem
