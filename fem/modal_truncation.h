#pragma once
/**
 * @file modal_truncation.h
 * @brief How many modes a scene needs (`structure/modes = auto`), at one drive frequency: the
 * first K modes against all the modes a model has, in what the damped answer is made of, the
 * drive's tip receptance and the cavity's own receptance to the fill's force and moment.
 *
 * Why these: with the fill's first-harmonic force on the cavity W = -Z z (Z = -omega^2 M*, M*
 * its apparent mass, docs/design.md section 5b), the tip moves as z = H_d F / (1 + H_zz Z).
 * Truncating the modes changes H_d and H_zz; to first order
 *   dz / z = dH_d / H_d - dH_zz Z / (1 + H_zz Z),
 * and 1 + H_zz Z = H_d F / z. The fill's apparent mass is at most its mass (m_fill below lift-off,
 * falling beyond it), |Z| <= omega^2 m, and the damped answer is at most the loaded envelope,
 * |z| <= |H_d| F / min over mu in [0, m] of |1 - omega^2 mu H_zz| (the fill riding along in part,
 * fem/cavity_envelope.h), so
 *   eps(K, f) = |dH_d| / |H_d| + omega^2 m (|dH_zz| + r |dH_zt|) / min_mu |1 - omega^2 mu H_zz|,
 * with the fill's moment about y at most its force at the farthest wall point, r (dH_zt: z per
 * unit moment). Each at f alone: a point's K does not depend on the other frequencies of the
 * run. The drive term alone, relative to a band's peak, is what the rule took before: for the 64
 * fill at 400mV, 37.54 Hz, it gave 5e-4 with one mode, where the drive term at the point is 2.9e-3
 * and the fill's 4.9e-3 (the loaded resonance at 37.5 Hz amplifies a shift of H_zz 6.8-fold).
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

  /**
   * @brief The cavity's own receptance of the first k modes: motion component `row` per unit load
   * in component `col` at its inside centre (0-2 translation / force x, y, z; 3-5 rotation /
   * moment), sum_{i<k} A_row,i A_col,i / (w_i^2 - w^2 + 2 i zeta_i w_i w) [m/N, m/(N m), rad/(N m)].
   */
  std::complex<double> modal_attachment_receptance(const ModalData& modes, unsigned int k, double frequency_hz,
                                                   int row, int col);

  /** @brief The fill's load on the cavity as the mode rule bounds it (zero: an empty cavity, or
   * a fill the structure carries as rigid mass). */
  struct FillLoad
  {
    double mass  = 0.0; ///< m [kg]
    double lever = 0.0; ///< r, the farthest wall point from the inside centre in the x-z plane [m]
  };

  /**
   * @brief eps(K, f) of the file comment: the relative change of the damped tip amplitude that
   * leaving out all but the first k modes of `all` can make [-].
   */
  double truncation_error(const ModalData& all, unsigned int k, double frequency_hz, const FillLoad& fill);

  /** @brief The modes kept and what leaving out the rest costs. */
  struct ModeChoice
  {
    unsigned int modes            = 0;   ///< K [-]
    double       truncation_error = 0.0; ///< eps(K, f) [-]
  };

  /**
   * @brief The fewest leading modes with eps(K, f) <= tolerance (all of them if none fewer).
   * @param[in] all       every mode the model offers (the reference)
   * @param[in] frequency drive frequency f [Hz], positive
   * @param[in] tolerance in (0, 1)
   * @param[in] fill      the fill's load
   * @throws std::invalid_argument for a frequency not positive or a tolerance outside (0, 1)
   */
  ModeChoice choose_modes(const ModalData& all, double frequency, double tolerance, const FillLoad& fill);

  /**
   * @brief choose_modes() at each frequency, the largest K kept (each term of eps is a tail of
   * the modal sums, which falls as modes are added: the largest K serves every frequency), with
   * the largest error it leaves at any of them.
   * @throws std::invalid_argument for no frequency, or as choose_modes()
   */
  ModeChoice choose_modes_over(const ModalData& all, const std::vector<double>& frequencies, double tolerance,
                               const FillLoad& fill);
} // namespace pdamp::fem
