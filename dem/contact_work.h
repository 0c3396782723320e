#pragma once
/**
 * @file contact_work.h
 * @brief Energy-ledger work of the contact forces (docs/design.md section 4: the ledger).
 *
 * Each contact's force enters with the trapezoidal rule over the step's contact-point
 * displacement, 1/2 (f_old . ds_old + f_new . ds_new), ds = dt (v_i - v_j) + arms x dt omega at
 * the half-step velocities; summed over contacts this is exactly the work velocity Verlet's
 * kinetic energy sees, up to the O(dt^2) term dt^2/8 sum |f|^2/m at the run's ends. Both contact
 * loops (pair_forces.h, wall_forces.h) book through ContactWorkSum, so the rule is written once.
 */
#include "dem/contact_kinematics.h"
#include "dem/contact_table.h"

#include <Eigen/Core>

namespace pdamp::dem
{
  /** @brief Cumulative contact work of a run, taken from the particles by each mechanism [J]. */
  struct ContactWork
  {
    double normal_pp     = 0.0; ///< by normal forces of particle-particle contacts
    double tangential_pp = 0.0; ///< by tangential forces of particle-particle contacts
    double normal_pw     = 0.0; ///< by normal forces of particle-wall contacts
    double tangential_pw = 0.0; ///< by tangential forces of particle-wall contacts
    double walls_input   = 0.0; ///< done on the particles by the walls' motion
  };

  /**
   * @brief The work one contact loop books in one force evaluation [J], summed locally (in
   * registers) and added to ContactWork once per loop. Displacements over the step: dx of the
   * contact point relative to the other body (translation; for a wall, minus the wall's own
   * displacement there), dth = dt (R_i omega_i + R_j omega_j) of the spins (world frame) [m].
   */
  struct ContactWorkSum
  {
    double normal      = 0.0; ///< taken by normal forces
    double tangential  = 0.0; ///< taken by tangential forces
    double walls_input = 0.0; ///< done by the walls' motion (wall loop only)

    // Vectors come as three doubles: the contact loops keep them in registers, and an
    // Eigen::Vector3d assembled from scalars and read back as one 16-byte load stalls store
    // forwarding there (the sums are Eigen's, (x + y) + z, so the bits are too).

    /**
     * @brief A contact that opened during the step: the last half of its trapezoid, the force of
     * the previous step over this step's displacement.
     * @param[in] tr  the contact's trace (previous force, normal, normal force)
     * @param[in] dx  relative contact-point displacement [m]
     * @param[in] dth spin displacement [m]
     */
    void opened(const ContactTrace& tr, const double dx[3], const double dth[3]) noexcept
    {
      const double* fp     = tr.force_prev.data();
      const double* np     = tr.normal_prev.data();
      const double  s_old  = dot(fp, dx) - triple(np, fp, dth);
      const double  wn_old = tr.f_n_prev * dot(np, dx);
      normal -= 0.5 * wn_old;
      tangential -= 0.5 * (s_old - wn_old);
    }

    /**
     * @brief A closed contact: both halves of the trapezoid (the previous force's half only if
     * it touched at the last step).
     * @param[in] f    force on i now [N]
     * @param[in] tq   n x f_t, whose moment on the spins is -R tq [N]
     * @param[in] wn   normal force times its displacement along the current normal [J]
     * @param[in] was_touching the contact was closed at the last step (tr is valid)
     * @param[in] tr   the contact's trace, not yet overwritten by this step's force
     * @param[in] dx   relative contact-point displacement [m]
     * @param[in] dth  spin displacement [m]
     */
    void closed(const double f[3], const double tq[3], double wn, bool was_touching, const ContactTrace& tr,
                const double dx[3], const double dth[3]) noexcept
    {
      double normal_half = 0.0, tangential_half = 0.0;
      closed_halves(f, tq, wn, was_touching, tr.force_prev.data(), tr.normal_prev.data(), tr.f_n_prev, dx, dth,
                    normal_half, tangential_half);
      normal -= normal_half;
      tangential -= tangential_half;
    }

    /**
     * @brief What closed() books, as two numbers (also the lanes of the pair kernel,
     * dem/contact_kernels.cc): half the trapezoid's normal and tangential work. Branch-free: the
     * previous force's half is selected in (fp, np, fnp: the trace, zero while open), which gives
     * the bits the branch gave.
     */
    static void closed_halves(const double f[3], const double tq[3], const double wn, const bool was_touching,
                              const double fp[3], const double np[3], const double fnp, const double dx[3],
                              const double dth[3], double& normal_half, double& tangential_half) noexcept
    {
      const double s_new  = dot(f, dx) - dot(tq, dth);
      const double s_old  = dot(fp, dx) - triple(np, fp, dth);
      const double wn_old = fnp * dot(np, dx);
      const double s_both = s_new + s_old, wn_both = wn + wn_old;
      const double s      = was_touching ? s_both : s_new;
      const double w      = was_touching ? wn_both : wn;
      normal_half         = 0.5 * w;
      tangential_half     = 0.5 * (s - w);
    }

    /**
     * @brief Work of the wall's motion on the particle: the trapezoid of the contact force over
     * the wall's displacement at the contact point.
     * @param[in] f_sum previous plus current force on i (a missing one is zero) [N]
     * @param[in] dw    the wall's displacement at the contact point over the step [m]
     */
    void wall_moved(const double f_sum[3], const double dw[3]) noexcept { walls_input += 0.5 * dot(f_sum, dw); }

    /** @brief a . b, summed as Eigen sums it. */
    static double dot(const double a[3], const double b[3]) noexcept { return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]; }

    /** @brief (a x b) . c, as dem::triple. */
    static double triple(const double a[3], const double b[3], const double c[3]) noexcept
    {
      return (a[1] * b[2] - a[2] * b[1]) * c[0] + (a[2] * b[0] - a[0] * b[2]) * c[1] +
             (a[0] * b[1] - a[1] * b[0]) * c[2];
    }
  };
} // namespace pdamp::dem
