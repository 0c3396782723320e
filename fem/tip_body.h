#pragma once
/**
 * @file tip_body.h
 * @brief The cavity (and any rigid mass it carries) as a rigid body bolted to the beam's tip
 * node (docs/design.md sections 1 and 3).
 *
 * Kinematics (beam in the x-z plane, tip deflection w and slope theta = dw/dx): a point of the
 * rigid body at (-s, 0, e) from the tip node (setback s towards the root, height e above the
 * neutral axis) moves by (-e theta, 0, w - s theta) and the body rotates by -theta about y.
 * The Euler-Bernoulli beam has no axial unknown: its neutral axis is taken as axially rigid
 * (first axial mode of the bar about 4 kHz, 100 x f1), so the tip node does not move along x;
 * the cavity's x motion -e theta from the rotation is kept, both in its kinetic energy
 * (the m e^2 term of the mass matrix) and in the attachment motion. Neglected: the axial
 * inertia and flexibility of the beam, the stiffening of the beam under the cavity's footprint,
 * and all out-of-plane motion (y translation, x and z rotation: the cavity moves in x-z only and
 * wrench components out of that plane do no work on the model).
 */
#include "fem/parameters.h"

#include <Eigen/Core>

namespace pdamp::fem
{
  /** @brief A rigid body at the tip, described at its centre of mass. */
  struct TipBody
  {
    double mass           = 0.0; ///< m [kg]
    double rotary_inertia = 0.0; ///< J about its centre, axis y [kg m^2]
    double setback        = 0.0; ///< s: centre's distance from the free end towards the root [m]
    double height         = 0.0; ///< e: centre's height above the neutral axis [m]

    /**
     * @brief Mass matrix on the tip node's (w, theta) from T = m/2 (e^2 theta'^2 +
     * (w' - s theta')^2) + J/2 theta'^2: [[m, -m s], [-m s, m (s^2 + e^2) + J]].
     */
    Eigen::Matrix2d mass_matrix() const;

    /** @brief A (6 x 2): centre displacement and rotation per unit (w, theta) of the tip node. */
    Eigen::Matrix<double, 6, 2> attachment_map() const;

    /** @brief Throws std::invalid_argument for a negative or non-finite entry. */
    void validate() const;
  };

  /**
   * @brief The cavity of the case as a tip body: centre at the cavity's inside centre
   * (setback from the free end, thickness/2 + offset above the neutral axis), mass
   * cavity/mass + added_mass, and the rotary inertia of a uniform solid box of the inside
   * length (x) and height (z), m (l^2 + h^2) / 12 (the cavity's wall distribution and the shape
   * of a settled fill are not known; for the scene the term changes f1 by 6e-6 relative).
   * @param[in] beam                   the beam (its thickness places the top face)
   * @param[in] cavity                 the cavity
   * @param[in] added_mass             rigid mass carried at the cavity centre, e.g. a fill [kg]
   * @param[in] include_rotary_inertia false: a point mass at the centre
   */
  TipBody cavity_tip_body(const BeamParameters&   beam,
                          const CavityParameters& cavity,
                          double                  added_mass             = 0.0,
                          bool                    include_rotary_inertia = true);
} // namespace pdamp::fem
