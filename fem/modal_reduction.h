#pragma once
/**
 * @file modal_reduction.h
 * @brief Modal reduction of any model (docs/design.md section 3): K mass-normalised modal
 * coordinates eta_i with
 *   eta_i'' + 2 zeta_i omega_i eta_i' + omega_i^2 eta_i = d_i F(t) + a_i^T w,
 * d_i = phi_i^T b the drive and a_i the cavity-centre motion of mode i (ModalData), stepped by
 * the same explicit scheme as the full models (linear_structure.h) at the coupled step; its
 * stable step is 2 / omega_K. The attachment motion is sum_i a_i eta_i and the wrench is
 * projected as a_i^T w. Being a congruence transformation of a modally damped system, the
 * central-difference recursion in eta is the one in the full unknowns restricted to the kept
 * modes, so K = all modes reproduces the full model to rounding.
 */
#include "fem/linear_system.h"
#include "fem/modal_data.h"

namespace pdamp::fem
{
  /**
   * @brief The diagonal system of the modes: M = I, K = diag(omega^2), C = diag(2 zeta omega),
   * model name `<data.model>-modal`.
   * @param[in] data the modes kept (validated here)
   */
  LinearSystem modal_system(const ModalData& data);
} // namespace pdamp::fem
