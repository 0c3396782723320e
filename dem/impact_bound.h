#pragma once
/**
 * @file impact_bound.h
 * @brief The fastest contact a fill in a moving cavity can produce (docs/speed-accuracy/README.md,
 * "What the runs do with it"): an upper bound on the approach speed of any wall and any pair
 * contact, for a cavity whose walls move at up to a given speed, from the law's own restitution.
 * The step rule (step_accuracy.h) resolves the contact at that speed.
 *
 * The bound is that of one sphere bouncing between floor and ceiling (the walls whose motion
 * pumps it: the cavity moves along z), made of two bounds that both hold, the smaller taken:
 *
 * - ground frame (restitution pumping): a wall moving at v_w, |v_w| <= v_c, returns a sphere
 *   met at relative speed a at |u'| <= v_c + e(a) a: each impact adds up to (1 + e) v_c and keeps
 *   e of the speed. With gravity, q = u^2 + 2 g (z - z_low) is kept in flight (z the centre's
 *   height over its lowest place in the ground frame, within the free gap plus twice the
 *   cavity's amplitude), so the least q* with max over z of (v_c + phi(sqrt(q* - 2 g z) + v_c))^2
 *   + 2 g z <= q* bounds every flight from rest on, phi(a) = max over a' <= a of e(a') a'. For a
 *   constant e this is u^2 <= ((1 + e)/(1 - e) v_c)^2 + 2 g (gap + 2 A).
 * - cavity frame (per crossing): relative to the cavity the sphere feels an acceleration of at
 *   most G = g + omega v_c. Leaving a wall at sigma with sigma^2 > 2 G gap it reaches the other
 *   wall within T <= (sigma - sqrt(sigma^2 - 2 G gap)) / G, arriving at no more than
 *   min(sqrt(sigma^2 + 2 G gap), sigma + g T + min(2 v_c, omega v_c T)) (the cavity's velocity
 *   changes by at most that much in T); slower, it may turn back, and the ground-frame step
 *   above bounds its next impact. The largest relative impact speed S is the least fixed point
 *   of impact -> rebound e(s) s -> next impact.
 *
 * A wall contact then closes at no more than min(sqrt(q*) + v_c, S), a pair at no more than twice
 * a sphere's speed, min(2 sqrt(q*), 2 S). Pair collisions and friction share the speed the walls
 * pumped in among spheres and directions but do not add to it (the laws dissipate: the ledger
 * guard, ledger_guard.h, stops a run where one does not), which the bouncing runs of
 * tests/dem/impact_bound_test.cc check: no contact closes faster than the bound.
 */
#include "dem/parameters.h"

#include <vector>

namespace pdamp::dem
{
  /**
   * @brief A law's wall restitution against impact speed for the fill's spheres, e(v), measured
   * on fine-step wall impacts (t_c / 100: within 0.1 % of the converged energy loss, chart (a)) of
   * the smallest and the largest sphere (the larger e of the two), 6 speeds per decade from 1 mm/s
   * to 30 m/s, linear in log v between them.
   */
  class WallRestitution
  {
  public:
    /**
     * @param[in] material  the law
     * @param[in] diameters the fill's spheres [m] (any order; the smallest and largest are used), not empty
     * @throws std::invalid_argument for no sphere
     */
    WallRestitution(const MaterialParameters& material, const std::vector<double>& diameters);

    /** @brief A law with a constant restitution e at every speed (for tests and closed forms). */
    explicit WallRestitution(double e);

    /** @brief e(v) [-] (the last measured speed's e beyond 30 m/s, the first's below 1 mm/s). */
    double operator()(double speed) const;

    /**
     * @brief phi(a) = max over a' <= a of e(a') a': the fastest rebound (relative to the wall) of
     * an impact at up to `speed` [m/s]. Below the first measured speed e <= 1 gives a itself.
     */
    double largest_rebound(double speed) const;

    /** @brief The fastest speed measured [m/s]: a bound above it cannot be trusted. */
    double largest_speed() const { return speed_.back(); }

  private:
    std::vector<double> speed_;      ///< [m/s], ascending
    std::vector<double> e_;          ///< e at speed_ [-]
    std::vector<double> rebound_;    ///< running max of e v up to speed_ [m/s]
  };

  /** @brief How the cavity moves, as the bound needs it. */
  struct CavityShaking
  {
    double speed     = 0.0; ///< velocity amplitude of any point of its walls, v_c [m/s]
    double amplitude = 0.0; ///< displacement amplitude of its walls, A [m]
    double omega     = 0.0; ///< angular frequency of the motion [rad/s]
  };

  /** @brief The fastest approach speeds contacts can close at [m/s]. */
  struct ImpactSpeeds
  {
    double wall = 0.0; ///< particle-wall contacts
    double pair = 0.0; ///< particle-particle contacts (two spheres' speeds)
    /** @brief The faster of the two [m/s]. */
    double fastest() const { return wall > pair ? wall : pair; }
  };

  /**
   * @brief The bound of the file comment for one motion of the cavity.
   * @param[in] cavity  speed, amplitude, omega of the walls (speed, amplitude not negative, finite)
   * @param[in] gap     free height a sphere can fall through: cavity height - smallest diameter [m]
   * @param[in] gravity |g| [m/s^2]
   * @param[in] e       the law's wall restitution
   * @return the speeds; +infinity where the bound passes e.largest_speed() (no measured e there)
   * @throws std::invalid_argument for a negative or non-finite speed, amplitude or gap
   */
  ImpactSpeeds largest_impact_speeds(const CavityShaking& cavity, double gap, double gravity,
                                     const WallRestitution& e);
} // namespace pdamp::dem
