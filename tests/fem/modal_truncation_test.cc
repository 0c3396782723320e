// `structure/modes = auto` (fem/modal_truncation.h): the modal sum over all of the EB beam's
// modes is the beam's own tip receptance, and the chosen K is the fewest that meets the
// tolerance over the band: one mode about the first resonance, more where the band reaches
// the second.
#include "fem/structure_factory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace pdamp::fem;

namespace
{
  StructureInputs beam(const std::string& model)
  {
    StructureInputs c;
    c.structure.model = model;
    c.structure.modes = 20; // every mode of 10 elements
    c.beam.elements   = 10;
    return c;
  }

  std::vector<double> band(const double from, const double to, const double step)
  {
    std::vector<double> f;
    for (double x = from; x <= to + 1e-9; x += step)
      f.push_back(x);
    return f;
  }

  /// max over the band of |H_k - H_all| / max over the band of |H_all|, as choose_modes defines it.
  double truncation(const ModalData& all, const unsigned int k, const std::vector<double>& f)
  {
    double worst = 0.0, peak = 0.0;
    for (const double x : f)
    {
      const auto h = modal_tip_receptance(all, all.n_modes(), x);
      peak         = std::max(peak, std::abs(h));
      worst        = std::max(worst, std::abs(modal_tip_receptance(all, k, x) - h));
    }
    return worst / peak;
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

TEST(FemModalTruncation, AutoKeepsTheFewestModesThatMeetTheTolerance)
{
  StructureInputs       m   = beam("eb-modal");
  const ModalData       all = describe_modes(beam("eb")).modes;
  struct Case
  {
    std::vector<double> f;
    unsigned int        at_least; // what the beam's modes make obvious: mode 2 is at ~239 Hz
  };
  for (const Case& c : {Case{band(30, 46, 1), 1}, Case{band(230, 250, 1), 2}, Case{band(650, 700, 5), 3}})
  {
    const ModeChoice k = choose_case_modes(m, c.f);
    EXPECT_GE(k.modes, c.at_least) << c.f.front() << " Hz";
    EXPECT_LE(k.truncation_error, m.structure.modes_tolerance) << c.f.front() << " Hz";
    EXPECT_NEAR(k.truncation_error, truncation(all, k.modes, c.f), 1e-12);
    if (k.modes > 1)
    {
      EXPECT_GT(truncation(all, k.modes - 1, c.f), m.structure.modes_tolerance) << "one mode fewer must miss it";
    }
  }
  // The first resonance's band needs one mode: the others' static share there is ~5e-4 of the
  // peak, below the default 1e-3; a tolerance below it asks for more.
  m.structure.modes_tolerance = 1e-4;
  EXPECT_GT(choose_case_modes(m, band(30, 46, 1)).modes, 1u);
  EXPECT_THROW(choose_case_modes(beam("eb"), {38.0}), std::invalid_argument);
  EXPECT_THROW(choose_case_modes(m, {}), std::invalid_argument);
}
