#include "dem/step_accuracy.h"

#include "core/invalid_parameter.h"
#include "dem/contact_law_registry.h"
#include "dem/step_envelopes.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pdamp::dem
{
  namespace
  {
    // The envelope is the worst of the measured impacts; impacts between them (other speeds and
    // sizes, tests/dem/step_accuracy_test.cc) exceeded a first 4-speed envelope by up to 13 %
    // (1.59 mm hertz-mindlin pair at 0.5 m/s: 0.34 % against 0.30 %) and this 9-speed one by
    // 3.4 %, because the error at a given step depends on where the samples fall in the
    // contact. The prediction carries a margin above both.
    constexpr double envelope_margin = 1.25;

    /// The law's own measured envelope, from its registry row.
    const std::array<double, 17>& envelope(const MaterialParameters& m)
    {
      const ContactLawEntry* law = find_contact_law(m.contact_law);
      if (!law)
        reject_parameter("material/contact_law", m.contact_law, "is not a registered contact law");
      return law->step_envelope(m).error;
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
    const auto& n = envelope_steps;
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
    const auto& n = envelope_steps;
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
