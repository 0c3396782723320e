#pragma once
/**
 * @file impact.h
 * @brief The impact experiment (`pdamp impact`): one sphere against a flat wall or against an
 * identical sphere, normal or oblique, with spin, no gravity. No I/O.
 */
#include "dem/parameters.h"
#include "dem/stepper.h"

#include <cstdint>

namespace pdamp::dem
{
  /** @brief Outcome of one impact. */
  struct ImpactResult
  {
    double        restitution;            ///< -v_n(after)/v_n(before), relative normal velocity [-]
    double        contact_time_s;         ///< time with overlap > 0, ends interpolated linearly [s]
    double        max_force_n;            ///< peak normal force (parabola through the top 3 samples) [N]
    double        max_overlap_m;          ///< peak overlap (parabola through the top 3 samples) [m]
    double        tangential_restitution; ///< -v_t(after)/v_t(before) of the contact points; NaN if v_t(before) = 0 [-]
    double        rebound_spin_rad_s;     ///< spin after impact about the axis normal to the plane of incidence (first sphere) [rad/s]
    double        collision_time_s;       ///< the law's elastic Hertz estimate, for comparison [s]
    std::uint64_t steps;                  ///< steps taken
  };

  /**
   * @brief Run one impact. Wall: the sphere hits the floor of a large cavity at `speed`,
   * `angle_deg` from the normal, tangential velocity along +x, spin about +y. Sphere: two
   * identical spheres approach each other, each at `speed` (Chung & Ooi 2011 test 1), line of
   * centres along x at contact, tangential components along +-z, both spinning at `spin` about +y
   * (the collision is point-symmetric).
   * @param[in] impact   target, speed, angle_deg, spin
   * @param[in] material law and constants
   * @param[in] diameter sphere diameter [m]
   * @param[in] dt       time step [s]
   * @throws std::runtime_error if the contact does not end within 100 estimated collision times
   */
  ImpactResult run_impact(const ImpactParameters& impact, const MaterialParameters& material,
                          double diameter, double dt);
} // namespace pdamp::dem
