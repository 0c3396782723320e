// The step-accuracy rule (dem/step_accuracy.h): the measured envelope read back consistently,
// and the automatic step checked against fresh impacts: at the step chosen for an accuracy, the
// energy lost per impact is within it.
#include "dem/impact.h"
#include "dem/step_accuracy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <stdexcept>
#include <string>

using namespace pdamp::dem;

namespace
{
  MaterialParameters law(const char* name, OlsonIncrement increment = OlsonIncrement::midpoint)
  {
    MaterialParameters m;
    m.contact_law     = name;
    m.olson_increment = increment;
    return m;
  }

  /// An impact the step rule is checked on: law, load increment, target, diameter [m], speed [m/s].
  struct Case
  {
    const char*    law;
    OlsonIncrement increment;
    ImpactTarget   target;
    double         diameter, speed;
  };

  /// Relative error of 1 - e^2 at t_c / steps_for_accuracy(accuracy), against the impact at 2.5 ns.
  double loss_error_at_auto_step(const Case& c, const double accuracy)
  {
    const MaterialParameters m = law(c.law, c.increment);
    ImpactParameters         ip;
    ip.target              = c.target;
    ip.speed               = c.speed;
    const ImpactResult ref = run_impact(ip, m, c.diameter, 2.5e-9);
    const ImpactResult r   = run_impact(ip, m, c.diameter, ref.collision_time_s / steps_for_accuracy(m, accuracy));
    const double       loss = 1.0 - ref.restitution * ref.restitution;
    return std::abs((1.0 - r.restitution * r.restitution) - loss) / loss;
  }
} // namespace

TEST(StepAccuracy, PredictedErrorFallsWithStepsAndIsOneWhenUnresolved)
{
  for (const auto& m : {law("olson"), law("olson", OlsonIncrement::exact), law("hertz-mindlin")})
  {
    EXPECT_EQ(predicted_impact_error(m, 2.9), 1.0) << m.contact_law;
    double last = 1.0;
    for (double n = 3.0; n < 1000.0; n *= 1.1)
    {
      const double e = predicted_impact_error(m, n);
      EXPECT_LE(e, last * (1.0 + 1e-12)) << m.contact_law << " at " << n << " steps";
      EXPECT_GT(e, 0.0);
      last = e;
    }
  }
}

TEST(StepAccuracy, StepsForAccuracyInvertsThePrediction)
{
  for (const auto& m : {law("olson"), law("olson", OlsonIncrement::exact), law("hertz-mindlin")})
    for (const double a : {0.3, 0.1, 0.03, 0.01, 0.003, 0.001, 1e-4})
    {
      const double n = steps_for_accuracy(m, a);
      // The fewest steps that meet it: the prediction at n is a (to rounding, 1e-9), a little
      // fewer steps miss it unless n is the table's first entry.
      EXPECT_LE(predicted_impact_error(m, n), a * (1.0 + 1e-9)) << m.contact_law << " " << a;
      if (n > 3.0)
      {
        EXPECT_GT(predicted_impact_error(m, 0.99 * n), a) << m.contact_law << " " << a;
      }
    }
  EXPECT_THROW(steps_for_accuracy(law("olson"), 0.0), std::invalid_argument);
  EXPECT_THROW(steps_for_accuracy(law("olson"), 1.0), std::invalid_argument);
}

TEST(StepAccuracy, TheAutomaticStepMeetsTheAccuracyOnFreshImpacts)
{
  // Impacts that were not all in the table's measurement (other speeds and sizes): at
  // t_c / steps_for_accuracy(a) the relative error of 1 - e^2 against a 2.5 ns reference is at
  // most a: the measured envelope with its margin (dem/step_accuracy.cc) bounds impacts that
  // were not among those measured.
  const Case cases[] = {{"olson", OlsonIncrement::midpoint, ImpactTarget::sphere, 0.79e-3, 0.7},
                        {"olson", OlsonIncrement::midpoint, ImpactTarget::wall, 1.2e-3, 0.2},
                        {"olson", OlsonIncrement::exact, ImpactTarget::wall, 3.0e-3, 0.08},
                        {"hertz-mindlin", OlsonIncrement::midpoint, ImpactTarget::sphere, 1.59e-3, 0.5},
                        {"hertz-mindlin", OlsonIncrement::midpoint, ImpactTarget::wall, 6.35e-3, 0.15}};
  for (const Case& c : cases)
    for (const double a : {0.1, 0.03, 0.01, 0.003})
      EXPECT_LE(loss_error_at_auto_step(c, a), a)
        << c.law << " " << c.diameter << " m at " << c.speed << " m/s, accuracy " << a;
}

TEST(StepAccuracy, TheAutomaticStepSitsAtTheKneeNotFinerThanNeeded)
{
  // The other side of the previous test: auto must not buy its accuracy with a step far finer
  // than needed. Over a spread of impacts (laws, targets, sizes 0.79-6.35 mm, 0.05-1 m/s), the
  // worst error at the automatic step is at least a third of the accuracy asked for: the
  // envelope is the worst measured impact times a 1.25 margin, and the error falls about as
  // (steps)^-1.5, so a third is at most ~2x more steps than the worst impact needs
  // (docs/speed-accuracy, chart (e1): auto at or below every impact's 3 % step, above its 1 % step for most).
  // Measured worst / accuracy: olson 0.62, 0.52, 0.63, hertz-mindlin 0.77, 0.55, 0.87 for 10, 3, 1 %.
  const Case cases[] = {{"olson", OlsonIncrement::midpoint, ImpactTarget::wall, 0.79e-3, 1.0},
                        {"olson", OlsonIncrement::midpoint, ImpactTarget::sphere, 0.79e-3, 0.5},
                        {"olson", OlsonIncrement::exact, ImpactTarget::wall, 1.59e-3, 0.05},
                        {"olson", OlsonIncrement::midpoint, ImpactTarget::wall, 6.35e-3, 0.2},
                        {"hertz-mindlin", OlsonIncrement::midpoint, ImpactTarget::wall, 0.79e-3, 1.0},
                        {"hertz-mindlin", OlsonIncrement::midpoint, ImpactTarget::sphere, 1.59e-3, 0.1}};
  for (const double a : {0.1, 0.03, 0.01})
    for (const char* name : {"olson", "hertz-mindlin"})
    {
      double worst = 0.0;
      for (const Case& c : cases)
      {
        if (std::string(c.law) != name)
          continue;
        worst = std::max(worst, loss_error_at_auto_step(c, a));
      }
      EXPECT_GE(worst, a / 3.0) << name << ", accuracy " << a;
      EXPECT_LE(worst, a) << name << ", accuracy " << a;
    }
}
