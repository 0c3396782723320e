#pragma once
/**
 * @file pair_forces.h
 * @brief The particle-particle contact loop, templated on the contact law so that it holds no
 * virtual call (docs/code-structure.md section 2). Sign conventions as LAMMPS pair granular:
 * normal from j to i, contact arms -R_i n and +R_j n.
 */
#include "dem/contact_chunk.h"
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
   * @param[out]    busy   scratch of at least n_rows rows
   * @param[in,out] table  the pair rows: history, trace and touching updated
   * @param[in,out] p      positions at t + dt and half-step velocities in; force and torque summed
   * @param[in]     dt     time step [s]
   * @param[in,out] work   contact work to add to, or nullptr to book none (the initial forces)
   * @param[out]    chunk  scratch for the chunked law evaluation
   */
  template <class Law>
  void pair_forces(const Law& law, const std::uint32_t* order, std::size_t n_rows, std::uint32_t* busy,
                   ContactTable<typename Law::History>& table, Particles& p, double dt, ContactWork* work,
                   ContactChunk& chunk)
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
    // Pass 2 in chunks of closed contacts (dem/contact_chunk.h): gather, the law over the
    // chunk's lanes, then forces, ledger work and state in the rows' order. Contacts that opened
    // get no lane: their state is dropped in the same ordered pass.
    const double* const RS = table.r_star.data();
    const double* const MS = table.m_star.data();
    ContactChunk&       c  = chunk;
    for (std::size_t b = 0; b < n_busy;)
    {
      std::size_t n_events = 0, m = 0;
      for (; b < n_busy && n_events < ContactChunk::N; ++b)
      {
        const std::uint32_t   r   = busy[b];
        const std::uint32_t   i   = I[r], j = J[r];
        const Eigen::Vector3d d   = X[i] - X[j];
        const double          r2  = d.squaredNorm();
        const double          sum = S[r];
        c.row[n_events]           = r;
        if (r2 >= sum * sum)
        {
          c.lane[n_events++] = -1;
          continue;
        }
        c.lane[n_events++]    = static_cast<std::int32_t>(m);
        const Eigen::Vector3d vr   = V[i] - V[j];
        const Eigen::Vector3d wsum = R[i] * W[i] + R[j] * W[j];
        for (int a = 0; a < 3; ++a)
        {
          c.d[a][m]     = d[a];
          c.v_rel[a][m] = vr[a];
          c.spin[a][m]  = wsum[a];
        }
        c.r2[m]     = r2;
        c.reach[m]  = sum;
        c.R_star[m] = RS[r]; // eq. 4
        c.m_star[m] = MS[r];
        Law::load_state(hi[r], c, m);
        ++m;
      }
      pair_kinematics(c, m);
      law.force_chunk(c, m);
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
        // In scalars (see ContactWorkSum): f = f_n n + f_t (eq. 2, on i), tq = n x f_t.
        const auto   k = static_cast<std::size_t>(c.lane[e]);
        const double n[3] = {c.normal[0][k], c.normal[1][k], c.normal[2][k]};
        const double t[3] = {c.f_t[0][k], c.f_t[1][k], c.f_t[2][k]};
        const double f_n  = c.f_n[k];
        const double f[3] = {f_n * n[0] + t[0], f_n * n[1] + t[1], f_n * n[2] + t[2]};
        const double tq[3] = {n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0]};
        double* const Fi = F[i].data();
        double* const Fj = F[j].data();
        double* const Ti = T[i].data();
        double* const Tj = T[j].data();
        for (int a = 0; a < 3; ++a)
        {
          Fi[a] += f[a];
          Fj[a] -= f[a];
          Ti[a] -= R[i] * tq[a];
          Tj[a] -= R[j] * tq[a];
        }
        if (count)
        {
          double dx[3], dth[3];
          for (int a = 0; a < 3; ++a)
          {
            dx[a]  = dt * c.v_rel[a][k];
            dth[a] = dt * c.spin[a][k];
          }
          sum_w.closed(f, tq, f_n * c.v_n[k] * dt, on[r] != 0, tr[r], dx, dth);
        }
        Law::store_state(hi[r], c, k);
        tr[r].force_prev  = Eigen::Vector3d(f[0], f[1], f[2]);
        tr[r].normal_prev = Eigen::Vector3d(n[0], n[1], n[2]);
        tr[r].f_n_prev    = f_n;
        on[r]             = 1;
      }
    }
    if (count)
    {
      work->normal_pp += sum_w.normal;
      work->tangential_pp += sum_w.tangential;
    }
  }
} // namespace pdamp::dem
