#pragma once
/**
 * @file energy_ledger.h
 * @brief Energy account of a DEM run (docs/design.md sections 2 and 4), all in [J].
 *
 * Contact work is the trapezoidal work of each contact force over each step's displacement of
 * the contact points, the same quadrature velocity-Verlet's kinetic-energy change obeys, so that
 * the residual is the scheme's own O(dt^2) error. Dissipated energy of a mechanism = work the
 * particles did on those contacts minus the elastic energy the open ones still hold.
 */
namespace pdamp::dem
{
  /** @brief Snapshot of the ledger at the current time level [J]. */
  struct EnergyLedger
  {
    double kinetic_translational  = 0.0; ///< sum 1/2 m v^2
    double kinetic_rotational     = 0.0; ///< sum 1/2 I omega^2
    double gravitational          = 0.0; ///< sum -m g.x (zero at the world origin)
    double stored_normal          = 0.0; ///< elastic energy of the normal springs of open contacts
    double stored_tangential      = 0.0; ///< elastic energy of the tangential springs of open contacts
    double work_walls             = 0.0; ///< work done on the particles by the moving walls (input)
    double dissipated_normal      = 0.0; ///< by viscoelastic/damped normal contact, pairs and walls
    double dissipated_friction_pp = 0.0; ///< by particle-particle friction
    double dissipated_friction_pw = 0.0; ///< by particle-wall friction
    double initial_mechanical     = 0.0; ///< mechanical() at the start of the run
    /// The residual velocity Verlet leaves besides round-off, bounded by its end terms
    /// dt^2/8 sum (|F|^2/m + |T|^2/I) now plus at the start (F the total force, gravity
    /// included): the sum over steps of (F_{n+1}^2 - F_n^2) telescopes. Large only while
    /// stiff contacts are loaded at a coarse step (dem/ledger_guard.h).
    double verlet_end_terms       = 0.0;

    /** @brief Kinetic + gravitational + stored elastic energy. */
    double mechanical() const noexcept
    {
      return kinetic_translational + kinetic_rotational + gravitational + stored_normal +
             stored_tangential;
    }

    /** @brief Total dissipated energy. */
    double dissipated() const noexcept
    {
      return dissipated_normal + dissipated_friction_pp + dissipated_friction_pw;
    }

    /** @brief input - (stored now - stored at start) - dissipated. */
    double residual() const noexcept
    {
      return work_walls - (mechanical() - initial_mechanical) - dissipated();
    }
  };
} // namespace pdamp::dem
