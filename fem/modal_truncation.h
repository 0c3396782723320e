#pragma once
/**
 * @file modal_truncation.h
 * @brief How many modes a scene needs (`structure/modes = auto`): the tip receptance of the
 * first K modes against that of all the modes a model has, over the run's drive frequencies.
 */
#include "fem/modal_data.h"

#include <complex>
#include <vector>

namespace pdamp::fem
{
  /**
   * @brief Tip (cavity z) receptance of the first k modes at frequency f, the modal sum
   * H_k(w) = sum_{i<k} a_i d_i / (w_i^2 - w^2 + 2 i zeta_i w_i w) (a_i the cavity z per unit modal
   * coordinate, d_i the modal drive force), with tip displacement |H| F sin(w t + arg H) [m/N].
   */
  std::complex<double> modal_tip_receptance(const ModalData& modes, unsigned int k, double frequency_hz);

  /** @brief The modes kept and what leaving out the rest costs. */
  struct ModeChoice
  {
    unsigned int modes            = 0;   ///< K [-]
    double       truncation_error = 0.0; ///< max over the band of |H_K - H_all| / max over the band of |H_all| [-]
  };

  /**
   * @brief The fewest leading modes whose tip receptance over the band differs from that of all
   * of `all` by at most `tolerance` of the band's largest response (relative to the peak, not
   * point by point: near an antiresonance H itself vanishes and a relative error means nothing).
   * @param[in] all       every mode the model offers (the reference)
   * @param[in] band_hz   the drive frequencies [Hz], at least one, positive
   * @param[in] tolerance in (0, 1)
   * @throws std::invalid_argument for an empty band or a tolerance outside (0, 1)
   */
  ModeChoice choose_modes(const ModalData& all, const std::vector<double>& band_hz, double tolerance);
} // namespace pdamp::fem
