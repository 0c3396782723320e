#include "fem/modal_truncation.h"

#include "core/constants.h"
#include "core/invalid_parameter.h"

#include <algorithm>
#include <cmath>

namespace pdamp::fem
{
  std::complex<double> modal_tip_receptance(const ModalData& m, const unsigned int k, const double frequency_hz)
  {
    const double         w = two_pi * frequency_hz;
    std::complex<double> h = 0.0;
    for (unsigned int i = 0; i < std::min(k, m.n_modes()); ++i)
    {
      const double wi = m.omega[i];
      h += m.attachment(2, i) * m.drive[i] / std::complex<double>(wi * wi - w * w, 2.0 * m.damping_ratio[i] * wi * w);
    }
    return h;
  }

  ModeChoice choose_modes(const ModalData& all, const std::vector<double>& band_hz, const double tolerance)
  {
    if (band_hz.empty())
      reject_parameter("structure/modes", "auto", "needs at least one drive frequency");
    if (!(tolerance > 0.0 && tolerance < 1.0))
      reject_parameter("structure/modes_tolerance", tolerance, "must lie between 0 and 1");
    const unsigned int                n = all.n_modes();
    std::vector<std::complex<double>> reference;
    double                            peak = 0.0;
    for (const double f : band_hz)
    {
      reference.push_back(modal_tip_receptance(all, n, f));
      peak = std::max(peak, std::abs(reference.back()));
    }
    ModeChoice choice{n, 0.0};
    for (unsigned int k = 1; k <= n; ++k)
    {
      double worst = 0.0;
      for (std::size_t j = 0; j < band_hz.size(); ++j)
        worst = std::max(worst, std::abs(modal_tip_receptance(all, k, band_hz[j]) - reference[j]));
      if (worst <= tolerance * peak)
        return {k, worst / peak};
    }
    return choice;
  }
} // namespace pdamp::fem
