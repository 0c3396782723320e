#pragma once
/**
 * @file fill.h
 * @brief The initial fill of a case: the start file's spheres (cavity corner at the file's
 * origin, as the peers' decks place their walls at 0..L) or a random non-overlapping placement
 * from particles/seed; checked against the cavity.
 */
#include "coupling/case_parameters.h"
#include "dem/particles.h"
#include "fem/carried_body.h"

#include <Eigen/Core>

namespace pdamp::coupling
{
  /**
   * @brief The fill in the cavity frame (cavity at rest at the origin).
   * @throws UsageError for an unreadable or inconsistent start file, or spheres that do not fit
   */
  dem::Particles initial_fill(const CaseParameters& p);

  /** @brief Inside dimensions of the cavity, x (length), y (width), z (height) [m]. */
  inline Eigen::Vector3d inside_size(const CaseParameters& p)
  {
    return {p.cavity.length, p.cavity.width, p.cavity.height};
  }

  /** @brief A rigid fill's rotary inertia about y per its mass, a uniform box of the cavity's
   * inside (fem/carried_body.h), (length^2 + height^2) / 12 [m^2]. */
  inline double rigid_fill_inertia_per_mass(const CaseParameters& p)
  {
    return fem::box_inertia_per_mass(p.cavity).y();
  }

  /** @brief Total mass of the fill as the parameters describe it [kg]. */
  double fill_mass(const CaseParameters& p);
} // namespace pdamp::coupling
