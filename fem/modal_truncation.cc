#include "fem/modal_truncation.h"

#include "core/constants.h"
#include "core/invalid_parameter.h"

#include <algorithm>
#include <cmath>

namespace pdamp::fem
{
  namespace
  {
    /// Attachment rows of the fill's load: the cavity's z and its rotation about y.
    constexpr int z_row = 2, theta_y_row = 4;

    std::complex<double> modal_denominator(const ModalData& m, const unsigned int i, const double w)
    {
      const double wi = m.omega[i];
      return std::complex<double>(wi * wi - w * w, 2.0 * m.damping_ratio[i] * wi * w);
    }
  } // namespace

  std::complex<double> modal_tip_receptance(const ModalData& m, const unsigned int k, const double frequency_hz)
  {
    const double         w = two_pi * frequency_hz;
    std::complex<double> h = 0.0;
    for (unsigned int i = 0; i < std::min(k, m.n_modes()); ++i)
      h += m.attachment(z_row, i) * m.drive[i] / modal_denominator(m, i, w);
    return h;
  }

  std::complex<double> modal_attachment_receptance(const ModalData& m, const unsigned int k, const double frequency_hz,
                                                   const int row, const int col)
  {
    const double         w = two_pi * frequency_hz;
    std::complex<double> h = 0.0;
    for (unsigned int i = 0; i < std::min(k, m.n_modes()); ++i)
      h += m.attachment(row, i) * m.attachment(col, i) / modal_denominator(m, i, w);
    return h;
  }

  double truncation_error(const ModalData& all, const unsigned int k, const double f, const FillLoad& fill)
  {
    const unsigned int n    = all.n_modes();
    const double       w    = two_pi * f;
    const auto         miss = [&](const int row, const int col) {
      return std::abs(modal_attachment_receptance(all, k, f, row, col) - modal_attachment_receptance(all, n, f, row, col));
    };
    const std::complex<double> drive = modal_tip_receptance(all, n, f);
    double                     eps   = std::abs(modal_tip_receptance(all, k, f) - drive) / std::abs(drive);
    if (fill.mass > 0.0)
    {
      // min over mu in [0, m] of |1 - mu c|, c = omega^2 H_zz: the point of the segment from 1
      // to 1 - m c nearest 0, at mu = Re(c) / |c|^2 clamped to it.
      const std::complex<double> c  = w * w * modal_attachment_receptance(all, n, f, z_row, z_row);
      const double               mu = std::clamp(c.real() / std::norm(c), 0.0, fill.mass);
      eps += w * w * fill.mass * (miss(z_row, z_row) + fill.lever * miss(z_row, theta_y_row)) / std::abs(1.0 - mu * c);
    }
    return eps;
  }

  ModeChoice choose_modes(const ModalData& all, const double frequency, const double tolerance, const FillLoad& fill)
  {
    if (!(frequency > 0.0) || !std::isfinite(frequency))
      reject_parameter("drive/frequency", frequency, "must be positive for structure/modes = auto");
    if (!(tolerance > 0.0 && tolerance < 1.0))
      reject_parameter("structure/modes_tolerance", tolerance, "must lie between 0 and 1");
    const unsigned int n = all.n_modes();
    for (unsigned int k = 1; k < n; ++k)
    {
      const double eps = truncation_error(all, k, frequency, fill);
      if (eps <= tolerance)
        return {k, eps};
    }
    return {n, 0.0};
  }

  ModeChoice choose_modes_over(const ModalData& all, const std::vector<double>& frequencies, const double tolerance,
                               const FillLoad& fill)
  {
    if (frequencies.empty())
      reject_parameter("structure/modes", "auto", "needs at least one drive frequency");
    ModeChoice choice{0, 0.0};
    for (const double f : frequencies)
      choice.modes = std::max(choice.modes, choose_modes(all, f, tolerance, fill).modes);
    for (const double f : frequencies)
      choice.truncation_error = std::max(choice.truncation_error, truncation_error(all, choice.modes, f, fill));
    return choice;
  }
} // namespace pdamp::fem
