#pragma once
/**
 * @file wall_forces.h
 * @brief The particle-wall contact loop, templated on the contact law (docs/code-structure.md
 * section 2). Normal from the wall to i, contact arm -R_i n; the law sees the contact in the
 * cavity frame, where wall springs are kept (section 3).
 */
#include "dem/box_cavity.h"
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
   */
  template <class Law>
  void wall_forces(const Law& law, const BoxCavity& cavity, bool rotated, std::uint32_t* busy,
                   ContactTable<typename Law::History>& table, Particles& p, double dt,
                   pdamp::CavityWrench& wrench, ContactWork* work)
  {
    using History                     = typename Law::History;
    const Eigen::Vector3d* const X    = p.position_world.data();
    const Eigen::Vector3d* const V    = p.velocity_world.data();
    const Eigen::Vector3d* const W    = p.omega_world.data();
    Eigen::Vector3d* const       F    = p.force_world.data();
    Eigen::Vector3d* const       T    = p.torque_world.data();
    const double* const          IM   = p.inv_mass.data();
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
    // Pass 2: forces of the closed contacts, state dropped for those that opened.
    for (std::size_t b = 0; b < n_busy; ++b)
    {
      const std::size_t   r    = busy[b];
      const std::uint32_t i    = I[r], w = Wl[r];
      const int           axis = static_cast<int>(w / 2);
      const double        sign = (w % 2 == 0) ? 1.0 : -1.0; // inward normal = sign * cavity axis
      const double        Ri   = S[r];
      // Overlap with the face: only the cavity coordinate along its axis is needed.
      const double alpha = Ri - (h_c[axis] + sign * Q.col(axis).dot(X[i] - c));
      if (alpha <= 0.0)
      {
        // Opened during this step: last half of its trapezoidal work, then drop the state.
        if (count)
        {
          const Eigen::Vector3d arm = X[i] - Ri * tr[r].normal_prev - c;
          const Eigen::Vector3d dw  = dc + dt * cross3(cm.angular_velocity_world, arm);
          sum_w.opened(tr[r], dt * V[i] - dw, dt * Ri * W[i]);
          sum_w.wall_moved(tr[r].force_prev, dw);
        }
        tr[r] = ContactTrace{};
        hi[r] = History{};
        on[r] = 0;
        continue;
      }
      const Eigen::Vector3d n_c = BoxCavity::inward_normal(w);
      const Eigen::Vector3d n_w = sign * Q.col(axis);
      const Eigen::Vector3d arm = X[i] - Ri * n_w - c; // contact point - inside centre
      // Contact-point velocity of the sphere minus the wall's material velocity there.
      const Eigen::Vector3d vrel_w =
        V[i] + Ri * cross3(n_w, W[i]) - cm.velocity_world - cross3(cm.angular_velocity_world, arm);
      const Eigen::Vector3d vrel_c = Qt * vrel_w;
      PairKinematics        k;
      k.overlap = alpha;
      k.v_n     = sign * vrel_c[axis];
      k.R_star  = Ri; // flat wall: R* = R_i (docs/design.md section 2)
      k.m_star  = 1.0 / IM[i];
      k.normal  = n_c;
      k.v_t     = vrel_c - k.v_n * n_c;
      const ContactForce    cf = law.force(k, hi[r]); // cavity frame
      const Eigen::Vector3d ft = Q * cf.tangential;
      const Eigen::Vector3d f  = cf.normal * n_w + ft;
      const Eigen::Vector3d tq = cross3(n_w, ft);
      F[i] += f;
      T[i] -= Ri * tq;
      force_on_cavity -= f;
      moment_on_cavity -= cross3(arm, f);
      if (count)
      {
        // The wall's displacement of the contact point over the step is input; the rest is
        // contact work.
        const Eigen::Vector3d dw = dc + dt * cross3(cm.angular_velocity_world, arm);
        const Eigen::Vector3d dx = dt * V[i] - dw;
        const bool            was_touching = on[r] != 0;
        sum_w.closed(f, tq, cf.normal * n_w.dot(dx), was_touching, tr[r], dx, dt * Ri * W[i]);
        sum_w.wall_moved(was_touching ? Eigen::Vector3d(f + tr[r].force_prev) : f, dw);
      }
      tr[r].force_prev  = f;
      tr[r].normal_prev = n_w;
      tr[r].f_n_prev    = cf.normal;
      on[r]             = 1;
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
