#pragma once
/**
 * @file granular_stepper_impl.h
 * @brief Definitions of GranularStepper<Law> (include only where instantiated).
 */
#include "dem/granular_stepper.h"
#include "core/invalid_parameter.h"
#include "dem/step_kernels.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pdamp::dem
{
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "the step loop walks Vector3d arrays as doubles");

  namespace detail
  {
    template <typename T>
    void permute_vector(std::vector<T>& a, const std::vector<std::uint32_t>& new_to_old)
    {
      std::vector<T> b(a.size());
      for (std::size_t k = 0; k < a.size(); ++k)
        b[k] = a[new_to_old[k]];
      a.swap(b);
    }
  } // namespace detail

  template <class Law>
  GranularStepper<Law>::GranularStepper(Particles particles, const StepperSetup& setup)
    : dt_(setup.dt),
      skin_(0.0),
      options_(setup.options),
      pair_law_(setup.material, ContactKind::particle_particle, setup.dt),
      wall_law_(setup.material, ContactKind::particle_wall, setup.dt),
      p_(std::move(particles)),
      cavity_(setup.inside_size, setup.motion)
  {
    if (!(dt_ > 0.0))
      pdamp::reject_parameter("time/dt", dt_, "must be positive");
    if (!(options_.skin_fraction >= 0.0))
      pdamp::reject_parameter("skin fraction", options_.skin_fraction, "must not be negative");
    const double r_max = p_.size() > 0 ? *std::max_element(p_.radius.begin(), p_.radius.end()) : 0.0;
    skin_ = options_.skin_fraction * 2.0 * r_max;
    rebuild();
    std::fill(p_.force_world.begin(), p_.force_world.end(), Eigen::Vector3d::Zero());
    std::fill(p_.torque_world.begin(), p_.torque_world.end(), Eigen::Vector3d::Zero());
    pair_forces(false);
    wall_forces(false);
    initial_mechanical_ = ledger().mechanical();
  }

  template <class Law>
  void GranularStepper<Law>::rebuild()
  {
    const Eigen::Matrix3d Qt = cavity_.motion().rotation_world.transpose();
    const Eigen::Vector3d c  = cavity_.motion().position_world;
    p_cavity_.resize(p_.size());
    for (std::uint32_t i = 0; i < p_.size(); ++i)
      p_cavity_[i] = Qt * (p_.position_world[i] - c);
    // A centre more than its radius beyond a wall has crossed it: only a blow-up (or a start
    // outside the cavity) does that, and the grid must never bin such a particle.
    const Eigen::Vector3d half = cavity_.half_size();
    for (std::uint32_t i = 0; i < p_.size(); ++i)
      if (!((p_cavity_[i].cwiseAbs() - half).maxCoeff() <= p_.radius[i]))
        throw std::runtime_error("sphere " + std::to_string(p_.id[i]) + " left the cavity at t = " +
                                 std::to_string(time_) + " s: the run went unstable (reduce time/dt)");
    if (options_.reorder_on_rebuild && p_.size() > 1)
    {
      grid_.bin(p_cavity_, p_.radius, p_.id, cavity_, skin_);
      const std::vector<std::uint32_t> order = grid_.cell_order();
      p_.permute(order);
      detail::permute_vector(p_cavity_, order);
    }
    grid_.bin(p_cavity_, p_.radius, p_.id, cavity_, skin_);
    // New candidate rows, then history and ledger trace merged over from the old rows by key.
    grid_.pairs(p_cavity_, p_.radius, p_.id, scratch_.key, scratch_.first, scratch_.second);
    scratch_.carry_over_from(pairs_);
    std::swap(pairs_, scratch_);
    pairs_.reach.resize(pairs_.size());
    for (std::size_t r = 0; r < pairs_.size(); ++r)
      pairs_.reach[r] = p_.radius[pairs_.first[r]] + p_.radius[pairs_.second[r]];
    grid_.walls(p_cavity_, p_.radius, p_.id, cavity_, scratch_.key, scratch_.first, scratch_.second);
    scratch_.carry_over_from(walls_);
    std::swap(walls_, scratch_);
    walls_.reach.resize(walls_.size());
    for (std::size_t r = 0; r < walls_.size(); ++r)
      walls_.reach[r] = p_.radius[walls_.first[r]];
    p_ref_ = p_cavity_;
    busy_rows_.resize(std::max(pairs_.size(), walls_.size()));
    // Counting sort of the pair rows by gap bin; stable, so key order holds within a bin.
    gap_bin_of_row_.resize(pairs_.size());
    std::size_t count[n_gap_bins] = {};
    for (std::size_t r = 0; r < pairs_.size(); ++r)
    {
      const double gap =
        (p_.position_world[pairs_.first[r]] - p_.position_world[pairs_.second[r]]).norm() - pairs_.reach[r];
      const double b     = skin_ > 0.0 ? std::floor(gap / skin_ * n_gap_bins) : 0.0;
      gap_bin_of_row_[r] = static_cast<std::uint8_t>(std::clamp(b, 0.0, n_gap_bins - 1.0));
      ++count[gap_bin_of_row_[r]];
    }
    std::size_t fill[n_gap_bins], sum = 0;
    for (int b = 0; b < n_gap_bins; ++b)
    {
      fill[b] = sum;
      sum += count[b];
      gap_bin_end_[b] = sum;
    }
    rows_by_gap_.resize(pairs_.size());
    for (std::size_t r = 0; r < pairs_.size(); ++r)
      rows_by_gap_[fill[gap_bin_of_row_[r]]++] = static_cast<std::uint32_t>(r);
    view_step_  = ~std::uint64_t{0};
    kick_of_table_ = 0.0; // every permutation is followed by a rebuild: refill the kick tables then
    disp_bound_ = 0.0;
    rotated_    = false;
    ++n_rebuilds_;
  }

  template <class Law>
  void GranularStepper<Law>::refresh_kick_tables(const double kick)
  {
    const std::size_t n = p_.size();
    kick_per_component_.resize(3 * n);
    spin_kick_per_component_.resize(3 * n);
    gravity_kick_per_component_.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a)
      {
        kick_per_component_[3 * i + a]         = kick * p_.inv_mass[i];
        spin_kick_per_component_[3 * i + a]    = kick * p_.inv_inertia[i];
        gravity_kick_per_component_[3 * i + a] = kick * options_.gravity_world[a];
      }
    kick_of_table_ = kick;
  }

  template <class Law>
  void GranularStepper<Law>::reorder(const std::vector<std::uint32_t>& new_to_old)
  {
    p_.permute(new_to_old);
    rebuild();
  }

  template <class Law>
  void GranularStepper<Law>::step(const pdamp::CavityMotion& motion_next)
  {
    const double          h   = 0.5 * dt_;
    const std::uint32_t   n   = p_.size();
    const Eigen::Vector3d dc  = motion_next.position_world - cavity_.motion().position_world;
    cavity_.move_to(motion_next);
    rotated_ = rotated_ || motion_next.rotation_world != Eigen::Matrix3d::Identity();
    // Raw pointers: the compiler need not reload the arrays after every store.
    Eigen::Vector3d* const X  = p_.position_world.data();
    Eigen::Vector3d* const V  = p_.velocity_world.data();
    Eigen::Vector3d* const W  = p_.omega_world.data();
    Eigen::Vector3d* const F  = p_.force_world.data();
    Eigen::Vector3d* const T  = p_.torque_world.data();
    // Velocity-Verlet in one pass per step: the second half kick of the previous step and the first
    // of this one are applied together (V holds the half-step velocity between steps; full-step
    // velocities are formed on demand, see particles()). Then drift and forces reset.
    // The arrays of Vector3d are walked as 3n contiguous doubles with per-component copies of
    // kick/m, kick/I and the gravity kick, so the loop vectorises (dem/step_kernels.h: in a shaken
    // bed it was half the cost of a step).
    const double kick = lagging_ ? dt_ : h;
    if (kick_per_component_.size() != 3 * std::size_t{n} || kick_of_table_ != kick)
      refresh_kick_tables(kick);
    kernels::kick_drift_reset(3 * std::size_t{n}, dt_, kick_per_component_.data(), spin_kick_per_component_.data(),
                              gravity_kick_per_component_.data(), X->data(), V->data(), W->data(), F->data(), T->data());
    // Largest displacement relative to the cavity this step, for the list check below. A sum keeps
    // a NaN that std::max drops, to stop a blow-up.
    double       sum2 = 0.0;
    const double s2   = kernels::max_relative_displacement_squared(n, dt_, V->data(), dc.data(), sum2);
    if (!std::isfinite(sum2))
      throw std::runtime_error("DEM went unstable (non-finite particle motion) at t = " + std::to_string(time_) +
                               " s: reduce time/dt");
    lagging_ = true;
    time_ += dt_;
    ++n_steps_;
    // Lists hold every contact while no particle moved more than skin/2 in the cavity frame
    // (LAMMPS `check yes`). While the cavity only translates, the sum of the largest per-step
    // displacements bounds every particle's; otherwise compare with the positions at the rebuild.
    bool stale = false;
    if (!rotated_)
    {
      disp_bound_ += std::sqrt(s2);
      stale = 2.0 * disp_bound_ > skin_;
    }
    else
    {
      const Eigen::Matrix3d Qt = motion_next.rotation_world.transpose();
      double                d2 = 0.0;
      for (std::uint32_t i = 0; i < n; ++i)
        d2 = std::max(d2, (Qt * (X[i] - motion_next.position_world) - p_ref_[i]).squaredNorm());
      stale = 4.0 * d2 > skin_ * skin_;
    }
    if (stale)
      rebuild();
    wrench_ = pdamp::CavityWrench{};
    pair_forces(true);
    wall_forces(true);
  }

  template <class Law>
  void GranularStepper<Law>::full_step_velocity(std::uint32_t i, Eigen::Vector3d& v,
                                                Eigen::Vector3d& w) const noexcept
  {
    v = p_.velocity_world[i];
    w = p_.omega_world[i];
    if (lagging_)
    {
      const double h = 0.5 * dt_;
      v += (h * p_.inv_mass[i]) * p_.force_world[i] + h * options_.gravity_world;
      w += (h * p_.inv_inertia[i]) * p_.torque_world[i];
    }
  }

  template <class Law>
  const Particles& GranularStepper<Law>::particles() const
  {
    if (!lagging_)
      return p_;
    if (view_step_ != n_steps_ || view_.size() != p_.size())
    {
      view_ = p_;
      for (std::uint32_t i = 0; i < p_.size(); ++i)
        full_step_velocity(i, view_.velocity_world[i], view_.omega_world[i]);
      view_step_ = n_steps_;
    }
    return view_;
  }

  template <class Law>
  double GranularStepper<Law>::collision_time(double speed) const
  {
    if (p_.size() == 0)
      return 0.0;
    std::uint32_t s = 0;
    for (std::uint32_t i = 1; i < p_.size(); ++i)
      if (p_.radius[i] < p_.radius[s])
        s = i;
    const double R = p_.radius[s], m = p_.mass(s);
    return std::min(pair_law_.collision_time(0.5 * R, 0.5 * m, speed),
                    wall_law_.collision_time(R, m, speed));
  }
} // namespace pdamp::dem

#include "dem/granular_forces_impl.h"
