// `structure/modes = auto` (fem/modal_truncation.h): the modal sums over all of the EB beam's
// modes are the beam's own receptances, the chosen K is the fewest that meets the tolerance at
// each frequency on its own, and its error bounds the damped answer of the linear model with
// the fill as any passive apparent mass up to its own.
#include "fem/structure_factory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <utility>

using namespace pdamp::fem;

namespace
{
  StructureInputs beam(const std::string& model)
  {
    StructureInputs c;
    c.structure.model = pdamp::parse_option<pdamp::fem::StructureModel>("structure/model", model);
    c.structure.modes = 20; // every mode of 10 elements
    c.beam.elements   = 10;
    return c;
  }

} // namespace

TEST(FemModalTruncation, AllModesGiveTheBeamsOwnReceptance)
{
  // The EB model's damping is modal over all its modes, so the modal sum over all 2 x elements
  // modes is its frequency response, to the eigensolve's round-off: eigenvalues to about
  // kappa eps relative (kappa = (f_20 / f_1)^2 = 2e6 for 10 elements: ~4e-10), amplified at a
  // resonance by 1/(2 zeta) = 250: 1e-7 (measured 7e-9 at 38 Hz, 1e-12 away from resonances).
  const StructureInputs c   = beam("eb");
  const ModalData       all = describe_modes(c).modes;
  ASSERT_EQ(all.n_modes(), 20u);
  const auto s = make_structure(c);
  for (const double f : {5.0, 30.0, 38.0, 100.0, 239.0, 500.0, 1300.0, 4000.0})
  {
    const auto h = s->tip_receptance(f);
    EXPECT_LT(std::abs(modal_tip_receptance(all, 20, f) - h) / std::abs(h), 1e-7) << f << " Hz";
  }
}

TEST(FemModalTruncation, TheCavitysModalReceptanceIsTheBeamsOwn)
{
  // Over all modes, the cavity's own receptance (z per force z, z per moment about y) is the EB
  // model's attachment receptance (fem/structure.h), to the eigensolve's round-off as above.
  const StructureInputs c   = beam("eb");
  const ModalData       all = describe_modes(c).modes;
  const auto            s   = make_structure(c);
  for (const double f : {5.0, 37.54, 38.0, 239.0, 1300.0})
  {
    const auto r = s->attachment_receptance(f);
    for (const auto& [row, col] : {std::pair<int, int>{2, 2}, {2, 4}, {4, 4}})
    {
      const auto h = r.wrench(row, col);
      EXPECT_LT(std::abs(modal_attachment_receptance(all, 20, f, row, col) - h) / std::abs(h), 1e-7)
        << f << " Hz, " << row << " per " << col;
    }
  }
}

