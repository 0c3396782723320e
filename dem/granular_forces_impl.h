#pragma once
/**
 * @file granular_forces_impl.h
 * @brief The two contact loops of GranularStepper<Law> and its ledger (include only where
 * instantiated). Sign conventions as LAMMPS pair granular: normal from j (or the wall) to i,
 * contact arms -R_i n and +R_j n.
 *
 * Ledger: each contact's force enters with the trapezoidal rule over the step's contact-point
 * displacement, 1/2 (f_old . ds_old + f_new . ds_new), ds = dt (v_i - v_j) + arms x dt omega at
 * the half-step velocities; summed over contacts this is exactly the work velocity-Verlet's
 * kinetic energy sees, up to the O(dt^2) term dt^2/8 sum |f|^2/m at the run's ends.
 */
#include "dem/granular_stepper_impl.h"

namespace pdamp::dem
{
  template <class Law>
  void GranularStepper<Law>::pair_forces(bool count_work)
  {
    const Eigen::Vector3d* const X  = p_.position_world.data();
    const Eigen::Vector3d* const V  = p_.velocity_world.data();
    const Eigen::Vector3d* const W  = p_.omega_world.data();
    Eigen::Vector3d* const       F  = p_.force_world.data();
    Eigen::Vector3d* const       T  = p_.torque_world.data();
    const double* const          R  = p_.radius.data();
    const double* const          IM = p_.inv_mass.data();
    const std::uint32_t* const   I  = pairs_.first.data();
    const std::uint32_t* const   J  = pairs_.second.data();
    const double* const          S  = pairs_.reach.data();
    std::uint8_t* const          on = pairs_.touching.data();
    ContactTrace* const          tr = pairs_.trace.data();
    History* const               hi = pairs_.history.data();
    double cw_n = 0.0, cw_t = 0.0;
    // Pass 1, lean: the few rows that touch now or did at the last step (a shaken bed is a
    // granular gas: most candidates are apart).
    // Rows are visited by gap bin: bin b (gaps from b skin/n at the last rebuild) can hold a closed
    // contact only once two particles may have closed that gap, 2 disp_bound > b skin/n. A row that
    // touched before is in a visited bin, since the bound only grows between rebuilds.
    std::size_t n_rows = pairs_.size();
    if (!rotated_)
      for (int b = 1; b < n_gap_bins; ++b)
        if (2.0 * disp_bound_ * n_gap_bins <= b * skin_)
        {
          n_rows = gap_bin_end_[b - 1];
          break;
        }
    const std::uint32_t* const order  = rows_by_gap_.data();
    std::uint32_t* const       busy   = busy_rows_.data();
    std::size_t                n_busy = 0;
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
        // Contact opened during this step: last half of its trapezoidal work, then drop state.
        if (count_work)
        {
          const Eigen::Vector3d dx  = dt_ * (V[i] - V[j]);
          const Eigen::Vector3d dth = dt_ * (R[i] * W[i] + R[j] * W[j]);
          const double s_old  = tr[r].force_prev.dot(dx) - triple(tr[r].normal_prev, tr[r].force_prev, dth);
          const double wn_old = tr[r].f_n_prev * tr[r].normal_prev.dot(dx);
          cw_n -= 0.5 * wn_old;
          cw_t -= 0.5 * (s_old - wn_old);
        }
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
      const ContactForce    cf = pair_law_.force(k, hi[r]);
      const Eigen::Vector3d f  = cf.normal * n + cf.tangential; // eq. 2, on i
      const Eigen::Vector3d tq = cross3(n, cf.tangential);
      F[i] += f;
      F[j] -= f;
      T[i] -= R[i] * tq;
      T[j] -= R[j] * tq;
      if (count_work)
      {
        const Eigen::Vector3d dx  = dt_ * vr;
        const Eigen::Vector3d dth = dt_ * wsum;
        double s = f.dot(dx) - tq.dot(dth), wn = cf.normal * k.v_n * dt_;
        if (on[r])
        {
          s += tr[r].force_prev.dot(dx) - triple(tr[r].normal_prev, tr[r].force_prev, dth);
          wn += tr[r].f_n_prev * tr[r].normal_prev.dot(dx);
        }
        cw_n -= 0.5 * wn;
        cw_t -= 0.5 * (s - wn);
      }
      tr[r].force_prev  = f;
      tr[r].normal_prev = n;
      tr[r].f_n_prev    = cf.normal;
      on[r]             = 1;
    }
    work_.normal_pp += cw_n;
    work_.tangential_pp += cw_t;
  }

  template <class Law>
  void GranularStepper<Law>::wall_forces(bool count_work)
  {
    const Eigen::Vector3d* const X  = p_.position_world.data();
    const Eigen::Vector3d* const V  = p_.velocity_world.data();
    const Eigen::Vector3d* const W  = p_.omega_world.data();
    Eigen::Vector3d* const       F  = p_.force_world.data();
    Eigen::Vector3d* const       T  = p_.torque_world.data();
    const double* const          IM = p_.inv_mass.data();
    const std::uint32_t* const   I  = walls_.first.data();
    const std::uint32_t* const   Wl = walls_.second.data();
    const double* const          S  = walls_.reach.data();
    std::uint8_t* const          on = walls_.touching.data();
    ContactTrace* const          tr = walls_.trace.data();
    History* const               hi = walls_.history.data();
    const pdamp::CavityMotion&   cm = cavity_.motion();
    const Eigen::Matrix3d        Q  = cm.rotation_world;
    const Eigen::Matrix3d        Qt = Q.transpose();
    const Eigen::Vector3d        c  = cm.position_world;
    const Eigen::Vector3d        dc = c - cavity_.previous_position_world();
    const Eigen::Vector3d        h_c = cavity_.half_size();
    double cw_n = 0.0, cw_t = 0.0, w_in = 0.0;
    Eigen::Vector3d force_on_cavity = Eigen::Vector3d::Zero(), moment_on_cavity = Eigen::Vector3d::Zero();
    // Pass 1, lean: the rows that overlap now or touched at the last step. While the cavity has
    // not rotated since the rebuild its axes are the world's, and a face's distance is one
    // coordinate.
    const std::size_t          n_rows = walls_.size();
    std::uint32_t* const       busy   = busy_rows_.data();
    std::size_t                n_busy = 0;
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
    if (!rotated_)
      collect([&](std::uint32_t i, int axis) { return X[i][axis] - c[axis]; });
    else
      collect([&](std::uint32_t i, int axis) { return Q.col(axis).dot(X[i] - c); });
    // Pass 2: forces of the closed contacts, state dropped for those that opened.
    for (std::size_t b = 0; b < n_busy; ++b)
    {
      const std::size_t   r = busy[b];
      const std::uint32_t i = I[r], w = Wl[r];
      const int           axis = static_cast<int>(w / 2);
      const double        sign = (w % 2 == 0) ? 1.0 : -1.0; // inward normal = sign * cavity axis
      const double        Ri   = S[r];
      // Overlap with the face: only the cavity coordinate along its axis is needed.
      const double alpha = Ri - (h_c[axis] + sign * Q.col(axis).dot(X[i] - c));
      if (alpha <= 0.0)
      {
        if (count_work)
        {
          const Eigen::Vector3d arm = X[i] - Ri * tr[r].normal_prev - c;
          const Eigen::Vector3d dw  = dc + dt_ * cross3(cm.angular_velocity_world, arm);
          const Eigen::Vector3d dx  = dt_ * V[i] - dw;
          const Eigen::Vector3d dth = dt_ * Ri * W[i];
          const double s_old  = tr[r].force_prev.dot(dx) - triple(tr[r].normal_prev, tr[r].force_prev, dth);
          const double wn_old = tr[r].f_n_prev * tr[r].normal_prev.dot(dx);
          cw_n -= 0.5 * wn_old;
          cw_t -= 0.5 * (s_old - wn_old);
          w_in += 0.5 * tr[r].force_prev.dot(dw);
        }
        tr[r] = ContactTrace{};
        hi[r] = History{};
        on[r] = 0;
        continue;
      }
      const Eigen::Vector3d n_c  = BoxCavity::inward_normal(w);
      const Eigen::Vector3d n_w  = sign * Q.col(axis);
      const Eigen::Vector3d arm  = X[i] - Ri * n_w - c; // contact point - inside centre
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
      const ContactForce    cf = wall_law_.force(k, hi[r]); // cavity frame
      const Eigen::Vector3d ft = Q * cf.tangential;
      const Eigen::Vector3d f  = cf.normal * n_w + ft;
      const Eigen::Vector3d tq = cross3(n_w, ft);
      F[i] += f;
      T[i] -= Ri * tq;
      force_on_cavity -= f;
      moment_on_cavity -= cross3(arm, f);
      if (count_work)
      {
        // Wall displacement of the contact point over the step is input; the rest is contact work.
        const Eigen::Vector3d dw  = dc + dt_ * cross3(cm.angular_velocity_world, arm);
        const Eigen::Vector3d dx  = dt_ * V[i] - dw;
        const Eigen::Vector3d dth = dt_ * Ri * W[i];
        double          s = f.dot(dx) - tq.dot(dth), wn = cf.normal * n_w.dot(dx);
        Eigen::Vector3d f_sum = f;
        if (on[r])
        {
          s += tr[r].force_prev.dot(dx) - triple(tr[r].normal_prev, tr[r].force_prev, dth);
          wn += tr[r].f_n_prev * tr[r].normal_prev.dot(dx);
          f_sum += tr[r].force_prev;
        }
        cw_n -= 0.5 * wn;
        cw_t -= 0.5 * (s - wn);
        w_in += 0.5 * f_sum.dot(dw);
      }
      tr[r].force_prev  = f;
      tr[r].normal_prev = n_w;
      tr[r].f_n_prev    = cf.normal;
      on[r]             = 1;
    }
    wrench_.force_world += force_on_cavity;
    wrench_.moment_world += moment_on_cavity;
    work_.normal_pw += cw_n;
    work_.tangential_pw += cw_t;
    work_.walls_input += w_in;
  }

  template <class Law>
  EnergyLedger GranularStepper<Law>::ledger() const
  {
    EnergyLedger L;
    for (std::uint32_t i = 0; i < p_.size(); ++i)
    {
      const double    m = p_.mass(i);
      Eigen::Vector3d v, w;
      full_step_velocity(i, v, w);
      L.kinetic_translational += 0.5 * m * v.squaredNorm();
      L.kinetic_rotational += 0.5 / p_.inv_inertia[i] * w.squaredNorm();
      L.gravitational -= m * options_.gravity_world.dot(p_.position_world[i]);
    }
    double u_n = 0.0, u_t_pp = 0.0, u_t_pw = 0.0;
    for (std::size_t r = 0; r < pairs_.size(); ++r)
      if (pairs_.touching[r])
      {
        const std::uint32_t i = pairs_.first[r], j = pairs_.second[r];
        const double sum   = pairs_.reach[r];
        const double alpha = sum - (p_.position_world[i] - p_.position_world[j]).norm();
        if (alpha <= 0.0)
          continue;
        const double Rs = p_.radius[i] * p_.radius[j] / sum;
        u_n += pair_law_.stored_normal(alpha, Rs, pairs_.history[r]);
        u_t_pp += pair_law_.stored_tangential(alpha, Rs, pairs_.history[r]);
      }
    for (std::size_t r = 0; r < walls_.size(); ++r)
      if (walls_.touching[r])
      {
        const std::uint32_t i = walls_.first[r];
        const double alpha =
          p_.radius[i] - cavity_.distance(cavity_.to_cavity(p_.position_world[i]), walls_.second[r]);
        if (alpha <= 0.0)
          continue;
        u_n += wall_law_.stored_normal(alpha, p_.radius[i], walls_.history[r]);
        u_t_pw += wall_law_.stored_tangential(alpha, p_.radius[i], walls_.history[r]);
      }
    L.stored_normal          = u_n;
    L.stored_tangential      = u_t_pp + u_t_pw;
    L.work_walls             = work_.walls_input;
    L.dissipated_normal      = work_.normal_pp + work_.normal_pw - u_n;
    L.dissipated_friction_pp = work_.tangential_pp - u_t_pp;
    L.dissipated_friction_pw = work_.tangential_pw - u_t_pw;
    L.initial_mechanical     = initial_mechanical_;
    return L;
  }
} // namespace pdamp::dem
