// The estimator of a characterised cell (coupling/fill_characterization.h) on cycles whose
// answer is known, and the ensemble of fills.
#include "coupling/fill_characterization.h"

#include "core/constants.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

using namespace pdamp;
using namespace pdamp::coupling;

namespace
{
  /// Cycles of a fill of mass m with apparent mass M* (normalised) under a = Re(i A w^2 e^{iwt}):
  /// F1 = m M* a1; the cycle dissipates what the walls put in, T/2 Re(F1 conj(a1 / (i w))).
  std::vector<dem::ShakeCycle> cycles_of(const std::complex<double> apparent, const double m, const double A,
                                         const double f, const std::size_t n, const double wobble = 0.0)
  {
    const double                 w = two_pi * f, T = 1.0 / f;
    std::vector<dem::ShakeCycle> cycles;
    for (std::size_t c = 0; c < n; ++c)
    {
      // A wobble of alternating sign about the apparent mass: batches of one cycle see it.
      const std::complex<double> mc = apparent + (c % 2 == 0 ? wobble : -wobble);
      const std::complex<double> a1(0.0, A * w * w);
      const std::complex<double> f1 = m * mc * a1;
      const double               W  = 0.5 * T * (f1 * std::conj(a1 / std::complex<double>(0.0, w))).real();
      cycles.push_back({f1, a1, 0.5 * W, 0.25 * W, 0.25 * W, W, 0.0, 0.5, 0.0, 0.0, 1.0});
    }
    return cycles;
  }
} // namespace

TEST(FillCharacterization, TheEstimatorReturnsTheApparentMassItIsGiven)
{
  // M* = 0.8 - 0.3 i: loss factor 0.375, and the walls' power -1/2 w^3 A^2 m Im M*; every cycle
  // alike, so the batch errors are rounding.
  const std::complex<double> apparent(0.8, -0.3);
  const double               m = 2.7e-3, A = 1e-4, f = 38.0, w = two_pi * f;
  const CharacterizationCell cell{2.0, f, false, 0};
  const CellEstimate         e = estimate_cell(cell, m, A, cycles_of(apparent, m, A, f, 16));
  EXPECT_NEAR(e.apparent_mass_re, 0.8, 1e-12);
  EXPECT_NEAR(e.apparent_mass_im, -0.3, 1e-12);
  EXPECT_NEAR(e.loss_factor, 0.375, 1e-12);
  EXPECT_NEAR(e.apparent_mass_magnitude(), std::abs(apparent), 1e-12);
  EXPECT_NEAR(e.apparent_mass_phase_rad(), std::arg(apparent), 1e-12);
  const double P = -0.5 * w * w * w * A * A * m * apparent.imag();
  EXPECT_NEAR(e.first_harmonic_power_w, P, 1e-12 * P);
  EXPECT_NEAR(e.power_w, P, 1e-12 * P) << "the cycles dissipate what the walls put in";
  EXPECT_NEAR(e.power_normal_w, 0.5 * P, 1e-12 * P);
  EXPECT_LT(e.apparent_mass_re_stderr, 1e-12);
  EXPECT_EQ(e.cycles, 16u);
}

TEST(FillCharacterization, BatchErrorsSeeTheCycleToCycleSpread)
{
  // 8 batches of one cycle each, alternating +-0.05 about M*: the batch means' standard error is
  // 0.05 sqrt(8/7) / sqrt(8) exactly (sample standard deviation over sqrt n).
  const double               m = 1e-3, A = 1e-4, f = 38.0;
  const CharacterizationCell cell{3.0, f, false, 0};
  const CellEstimate         e = estimate_cell(cell, m, A, cycles_of({0.6, -0.4}, m, A, f, 8, 0.05));
  EXPECT_NEAR(e.apparent_mass_re, 0.6, 1e-12);
  EXPECT_NEAR(e.apparent_mass_re_stderr, 0.05 * std::sqrt(8.0 / 7.0) / std::sqrt(8.0), 1e-12);
  EXPECT_THROW((void)estimate_cell(cell, m, A, cycles_of({0.6, -0.4}, m, A, f, 7)), std::invalid_argument);
}

TEST(FillCharacterization, AnEnsembleTakesTheLargerOfSpreadAndOwnErrors)
{
  CellEstimate a, b;
  a.apparent_mass_re        = 0.9;
  b.apparent_mass_re        = 0.7;
  a.apparent_mass_re_stderr = b.apparent_mass_re_stderr = 1e-4; // small: the spread decides
  a.loss_factor             = b.loss_factor             = 0.5;
  a.loss_factor_stderr      = b.loss_factor_stderr      = 0.1; // equal values: their own errors decide
  a.fills = b.fills = 1;
  a.wall_time_s = 1.0;
  b.wall_time_s = 2.0;
  const CellEstimate e = combine_fills({a, b});
  EXPECT_EQ(e.fills, 2u);
  EXPECT_NEAR(e.apparent_mass_re, 0.8, 1e-12);
  EXPECT_NEAR(e.apparent_mass_re_stderr, 0.1, 1e-12); // sd 0.1414 / sqrt 2
  EXPECT_NEAR(e.loss_factor_stderr, std::sqrt(2.0) * 0.1 / 2.0, 1e-12);
  EXPECT_NEAR(e.wall_time_s, 3.0, 1e-12);
  EXPECT_THROW((void)combine_fills({}), std::invalid_argument);
}

TEST(FillCharacterization, ACellsCaseHoldsWholeCyclesWithAMargin)
{
  CaseParameters p;
  p.characterize.ring_in      = 3;
  p.characterize.ring_in_time = 0.0;
  p.characterize.cycles       = 10;
  const CaseParameters c = cell_case(p, {2.5, 40.0, false, 2});
  const double         w = two_pi * 40.0;
  EXPECT_NEAR(c.shake.amplitude * w * w / gravity, 2.5, 1e-12);
  EXPECT_NEAR(c.shake.duration, 13.25 / 40.0, 1e-15);
  EXPECT_NEAR(c.shake.window, 10.5 / 40.0, 1e-15);
  EXPECT_EQ(c.particles.seed, p.particles.seed + 2);
  EXPECT_EQ(c.shake.form, dem::ShakeForm::one_minus_cos) << "the cavity starts at rest, not kicking the fill";
  // A ring-in also of at least 0.2 s: 8 whole cycles at 40 Hz (exactly 8, not 9 by rounding),
  // and the 3 cycles where they last longer.
  p.characterize.ring_in_time = 0.2;
  EXPECT_EQ(p.characterize.ring_in_cycles(40.0), 8u);
  EXPECT_EQ(p.characterize.ring_in_cycles(10.0), 3u);
  EXPECT_NEAR(cell_case(p, {2.5, 40.0, false, 2}).shake.duration, 18.25 / 40.0, 1e-15);
}
