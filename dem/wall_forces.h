#pragma once
/**
 * @file wall_forces.h
 * @brief The particle-wall contact loop, templated on the contact law (docs/code-structure.md
 * section 2). Normal from the wall to i, contact arm -R_i n; the law sees the contact in the
 * cavity frame, where wall springs are kept (section 3).
 */
#include "dem/box_cavity.h"
#include "dem/contact_chunk.h"
#include "dem/contact_guard.h"
#include "dem/contact_kinematics.h"
#include "dem/contact_table.h"
#include "dem/contact_work.h"
#include "dem/particles.h"
#include "core/cavity_boundary.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>

namespace pdamp::dem
{
  /**
   * @brief Add the forces and torques of the closed particle-wall contacts to p and their
   * reaction to the cavity's wrench; drop the state of contacts that opened; book their work.
   * @param[in]     law     the particle-wall law
   * @param[in]     cavity  the box at t + dt (and its position at t, for the walls' work)
   * @param[in]     rotated the cavity's axes may differ from the world's (NeighbourList::rotated())
   * @param[out]    busy    scratch of at least table.size() rows
   * @param[in,out] table   the wall rows: history, trace and touching updated
   * @param[in,out] p       positions at t + dt and half-step velocities in; force and torque summed
   * @param[in]     dt      time step [s]
   * @param[in,out] wrench  force and moment (about the inside centre) on the cavity, summed
   * @param[in,out] work    contact work to add to, or nullptr to book none (the initial forces)
   * @param[out]    chunk   scratch for the chunked law evaluation
   * @param[in,out] guard   overlap and fast-closing checks (contact_guard.h)
   */
  template <class Law>
  void wall_forces(const Law& law, const BoxCavity& cavity, bool rotated, std::uint32_t* busy,
                   ContactTable<typename Law::History>& table, Particles& p, double dt,
                   pdamp::CavityWrench& wrench, ContactWork* work, ContactChunk& chunk, ContactGuard& guard)
  {
    using History                     = typename Law::History;
    const Eigen::Vector3d* const X    = p.position_world.data();
    const Eigen::Vector3d* const V    = p.velocity_world.data();
    const Eigen::Vector3d* const W    = p.omega_world.data();
    Eigen::Vector3d* const       F    = p.force_world.data();
    Eigen::Vector3d* const       T    = p.torque_world.data();
    const std::uint32_t* const   I    = table.first.data();
    const std::uint32_t* const   Wl   = table.second.data();
    const double* const          S    = table.reach.data();
    std::uint8_t* const          on   = table.touching.data();
    ContactTrace* const          tr   = table.trace.data();
    History* const               hi   = table.history.data();
    const pdamp::CavityMotion&   cm   = cavity.motion();
    const Eigen::Matrix3d        Q    = cm.rotation_world;
    const Eigen::Matrix3d        Qt   = Q.transpose();
    const Eigen::Vector3d        c    = cm.position_world;
    const Eigen::Vector3d        dc   = c - cavity.previous_position_world();
    const Eigen::Vector3d        h_c  = cavity.half_size();
    const bool                   count = work != nullptr;
    ContactWorkSum               sum_w;
    Eigen::Vector3d force_on_cavity = Eigen::Vector3d::Zero(), moment_on_cavity = Eigen::Vector3d::Zero();
    // Pass 1, lean: the rows that overlap now or touched at the last step. While the cavity's
    // axes are the world's (never tilted since the rebuild), a face's distance is one coordinate.
    const std::size_t n_rows = table.size();
    std::size_t       n_busy = 0;
    // distance(i, axis): particle i's cavity coordinate along axis, relative to the centre.
    auto collect = [&](auto distance) {
      for (std::size_t r = 0; r < n_rows; ++r)
      {
        const std::uint32_t w     = Wl[r];
        const int           axis  = static_cast<int>(w / 2);
        const double        sign  = (w % 2 == 0) ? 1.0 : -1.0;
        const double        alpha = S[r] - (h_c[axis] + sign * distance(I[r], axis));
        busy[n_busy]              = static_cast<std::uint32_t>(r);
        n_busy += (alpha > 0.0) | on[r];
      }
    };
    if (!rotated)
      collect([&](std::uint32_t i, int axis) { return X[i][axis] - c[axis]; });
    else
      collect([&](std::uint32_t i, int axis) { return Q.col(axis).dot(X[i] - c); });
    // Pass 2 in chunks of closed contacts (dem/contact_chunk.h): the kinematics in the cavity
    // frame gathered per contact, the law over the chunk's lanes, then forces, wrench, ledger
    // work and state in the rows' order. Contacts that opened get no lane. Vectors are three
    // doubles here (see ContactWorkSum), products summed as Eigen sums them.
    const double* const MS = table.m_star.data();
    ContactChunk&       ch = chunk;
    const double*       w_c = cm.angular_velocity_world.data();
    auto cross = [](const double* a, const double* b, double* out) {
      out[0] = a[1] * b[2] - a[2] * b[1];
      out[1] = a[2] * b[0] - a[0] * b[2];
      out[2] = a[0] * b[1] - a[1] * b[0];
    };
    // The wall's inward normal in the world frame and the contact point relative to the inside
    // centre, of row r.
    auto geometry = [&](const std::size_t r, double* n_w, double* arm) {
      const std::uint32_t w    = Wl[r];
      const int           axis = static_cast<int>(w / 2);
      const double        sign = (w % 2 == 0) ? 1.0 : -1.0; // inward normal = sign * cavity axis
      const double*       x    = X[I[r]].data();
      for (int a = 0; a < 3; ++a)
      {
        n_w[a] = sign * Q(a, axis);
        arm[a] = (x[a] - S[r] * n_w[a]) - c[a];
      }
    };
    // A cavity that only translates (the lumped model, a shaken box): its axes are the world's
    // and it does not spin, so the frame changes and the spin terms below are identities (they
    // would only change the sign of an exact zero) and are skipped.
    const bool still = !rotated && cm.angular_velocity_world == Eigen::Vector3d::Zero();
    // The wall's displacement over the step at the contact point arm, dc + dt w_c x arm.
    auto wall_displacement = [&](const double* arm, double* dw) {
      double wxa[3] = {0.0, 0.0, 0.0};
      if (!still)
        cross(w_c, arm, wxa);
      for (int a = 0; a < 3; ++a)
        dw[a] = still ? dc[a] : dc[a] + dt * wxa[a];
    };
    for (std::size_t b = 0; b < n_busy;)
    {
      std::size_t n_events = 0, m = 0;
      for (; b < n_busy && n_events < ContactChunk::N; ++b)
      {
        const std::uint32_t r    = busy[b];
        const std::uint32_t i    = I[r], w = Wl[r];
        const int           axis = static_cast<int>(w / 2);
        const double        sign = (w % 2 == 0) ? 1.0 : -1.0;
        const double        Ri   = S[r];
        // Overlap with the face: only the cavity coordinate along its axis is needed.
        const double alpha = Ri - (h_c[axis] + sign * Q.col(axis).dot(X[i] - c));
        ch.row[n_events]   = r;
        if (alpha <= 0.0)
        {
          ch.lane[n_events++] = -1;
          continue;
        }
        ch.lane[n_events++] = static_cast<std::int32_t>(m);
        double n_w[3], arm[3], nxw[3], wxa[3] = {0.0, 0.0, 0.0}, vrel_w[3];
        geometry(r, n_w, arm);
        // Contact-point velocity of the sphere minus the wall's material velocity there, then
        // in the cavity frame.
        cross(n_w, W[i].data(), nxw);
        if (!still)
          cross(w_c, arm, wxa);
        for (int a = 0; a < 3; ++a)
          vrel_w[a] = ((V[i][a] + Ri * nxw[a]) - cm.velocity_world[a]) - wxa[a];
        // Rotations stay Eigen products: their sums are ordered differently per row.
        const Eigen::Vector3d vrel_c = still ? Eigen::Vector3d(vrel_w[0], vrel_w[1], vrel_w[2])
                                             : Eigen::Vector3d(Qt * Eigen::Vector3d(vrel_w[0], vrel_w[1], vrel_w[2]));
        const double v_n = sign * vrel_c[axis];
        ch.overlap[m]    = alpha;
        ch.v_n[m]        = v_n;
        ch.R_star[m]     = Ri; // flat wall: R* = R_i (docs/design.md section 2)
        ch.m_star[m]     = MS[r];
        for (int a = 0; a < 3; ++a)
        {
          const double n_c = a == axis ? sign : 0.0; // BoxCavity::inward_normal(w)
          ch.normal[a][m]  = n_c;
          ch.v_t[a][m]     = vrel_c[a] - v_n * n_c;
        }
        Law::load_state(hi[r], ch, m);
        ++m;
      }
      law.force_chunk(ch, m); // cavity frame
      for (std::size_t e = 0; e < n_events; ++e)
      {
        const std::uint32_t r  = ch.row[e];
        const std::uint32_t i  = I[r];
        const double        Ri = S[r];
        const double*       v  = V[i].data();
        const double*       om = W[i].data();
        if (ch.lane[e] < 0)
        {
          // Opened during this step: last half of its trapezoidal work, then drop the state.
          if (count)
          {
            const double* x  = X[i].data();
            const double* np = tr[r].normal_prev.data();
            double        arm[3], dw[3], dx[3], dth[3];
            for (int a = 0; a < 3; ++a)
              arm[a] = (x[a] - Ri * np[a]) - c[a];
            wall_displacement(arm, dw);
            for (int a = 0; a < 3; ++a)
            {
              dx[a]  = dt * v[a] - dw[a];
              dth[a] = dt * Ri * om[a];
            }
            sum_w.opened(tr[r], dx, dth);
            sum_w.wall_moved(tr[r].force_prev.data(), dw);
          }
          tr[r] = ContactTrace{};
          hi[r] = History{};
          on[r] = 0;
          continue;
        }
        const auto k = static_cast<std::size_t>(ch.lane[e]);
        guard.check(ch, k, on[r] != 0, guard.fast_wall, guard.closing_wall);
        double     n_w[3], arm[3];
        geometry(r, n_w, arm);
        // Back to the world frame: f_t = Q f_t,cavity; f = f_n n_w + f_t; tq = n_w x f_t.
        const double t[3] = {ch.f_t[0][k], ch.f_t[1][k], ch.f_t[2][k]};
        const double f_n  = ch.f_n[k];
        const Eigen::Vector3d ft_w =
          still ? Eigen::Vector3d(t[0], t[1], t[2]) : Eigen::Vector3d(Q * Eigen::Vector3d(t[0], t[1], t[2]));
        const double          ft[3] = {ft_w[0], ft_w[1], ft_w[2]};
        double                f[3], tq[3], axf[3];
        for (int a = 0; a < 3; ++a)
          f[a] = f_n * n_w[a] + ft[a];
        cross(n_w, ft, tq);
        cross(arm, f, axf);
        double* const Fi = F[i].data();
        double* const Ti = T[i].data();
        for (int a = 0; a < 3; ++a)
        {
          Fi[a] += f[a];
          Ti[a] -= Ri * tq[a];
          force_on_cavity[a] -= f[a];
          moment_on_cavity[a] -= axf[a];
        }
        if (count)
        {
          // The wall's displacement of the contact point over the step is input; the rest is
          // contact work.
          double dw[3], dx[3], dth[3];
          wall_displacement(arm, dw);
          for (int a = 0; a < 3; ++a)
          {
            dx[a]  = dt * v[a] - dw[a];
            dth[a] = dt * Ri * om[a];
          }
          const bool was_touching = on[r] != 0;
          sum_w.closed(f, tq, f_n * ContactWorkSum::dot(n_w, dx), was_touching, tr[r], dx, dth);
          const double* fp      = tr[r].force_prev.data();
          const double  both[3] = {f[0] + fp[0], f[1] + fp[1], f[2] + fp[2]};
          sum_w.wall_moved(was_touching ? both : f, dw);
        }
        Law::store_state(hi[r], ch, k);
        tr[r].force_prev  = Eigen::Vector3d(f[0], f[1], f[2]);
        tr[r].normal_prev = Eigen::Vector3d(n_w[0], n_w[1], n_w[2]);
        tr[r].f_n_prev    = f_n;
        on[r]             = 1;
      }
    }
    wrench.force_world += force_on_cavity;
    wrench.moment_world += moment_on_cavity;
    if (count)
    {
      work->normal_pw += sum_w.normal;
      work->tangential_pw += sum_w.tangential;
      work->walls_input += sum_w.walls_input;
    }
  }
} // namespace pdamp::dem
