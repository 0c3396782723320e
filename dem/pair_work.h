#pragma once
/**
 * @file pair_work.h
 * @brief The energy ledger's work of the particle-particle forces, booked per particle rather
 * than per contact (docs/design.md section 4: the ledger).
 *
 * Each contact's force enters the ledger with the trapezoidal rule over the step's contact-point
 * displacement, 1/2 (f_old + f_new) . ds with ds = dt (v_i - v_j) - dt (R_i omega_i + R_j omega_j)
 * x n terms (contact_work.h). Summed over the contacts, a pair's force f on i and -f on j, and
 * the moments -R_i n x f_t and -R_j n x f_t on the spins, regroup by particle:
 *
 *     sum_c f_c . ds_c = dt sum_i (v_i . F_i + omega_i . T_i),
 *
 * with F_i, T_i the sums of the pair forces and moments on sphere i (what the pair loop adds to
 * the particles' force and torque, before the walls add theirs) and v_i, omega_i the step's
 * half-step velocities. The normal share regroups the same way with G_i, the sum of the normal
 * forces f_n n alone. So the pair loop keeps no per-contact trace of the previous step (seven
 * doubles per contact read and written every step: a quarter of its memory traffic in a resting
 * bed); the previous step's F, T and G per particle do the same. The sums are the same numbers
 * grouped differently: the dynamics are untouched bit for bit and the ledger's totals change in
 * the last digits only.
 */
#include "dem/contact_work.h"
#include "dem/particles.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pdamp::dem
{
  /** @brief Pair forces of the previous step per particle (by stable id) and this step's normal sums. */
  class PairWorkByParticle
  {
  public:
    /**
     * @brief This step's sums of the normal forces f_n n per particle (index order), zeroed; the
     * pair loop adds to them as it adds the forces.
     * @param[in] n number of particles
     */
    Eigen::Vector3d* zeroed_normal_sums(const std::uint32_t n)
    {
      normal_sum_.assign(n, Eigen::Vector3d::Zero());
      return normal_sum_.data();
    }

    /**
     * @brief After the pair loop: book both halves of the trapezoid for the whole step (the
     * previous step's forces and this step's over this step's displacement), then keep this
     * step's as the previous ones.
     * @param[in]     p    particles: force_world and torque_world hold the pair forces and moments
     *                     only; half-step velocities
     * @param[in]     dt   time step [s]
     * @param[in,out] work where to book, or nullptr to book nothing (the initial forces)
     */
    void book(const Particles& p, const double dt, ContactWork* work)
    {
      const std::uint32_t n = p.size();
      if (force_prev_.size() != n)
      {
        force_prev_.assign(n, Eigen::Vector3d::Zero());
        torque_prev_.assign(n, Eigen::Vector3d::Zero());
        normal_prev_.assign(n, Eigen::Vector3d::Zero());
      }
      double s = 0.0, s_normal = 0.0; // (f_old + f_new) . v summed, all forces and the normal ones
      for (std::uint32_t i = 0; i < n; ++i)
      {
        const std::uint32_t    id = p.id[i];
        const Eigen::Vector3d& v  = p.velocity_world[i];
        const Eigen::Vector3d& w  = p.omega_world[i];
        s += v.dot(p.force_world[i] + force_prev_[id]) + w.dot(p.torque_world[i] + torque_prev_[id]);
        s_normal += v.dot(normal_sum_[i] + normal_prev_[id]);
        force_prev_[id]  = p.force_world[i];
        torque_prev_[id] = p.torque_world[i];
        normal_prev_[id] = normal_sum_[i];
      }
      if (work != nullptr)
      {
        work->normal_pp -= 0.5 * dt * s_normal;
        work->tangential_pp -= 0.5 * dt * (s - s_normal);
      }
    }

    /** @brief The cavity and everything in it turned by `turn` (GranularStepper::carry_with_cavity). */
    void rotate(const Eigen::Matrix3d& turn)
    {
      for (std::size_t k = 0; k < force_prev_.size(); ++k)
      {
        force_prev_[k]  = turn * force_prev_[k];
        torque_prev_[k] = turn * torque_prev_[k];
        normal_prev_[k] = turn * normal_prev_[k];
      }
    }

  private:
    std::vector<Eigen::Vector3d> force_prev_, torque_prev_, normal_prev_; // by id [N], [N m], [N]
    std::vector<Eigen::Vector3d> normal_sum_;                              // by index, this step [N]
  };
} // namespace pdamp::dem
