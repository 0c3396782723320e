#pragma once
/**
 * @file cavity_envelope.h
 * @brief How fast the cavity's walls can move under the drive, whatever the fill does to the
 * structure: the largest velocity amplitude of any wall point over the structures the fill can
 * make of it, from the empty cavity to the whole fill riding along as rigid mass. The bound on
 * the fastest impact (dem/impact_bound.h) starts from it.
 *
 * Why this envelope: a fill below lift-off rides along and adds its mass, lowering the resonance
 * (38.06 Hz empty, 37.5 Hz with the 64 fill, docs/design.md section 1); a bouncing fill adds
 * less mass and damping. Between the two resonances one carried mass puts the drive frequency on
 * resonance, so there the envelope is the resonance peak; the empty structure's receptance alone
 * (no fill) misses it by up to the peak's height (at 37.58 Hz, 200mV: 0.0075 against 0.037 m/s
 * of a real run). A dissipating fill only lowers the peak.
 */
#include "fem/structure.h"

namespace pdamp::fem
{
  /** @brief The cavity's fastest motion at one drive frequency. */
  struct CavityEnvelope
  {
    double speed        = 0.0; ///< largest velocity amplitude of a wall point [m/s]
    double amplitude    = 0.0; ///< its displacement amplitude, speed / omega [m]
    double carried_mass = 0.0; ///< the carried mass that gives it [kg]
  };

  /**
   * @brief max over mu in [0, max_carried_mass] of omega F (|X(mu)| + lever |Theta(mu)|), the
   * cavity centre's translation X and rotation Theta with a rigid body of mass mu carried at the
   * centre, rotary inertia mu j about y (the bending axis), as the factory carries a rigid fill
   * (fem/tip_body.h). With q = (x, y, z, theta_y), T the wrench receptance's q block, g the
   * drive's q rows and D = diag(1, 1, 1, j): q = (I - omega^2 mu T D)^-1 g and
   * Theta = g_r + omega^2 mu W_rq D q, exact for the linear model (the carried body is a rank-4
   * change of its dynamic stiffness). mu on 256 steps, then refined by golden section about the
   * best (the peak is ~0.3 g of carried mass wide at zeta = 0.2 %, the steps ~4 mg for the 64 fill).
   * @param[in] r                the structure's attachment_receptance(frequency)
   * @param[in] frequency        f [Hz], positive
   * @param[in] force            drive amplitude F (tip-equivalent) [N], not negative
   * @param[in] max_carried_mass the fill's mass [kg], not negative
   * @param[in] lever            farthest wall point from the inside centre [m] (0: translation only)
   * @param[in] inertia_per_mass j, rotary inertia about y per carried mass [m^2] (0: a point mass)
   */
  CavityEnvelope cavity_motion_envelope(const AttachmentReceptance& r, double frequency, double force,
                                        double max_carried_mass, double lever, double inertia_per_mass);
} // namespace pdamp::fem
