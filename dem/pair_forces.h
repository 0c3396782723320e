#pragma once
/**
 * @file pair_forces.h
 * @brief The particle-particle contact loop, templated on the contact law so that it holds no
 * virtual call (docs/code-structure.md section 2). Sign conventions as LAMMPS pair granular:
 * normal from j to i, contact arms -R_i n and +R_j n.
 */
#include "dem/contact_chunk.h"
#include "dem/contact_guard.h"
#include "dem/contact_kernels.h"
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
   * @param[in,out] table  the pair rows: history, trace and touching updated
   * @param[in,out] p      positions at t + dt and half-step velocities in; force and torque summed
   * @param[in]     dt     time step [s]
   * @param[in,out] work   contact work to add to, or nullptr to book none (the initial forces)
   * @param[out]    chunk  scratch for the chunked law evaluation
   * @param[in,out] guard  overlap and fast-closing checks (contact_guard.h)
   */
  template <class Law>
  void pair_forces(const Law& law, const std::uint32_t* order, std::size_t n_rows,
                   ContactTable<typename Law::History>& table, Particles& p, double dt, ContactWork* work,
                   ContactChunk& chunk, ContactGuard& guard)
  {
    using History                      = typename Law::History;
    const Eigen::Vector3d* const X     = p.position_world.data();
    const Eigen::Vector3d* const V     = p.velocity_world.data();
    const Eigen::Vector3d* const W     = p.omega_world.data();
    Eigen::Vector3d* const       F     = p.force_world.data();
    Eigen::Vector3d* const       T     = p.torque_world.data();
    const double* const          R     = p.radius.data();
    const std::uint32_t* const   I     = table.first.data();
    const std::uint32_t* const   J     = table.second.data();
    const double* const          S     = table.reach.data();
    std::uint8_t* const          on    = table.touching.data();
    ContactTrace* const          tr    = table.trace.data();
    History* const               hi    = table.history.data();
    const bool                   count = work != nullptr;
    ContactWorkSum               sum_w;
    const double* const RS = table.r_star.data();
    const double* const MS = table.m_star.data();
    ContactChunk&       c  = chunk;
    // In chunks (dem/contact_chunk.h): scan the rows for the contacts closed now (a lane each)
    // or closed at the last step and open now (no lane: their state is dropped), run the law and
    // the ledger over the lanes, then scatter forces, work and state in the rows' order. In a
    // shaken bed (a granular gas) most rows are apart and cost only the distance test.
    for (std::size_t q = 0; q < n_rows;)
    {
      std::size_t n_events = 0, m = 0;
      for (; q < n_rows && n_events < ContactChunk::N; ++q)
      {
        const std::uint32_t   r   = order[q];
        const std::uint32_t   i   = I[r], j = J[r];
        const Eigen::Vector3d d   = X[i] - X[j];
        const double          r2  = d.squaredNorm();
        const double          sum = S[r];
        if (!(r2 < sum * sum))
        {
          if (on[r])
          {
            c.row[n_events]    = r;
            c.lane[n_events++] = -1;
          }
          continue;
        }
        c.row[n_events]             = r;
        c.lane[n_events++]          = static_cast<std::int32_t>(m);
        const Eigen::Vector3d vr   = V[i] - V[j];
        const Eigen::Vector3d wsum = R[i] * W[i] + R[j] * W[j];
        const ContactTrace&   t    = tr[r];
        for (int a = 0; a < 3; ++a)
        {
          c.d[a][m]           = d[a];
          c.v_rel[a][m]       = vr[a];
          c.spin[a][m]        = wsum[a];
          c.prev_force[a][m]  = t.force_prev[a];
          c.prev_normal[a][m] = t.normal_prev[a];
        }
        c.r2[m]           = r2;
        c.reach[m]        = sum;
        c.R_star[m]       = RS[r]; // eq. 4
        c.m_star[m]       = MS[r];
        c.prev_f_n[m]     = t.f_n_prev;
        c.was_touching[m] = on[r] ? 1.0 : 0.0;
        Law::load_state(hi[r], c, m);
        ++m;
      }
      pair_kinematics(c, m);
      law.force_chunk(c, m);
      pair_results(c, m, dt);
      // Rows in key order share sphere i in runs (a sphere's rows with its larger-id neighbours):
      // its force and torque stay in registers while i repeats, written back when it changes.
      // Every F[x], T[x] then sees the same additions in the same order as before (j != i in a
      // row, and a sphere is written back before it is read again as a later row's i), so the
      // bits are too; written back to back through memory, each row waited on the last one's
      // store (a quarter of the pair loop in a resting bed).
      std::uint32_t held = ~std::uint32_t{0};
      double        F_held[3] = {}, T_held[3] = {};
      const auto    write_back = [&]() {
        if (held == ~std::uint32_t{0})
          return;
        for (int a = 0; a < 3; ++a)
        {
          F[held][a] = F_held[a];
          T[held][a] = T_held[a];
        }
      };
      for (std::size_t e = 0; e < n_events; ++e)
      {
        const std::uint32_t r = c.row[e];
        const std::uint32_t i = I[r], j = J[r];
        if (c.lane[e] < 0)
        {
          // Opened during this step: last half of its trapezoidal work, then drop the state.
          if (count)
          {
            double dx[3], dth[3];
            for (int a = 0; a < 3; ++a)
            {
              dx[a]  = dt * (V[i][a] - V[j][a]);
              dth[a] = dt * (R[i] * W[i][a] + R[j] * W[j][a]);
            }
            sum_w.opened(tr[r], dx, dth);
          }
          tr[r] = ContactTrace{};
          hi[r] = History{};
          on[r] = 0;
          continue;
        }
        const auto k = static_cast<std::size_t>(c.lane[e]);
        guard.check(c, k, on[r] != 0, guard.fast_pair, guard.closing_pair);
        if (i != held)
        {
          write_back();
          held = i;
          for (int a = 0; a < 3; ++a)
          {
            F_held[a] = F[i][a];
            T_held[a] = T[i][a];
          }
        }
        double* const Fj = F[j].data();
        double* const Tj = T[j].data();
        for (int a = 0; a < 3; ++a)
        {
          F_held[a] += c.force[a][k];
          Fj[a] -= c.force[a][k];
          T_held[a] -= R[i] * c.n_cross_f_t[a][k];
          Tj[a] -= R[j] * c.n_cross_f_t[a][k];
        }
        if (count)
        {
          sum_w.normal -= c.work_normal[k];
          sum_w.tangential -= c.work_tangential[k];
        }
        Law::store_state(hi[r], c, k);
        ContactTrace& t = tr[r];
        t.force_prev    = Eigen::Vector3d(c.force[0][k], c.force[1][k], c.force[2][k]);
        t.normal_prev   = Eigen::Vector3d(c.normal[0][k], c.normal[1][k], c.normal[2][k]);
        t.f_n_prev      = c.f_n[k];
        on[r]           = 1;
      }
      write_back();
    }
    if (count)
    {
      work->normal_pp += sum_w.normal;
      work->tangential_pp += sum_w.tangential;
    }
  }
} // namespace pdamp::dem