TEST(FemModalTruncation, AutoKeepsTheFewestModesThatMeetTheToleranceAtEachFrequency)
{
  StructureInputs       m   = beam("eb-modal");
  const ModalData       all = describe_modes(beam("eb")).modes;
  const FillLoad        none;
  for (const double f : {30.0, 37.54, 38.06, 46.0, 239.0, 670.0})
  {
    const ModeChoice k = choose_case_modes(m, {f}, none);
    EXPECT_LE(k.truncation_error, m.structure.modes_tolerance) << f << " Hz";
    EXPECT_NEAR(k.truncation_error, truncation_error(all, k.modes, f, none), 1e-12) << f << " Hz";
    EXPECT_EQ(k.modes, choose_modes(all, f, m.structure.modes_tolerance, none).modes);
    if (k.modes > 1)
    {
      EXPECT_GT(truncation_error(all, k.modes - 1, f, none), m.structure.modes_tolerance) << "one mode fewer must miss it";
    }
    // The drive term alone is the tip receptance's miss at the point itself.
    EXPECT_NEAR(truncation_error(all, 1, f, none),
                std::abs(modal_tip_receptance(all, 1, f) / modal_tip_receptance(all, 20, f) - 1.0), 1e-12);
  }
  // A frequency's K is its own: the same alone as in any list it shares (the list's K is their largest).
  const ModeChoice alone = choose_case_modes(m, {37.54}, none);
  const ModeChoice band  = choose_case_modes(m, {34.0, 37.54, 42.0}, none);
  EXPECT_GE(band.modes, alone.modes);
  EXPECT_EQ(band.modes, std::max({choose_case_modes(m, {34.0}, none).modes, alone.modes,
                                  choose_case_modes(m, {42.0}, none).modes}));
  // Off the resonance the other modes' static share is a larger part of the answer: 2.2 % of
  // the tip receptance at 34 Hz with one mode, 4e-4 at the empty resonance, 38.06 Hz.
  EXPECT_NEAR(truncation_error(all, 1, 34.0, none), 0.0216, 0.001);
  EXPECT_LT(truncation_error(all, 1, 38.06, none), 1e-3);
  m.structure.modes_tolerance = 1e-5;
  EXPECT_GT(choose_case_modes(m, {38.06}, none).modes, 1u);
  EXPECT_THROW(choose_case_modes(beam("eb"), {38.0}, none), std::invalid_argument);
  EXPECT_THROW(choose_case_modes(m, {}, none), std::invalid_argument);
  EXPECT_THROW(choose_case_modes(m, {0.0}, none), std::invalid_argument);
}

TEST(FemModalTruncation, TheFillsTermBoundsTheDampedAnswerOfTheLinearModel)
{
  // The rule's claim (fem/modal_truncation.h): with the fill as any apparent mass M* that does
  // not exceed its mass and dissipates (|M*| <= m, Im M* <= 0), the tip of the first k modes,
  // z_k = H_d,k F / (1 - omega^2 M* H_zz,k), is within eps(k, f) of that of all the modes. Checked
  // on a grid of M* (|M*| / m = 0.25 ... 1, 0 to -90 degrees, the rigid fill included) and of
  // frequencies about the empty (38.06 Hz) and the 64 fill's loaded (37.5 Hz) resonance; eps is
  // first order in the miss (the grid's worst: 0.997 of it, 34 Hz, K = 4, the rigid fill). The moment term is not
  // excited here (it only adds to eps).
  const ModalData all = describe_modes(beam("eb")).modes;
  const FillLoad  fill{1.064e-3, 5.79e-3}; // the 64 fill, the paper's cavity
  double          worst = 0.0;
  for (const double f : {34.0, 36.0, 37.0, 37.4, 37.5, 37.54, 37.7, 38.06, 39.0, 42.0})
    for (unsigned int k = 1; k <= 4; ++k)
    {
      const double eps = truncation_error(all, k, f, fill), w2 = std::pow(2.0 * M_PI * f, 2);
      for (const double size : {0.25, 0.5, 0.75, 1.0})
        for (const double deg : {0.0, -15.0, -30.0, -60.0, -90.0})
        {
          const std::complex<double> M = std::polar(size * fill.mass, deg * M_PI / 180.0);
          const auto z = [&](const unsigned int n) {
            return modal_tip_receptance(all, n, f) / (1.0 - w2 * M * modal_attachment_receptance(all, n, f, 2, 2));
          };
          const double miss = std::abs(z(k) / z(20) - 1.0);
          worst             = std::max(worst, miss / eps);
          EXPECT_LE(miss, 1.02 * eps) << f << " Hz, K = " << k << ", M* = " << M;
        }
    }
  EXPECT_GT(worst, 0.3) << "the bound should not be loose everywhere";
  // The 64 fill at 400mV, 37.54 Hz, where the loaded resonance amplifies the cavity's miss:
  // one mode 7.9e-3, three 4.6e-4 (auto's K at 1e-3).
  EXPECT_NEAR(truncation_error(all, 1, 37.54, fill), 7.85e-3, 1e-4);
  EXPECT_EQ(choose_modes(all, 37.54, 1e-3, fill).modes, 3u);
}
