#pragma once
/**
 * @file drive_calibration.h
 * @brief Drive levels (docs/design.md section 1): "200mV" is the tip-equivalent force that gives
 * the empty-cavity structure a resonant tip amplitude of 0.2 mm with its structural damping
 * (the "undamped" case of the paper: no particle damping), "400mV" twice that force.
 *
 * Analytic, from mode 1 (the lumped model): at the damped resonance Omega = omega_1
 * sqrt(1 - 2 zeta^2) the displacement receptance of m x'' + c x' + k x = F sin(Omega t) peaks at
 * |H| = 1 / (2 zeta sqrt(1 - zeta^2) k), so F = X_0 k 2 zeta sqrt(1 - zeta^2). Every model gets
 * the same first-mode modal force from F (structure.h), so the continuum models reach X_0 up to
 * the small quasi-static share of their higher modes at the tip.
 */
#include "fem/modal_data.h"
#include "fem/parameters.h"

#include <string>

namespace pdamp::fem
{
  /** @brief Resonant tip amplitude that defines the 200 mV level, 0.2 mm (docs/design.md
   * section 1) [m]. */
  inline constexpr double level_200mv_amplitude = 0.2e-3;

  /**
   * @brief Tip-equivalent force whose first-mode resonance amplitude is target_amplitude.
   * @param[in] empty_cavity_modes modes of the empty-cavity model (mode 1 used)
   * @param[in] target_amplitude   X_0 [m]
   * @return F [N]
   * @throws std::invalid_argument when mode 1 has no damping (the resonance is unbounded)
   */
  double calibrated_tip_force(const ModalData& empty_cavity_modes,
                              double           target_amplitude = level_200mv_amplitude);

  /**
   * @brief The same for the case's beam and empty cavity (EB, beam/elements elements,
   * beam/mass_matrix), no added mass.
   * @param[in] beam   section `beam`
   * @param[in] cavity section `cavity` (its mass is the empty cavity's)
   * @param[in] target_amplitude X_0 [m]
   * @return F [N]
   */
  double calibrated_tip_force(const BeamParameters&   beam,
                              const CavityParameters& cavity,
                              double                  target_amplitude = level_200mv_amplitude);

  /**
   * @brief The tip-equivalent force of `drive/level`.
   * @param[in] level         `200mV`, `400mV` or `force`
   * @param[in] force         `drive/force`, used when level = force (tip-equivalent) [N]
   * @param[in] force_200mv   calibrated_tip_force() of the case [N]
   * @return F [N]; std::invalid_argument for another level or a negative force
   */
  double level_tip_force(const std::string& level, double force, double force_200mv);
} // namespace pdamp::fem
