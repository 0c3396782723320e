#pragma once
/**
 * @file carried_body.h
 * @brief A rigid body carried at the cavity's inside centre, added to a structure through the
 * same attachment map A that a simulated fill's wrench acts through (linear_system.h).
 *
 * A fill that rides along with the cavity pushes on it with the wrench -D a_c of a rigid body,
 * a_c = A q'' the centre's acceleration and D = diag(m, m, m, m J) its mass and rotary inertia
 * about the centre. Moved to the left-hand side this is M + A^T D A on the structure's own
 * unknowns: the rigid fill of `particles/model = rigid` is the limit of the DEM fill, on the
 * empty structure's reduction (lumped m_eq + m, eb-modal's empty modes), with its drive and
 * damping, so that a rigid point and a DEM point at rest differ only by what the fill does, and
 * a sweep can hand its state from one to the other (the unknowns are the same).
 */
#include "fem/linear_system.h"
#include "fem/parameters.h"

#include <Eigen/Core>

namespace pdamp::fem
{
  /**
   * @brief Rotary inertia per mass of a uniform box filling the cavity's inside, about the inside
   * centre's x, y, z axes [m^2]: (w^2 + h^2) / 12, (l^2 + h^2) / 12, (l^2 + w^2) / 12. A settled
   * bed's real distribution is not known before it settles; the term is second order in the
   * cavity's rotation (the tip slope times the half size, ~2 % of its translation for the scene).
   */
  Eigen::Vector3d box_inertia_per_mass(const CavityParameters& cavity);

  /**
   * @brief M += A^T D A (kept exactly symmetric), D = diag(m, m, m, m j_x, m j_y, m j_z).
   * @param[in,out] s                structure whose attachment A places the centre
   * @param[in]     mass             m [kg], >= 0
   * @param[in]     inertia_per_mass (j_x, j_y, j_z) [m^2]
   */
  void carry_rigid_body(LinearSystem& s, double mass, const Eigen::Vector3d& inertia_per_mass);
} // namespace pdamp::fem
