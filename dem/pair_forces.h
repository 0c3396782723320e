#pragma once
/**
 * @file pair_forces.h
 * @brief The particle-particle contact loop, templated on the contact law so that it holds no
 * virtual call (docs/code-structure.md section 2). Sign conventions as LAMMPS pair granular:
 * normal from j to i, contact arms -R_i n and +R_j n.
 */
#include "dem/contact_kinematics.h"
#include "dem/contact_table.h"
#include "dem/contact_work.h"
#include "dem/particles.h"

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace pdamp::dem
{
  /**
   * @brief Add the forces and torques of the closed particle-particle contacts to p; drop the
   * state of contacts that opened; book their work.
   * @param[in]     law    the particle-particle law
   * @param[in]     order  the rows in scan order (NeighbourList::pair_scan_order)
   * @param[in]     n_rows leading rows of `order` that may touch (NeighbourList::n_pair_rows_to_scan)
   * @param[out]    busy   scratch of at least n_rows rows
   * @param[in,out] table  the pair rows: history, trace and touching updated
   * @param[in,out] p      positions at t + dt and half-step velocities in; force and torque summed
   * @param[in]     dt     time step [s]
   * @param[in,out] work   contact work to add to, or nullptr to book none (the initial forces)
   */
  template <class Law>
  void pair_forces(const Law& law, const std::uint32_t* order, std::size_t n_rows, std::uint32_t* busy,
                   ContactTable<typename Law::History>& table, Particles& p, double dt, ContactWork* work)
  {
    using History                      = typename Law::History;
    const Eigen::Vector3d* const X     = p.position_world.data();
    const Eigen::Vector3d* const V     = p.velocity_world.data();
    const Eigen::Vector3d* const W     = p.omega_world.data();
    Eigen::Vector3d* const       F     = p.force_world.data();
    Eigen::Vector3d* const       T     = p.torque_world.data();
    const double* const          R     = p.radius.data();
    const double* const          IM    = p.inv_mass.data();
    const std::uint32_t* const   I     = table.first.data();
    const std::uint32_t* const   J     = table.second.data();
    const double* const          S     = table.reach.data();
    std::uint8_t* const          on    = table.touching.data();
    ContactTrace* const          tr    = table.trace.data();
    History* const               hi    = table.history.data();
    const bool                   count = work != nullptr;
    ContactWorkSum               sum_w;
    // Pass 1, lean: the few rows that touch now or did at the last step (a shaken bed is a
    // granular gas: most candidates are apart).
    std::size_t n_busy = 0;
    for (std::size_t q = 0; q < n_rows; ++q)
    {
      const std::uint32_t r  = order[q];
      const double        r2 = (X[I[r]] - X[J[r]]).squaredNorm();
      busy[n_busy]           = r;
      n_busy += (r2 < S[r] * S[r]) | on[r];
    }
    // Pass 2: forces of the closed contacts, state dropped for those that opened.
    for (std::size_t b = 0; b < n_busy; ++b)
    {
      const std::size_t     r   = busy[b];
      const std::uint32_t   i   = I[r], j = J[r];
      const Eigen::Vector3d d   = X[i] - X[j];
      const double          r2  = d.squaredNorm();
      const double          sum = S[r];
      if (r2 >= sum * sum)
      {
        // Opened during this step: last half of its trapezoidal work, then drop the state.
        if (count)
          sum_w.opened(tr[r], dt * (V[i] - V[j]), dt * (R[i] * W[i] + R[j] * W[j]));
        tr[r] = ContactTrace{};
        hi[r] = History{};
        on[r] = 0;
        continue;
      }
      const double          dist = std::sqrt(r2);
      const Eigen::Vector3d n    = d / dist;
      const Eigen::Vector3d vr   = V[i] - V[j];
      const Eigen::Vector3d wsum = R[i] * W[i] + R[j] * W[j];
      PairKinematics        k;
      k.overlap = sum - dist; // eq. 1
      k.v_n     = vr.dot(n);
      k.R_star  = R[i] * R[j] / sum; // eq. 4
      k.m_star  = 1.0 / (IM[i] + IM[j]);
      k.normal  = n;
      // Relative velocity of the contact points, spin included (omega x r,
      // docs/design.md section 2).
      k.v_t = vr - k.v_n * n + cross3(n, wsum);
      const ContactForce    cf = law.force(k, hi[r]);
      const Eigen::Vector3d f  = cf.normal * n + cf.tangential; // eq. 2, on i
      const Eigen::Vector3d tq = cross3(n, cf.tangential);
      F[i] += f;
      F[j] -= f;
      T[i] -= R[i] * tq;
      T[j] -= R[j] * tq;
      if (count)
        sum_w.closed(f, tq, cf.normal * k.v_n * dt, on[r] != 0, tr[r], dt * vr, dt * wsum);
      tr[r].force_prev  = f;
      tr[r].normal_prev = n;
      tr[r].f_n_prev    = cf.normal;
      on[r]             = 1;
    }
    if (count)
    {
      work->normal_pp += sum_w.normal;
      work->tangential_pp += sum_w.tangential;
    }
  }
} // namespace pdamp::dem
