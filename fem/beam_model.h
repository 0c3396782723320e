#pragma once
/**
 * @file beam_model.h
 * @brief The Euler-Bernoulli beam with cavity as a complete model: assembly, modes, damping
 * and drive, and the lumped model derived from its first mode (the paper's Fig. 3).
 *
 * Damping (docs/design.md section 1 gives only mode 1's ratio): every mode gets the same ratio
 * zeta = beam/damping_ratio, through the modal damping matrix C = M Phi diag(2 zeta omega)
 * Phi^T M. A constant ratio is what a constant material loss factor (eta = 2 zeta) gives, it
 * leaves the modes uncoupled so that the full and the modal models agree mode by mode, and it
 * does not lower the central-difference stable step (gamma = 1/2). Rayleigh stiffness-
 * proportional damping was rejected: it would give mode 4 a ratio of 0.07 and, through the
 * highest mesh modes, nothing physical.
 *
 * Drive: a stinger force P = F phi_c1 / phi_s1 at x_s, with F the tip-equivalent amplitude,
 * so that the first-mode modal force is F phi_c1 as for F at the lumped mass (docs/design.md
 * section 1).
 */
#include "fem/euler_bernoulli_beam.h"
#include "fem/linear_system.h"
#include "fem/modal_data.h"

namespace pdamp::fem
{
  /** @brief Beam, its eigenpairs and its LinearSystem (model `eb`), built together. */
  struct BeamModel
  {
    EulerBernoulliBeam beam;        ///< assembly
    Eigenmodes         modes;       ///< all eigenpairs of (K, M)
    LinearSystem       system;      ///< with modal damping and the stinger drive
    double             drive_scale;   ///< stinger force per unit tip-equivalent force, phi_c1/phi_s1 [-]
    double             damping_ratio; ///< zeta of every mode [-]

    /** @brief The first k modes as ModalData (damping ratio beam/damping_ratio on each). */
    ModalData modal_data(unsigned int k) const;
  };

  /**
   * @brief Build the EB model.
   * @param[in] beam           beam (damping_ratio applied to every mode)
   * @param[in] tip            rigid tip body
   * @param[in] mass_matrix    consistent or HRZ lumped
   * @param[in] drive_location stinger x_s from the root, (0, L] [m]
   */
  BeamModel build_beam_model(const BeamParameters& beam,
                             const TipBody&        tip,
                             MassMatrix            mass_matrix,
                             double                drive_location);

  /** @brief The paper's mass-spring-dashpot (Fig. 3) equivalent to a model's first mode. */
  struct LumpedEquivalent
  {
    double mass      = 0.0; ///< m_eq [kg]
    double stiffness = 0.0; ///< k_eq [N/m]
    double damping   = 0.0; ///< c_eq = 2 zeta sqrt(k_eq m_eq) [N s/m]
  };

  /**
   * @brief Equivalent mass and stiffness of mode 1 with the cavity-centre z displacement as the
   * coordinate: with phi_1 mass-normalised and phi_c its cavity z displacement, x = phi_c eta
   * gives m_eq = 1 / phi_c^2 and k_eq = omega_1^2 m_eq (kinetic and strain energy of the mode
   * equal to those of the mass-spring at the same tip displacement).
   * @param[in] data modes of the model (mode 1 used)
   */
  LumpedEquivalent lumped_equivalent(const ModalData& data);

  /**
   * @brief The lumped model as a LinearSystem (model `lumped`): one unknown, the cavity's z
   * displacement; the drive acts at the mass; only z motion and z force couple.
   * @param[in] lumped   m, k, c
   * @param[in] rest_world cavity centre at rest [m]
   */
  LinearSystem lumped_system(const LumpedEquivalent& lumped, const Eigen::Vector3d& rest_world);
} // namespace pdamp::fem
