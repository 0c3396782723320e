#include "coupling/answer_error.h"

#include "core/invalid_parameter.h"
#include "dem/step_accuracy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pdamp::coupling
{
  namespace
  {
    // Measured bounds (docs/speed-accuracy/README.md; scripts/sa/common.py, sensitivity_bound):
    // the largest (|change| + 2 s.e.) / envelope over a scene's steps whose envelope at the
    // typical impact is at least 3 %, the change being the ensemble mean's against the finest
    // step's. Tip amplitude, part (g), lumped beam, fill simulated, the larger of a count's
    // bouncing and riding scenes: 1 sphere (400mV thrown), 64 (400mV bouncing: 0.118; 200mV
    // riding: 0.032), 512 (400mV bouncing).
    struct MeasuredSensitivity
    {
      double spheres;
      double bound;
    };
    constexpr std::array<MeasuredSensitivity, 3> tip_amplitude_sensitivity{
      {{1.0, 0.356}, {64.0, 0.118}, {512.0, 0.0605}}};
    // Dissipated power, part (b): the largest of the 5 g gases' (512 hertz-mindlin 1.74, 64
    // olson 1.14, 64 hertz-mindlin 0.89). The 64 bed riding at 0.8 g is left out: its micro-slip
    // power moves 4-14 % between steps without a trend down to 62.5 ns, a spread no step meets.
    constexpr double dissipated_power_sensitivity = 1.74;
  } // namespace

  std::string answer_name(const ReportedAnswer answer)
  {
    return answer == ReportedAnswer::tip_amplitude ? "tip amplitude" : "dissipated power";
  }

  double typical_impact_speed(const double cavity_speed) { return 2.0 * cavity_speed; }

  double answer_sensitivity(const ReportedAnswer answer, const std::size_t spheres)
  {
    if (answer == ReportedAnswer::dissipated_power)
      return dissipated_power_sensitivity;
    const auto&  t = tip_amplitude_sensitivity;
    const double n = std::clamp(static_cast<double>(spheres), t.front().spheres, t.back().spheres);
    std::size_t  k = 0;
    while (k + 2 < t.size() && n > t[k + 1].spheres)
      ++k;
    const double s = std::log(n / t[k].spheres) / std::log(t[k + 1].spheres / t[k].spheres);
    return t[k].bound * std::pow(t[k + 1].bound / t[k].bound, s);
  }

  double predicted_answer_error(const dem::MaterialParameters& material, const ReportedAnswer answer,
                                const std::size_t spheres, const double typical_steps)
  {
    return std::min(1.0, answer_sensitivity(answer, spheres) * dem::predicted_impact_error(material, typical_steps));
  }

  double answer_step(const dem::MaterialParameters& material, const ReportedAnswer answer, const std::size_t spheres,
                     const double typical_collision_time, const double accuracy)
  {
    if (!(accuracy > 0.0 && accuracy < 1.0))
      reject_parameter("time/accuracy", accuracy, "must lie between 0 and 1");
    // The envelope is 1 below its first measured step count: an answer that a fully unresolved
    // impact moves by less than `accuracy` does not bound the step (the stability margin does).
    const double per_impact = accuracy / answer_sensitivity(answer, spheres);
    if (per_impact >= 1.0)
      return std::numeric_limits<double>::infinity();
    return typical_collision_time / dem::steps_for_accuracy(material, per_impact);
  }
} // namespace pdamp::coupling
