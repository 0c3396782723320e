// The answer's step-error model (coupling/answer_error.h): what time/dt = auto picks its step
// from, read back consistently. What the model is measured against is the speed-accuracy study's
// parts (b) and (g) (docs/speed-accuracy/README.md); here only its own arithmetic is checked.
#include "coupling/answer_error.h"
#include "dem/step_accuracy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace pdamp::coupling;

namespace
{
  pdamp::dem::MaterialParameters olson()
  {
    pdamp::dem::MaterialParameters m;
    m.contact_law = "olson";
    return m;
  }
} // namespace

TEST(AnswerError, TheTypicalImpactIsTwiceTheCavitySpeed)
{
  EXPECT_DOUBLE_EQ(typical_impact_speed(0.08), 0.16);
  EXPECT_DOUBLE_EQ(typical_impact_speed(0.0), 0.0);
}

TEST(AnswerError, TheTipAmplitudesSensitivityFallsWithTheSphereCountAndIsHeldBeyondTheMeasured)
{
  const double s1 = answer_sensitivity(ReportedAnswer::tip_amplitude, 1);
  const double s64 = answer_sensitivity(ReportedAnswer::tip_amplitude, 64);
  const double s512 = answer_sensitivity(ReportedAnswer::tip_amplitude, 512);
  EXPECT_GT(s1, s64);
  EXPECT_GE(s64, s512);
  EXPECT_GT(s512, 0.0);
  // Between two measured counts: log-log, so 8 spheres is the geometric mean of 1 and 64's.
  EXPECT_NEAR(answer_sensitivity(ReportedAnswer::tip_amplitude, 8), std::sqrt(s1 * s64), 1e-12 * s1);
  EXPECT_DOUBLE_EQ(answer_sensitivity(ReportedAnswer::tip_amplitude, 4096), s512);
  EXPECT_DOUBLE_EQ(answer_sensitivity(ReportedAnswer::tip_amplitude, 0), s1);
  // The power's is one bound for every fill.
  EXPECT_DOUBLE_EQ(answer_sensitivity(ReportedAnswer::dissipated_power, 1),
                   answer_sensitivity(ReportedAnswer::dissipated_power, 512));
}

TEST(AnswerError, ThePredictionIsTheSensitivityTimesThePerImpactEnvelopeAtMostOne)
{
  const auto m = olson();
  for (const double n : {4.0, 8.0, 20.0, 60.0})
    EXPECT_DOUBLE_EQ(predicted_answer_error(m, ReportedAnswer::tip_amplitude, 64, n),
                     answer_sensitivity(ReportedAnswer::tip_amplitude, 64) * pdamp::dem::predicted_impact_error(m, n));
  EXPECT_LE(predicted_answer_error(m, ReportedAnswer::dissipated_power, 64, 2.0), 1.0);
}

TEST(AnswerError, TheAnswerStepMeetsTheAccuracyAndNoCoarserStepDoes)
{
  const auto   m   = olson();
  const double t_c = 5e-6; // a 1.59 mm sphere's typical contact at ~0.17 m/s
  for (const ReportedAnswer a : {ReportedAnswer::tip_amplitude, ReportedAnswer::dissipated_power})
    for (const double accuracy : {1e-4, 1e-3, 1e-2})
    {
      const double dt = answer_step(m, a, 64, t_c, accuracy);
      if (!std::isfinite(dt))
        continue;
      EXPECT_LE(predicted_answer_error(m, a, 64, t_c / dt), accuracy * (1.0 + 1e-9)) << accuracy;
      EXPECT_GT(predicted_answer_error(m, a, 64, t_c / (1.02 * dt)), accuracy) << accuracy;
    }
}

TEST(AnswerError, AnAnswerThatNoImpactErrorCanMoveBeyondTheAccuracyDoesNotBoundTheStep)
{
  // The envelope is at most 1: with the sensitivity at or below time/accuracy the answer step
  // is unbounded and the stability margin alone sets auto (coupling/step_choice.h).
  const auto   m = olson();
  const double s = answer_sensitivity(ReportedAnswer::tip_amplitude, 512);
  ASSERT_LT(s, 0.5) << "the 512 bed's measured bound";
  EXPECT_EQ(answer_step(m, ReportedAnswer::tip_amplitude, 512, 3e-6, 1.01 * s), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isfinite(answer_step(m, ReportedAnswer::tip_amplitude, 512, 3e-6, 0.99 * s)));
  EXPECT_THROW(answer_step(m, ReportedAnswer::tip_amplitude, 64, 3e-6, 0.0), std::invalid_argument);
  EXPECT_THROW(answer_step(m, ReportedAnswer::tip_amplitude, 64, 3e-6, 1.0), std::invalid_argument);
}
