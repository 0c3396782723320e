#pragma once
/**
 * @file granular_stepper_impl.h
 * @brief Definitions of GranularStepper<Law> (include only where instantiated).
 */
#include "dem/granular_stepper.h"
#include "dem/ledger_guard.h"
#include "dem/step_accuracy.h"
#include "core/invalid_parameter.h"
#include "dem/pair_forces.h"
#include "dem/step_kernels.h"
#include "dem/stored_energy.h"
#include "dem/wall_forces.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pdamp::dem
{
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "the step loop walks Vector3d arrays as doubles");

  namespace detail
  {
    /** @brief Neighbour skin: skin_fraction times the largest diameter [m]. */
    inline double skin_of(const StepperOptions& options, const Particles& p)
    {
      const double r_max = p.size() > 0 ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
      return options.skin_fraction * 2.0 * r_max;
    }
  } // namespace detail

  template <class Law>
  const StepperSetup& GranularStepper<Law>::validated(const StepperSetup& setup)
  {
    if (!(setup.dt > 0.0))
      pdamp::reject_parameter("time/dt", setup.dt, "must be positive");
    if (!(setup.options.skin_fraction >= 0.0))
      pdamp::reject_parameter("skin fraction", setup.options.skin_fraction, "must not be negative");
    return setup;
  }

  template <class Law>
  GranularStepper<Law>::GranularStepper(Particles particles, const StepperSetup& setup)
    : dt_(validated(setup).dt),
      gravity_(setup.options.gravity_world),
      pair_law_(setup.material, ContactKind::particle_particle, setup.dt),
      wall_law_(setup.material, ContactKind::particle_wall, setup.dt),
      p_(std::move(particles)),
      cavity_(setup.inside_size, setup.motion),
      lists_(detail::skin_of(setup.options, p_), setup.options.reorder_on_rebuild),
      velocities_(setup.dt, setup.options.gravity_world)
  {
    // The approach speed that leaves a contact of the smallest sphere fewer than
    // warn_steps_per_contact steps: the elastic Hertz time goes as v^(-1/5).
    if (p_.size() > 0)
    {
      const std::uint32_t s = smallest_sphere();
      const double R = p_.radius[s], m = p_.mass(s), n = warn_steps_per_contact * dt_;
      guard_.fast_pair = std::pow(pair_law_.collision_time(0.5 * R, 0.5 * m, 1.0) / n, 5.0);
      guard_.fast_wall = std::pow(wall_law_.collision_time(R, m, 1.0) / n, 5.0);
    }
    rebuild();
    std::fill(p_.force_world.begin(), p_.force_world.end(), Eigen::Vector3d::Zero());
    std::fill(p_.torque_world.begin(), p_.torque_world.end(), Eigen::Vector3d::Zero());
    contact_forces(nullptr);
    initial_mechanical_ = ledger().mechanical();
    initial_end_term_   = verlet_end_term();
    checked_            = dissipation_mark(ledger(), time_);
  }

  template <class Law>
  void GranularStepper<Law>::checkpoint(StateArchive& a)
  {
    // The laws, gravity and kick tables follow from the case; the chunk is scratch.
    a.expect_equal(dt_, "DEM step time/dt");
    a.expect_equal(p_.size(), "number of spheres");
    a(p_, cavity_, lists_, velocities_, wrench_, work_, guard_, time_, initial_mechanical_, initial_end_term_,
      n_steps_, checked_);
    kicks_.invalidate();
  }

  template <class Law>
  void GranularStepper<Law>::rebuild()
  {
    lists_.rebuild(p_, cavity_, time_);
    // A rebuild may permute the particles: the per-particle tables and caches follow at their
    // next use.
    kicks_.invalidate();
    velocities_.on_rebuild();
  }

  // Pairs first, then walls: forces accumulate in a fixed order (docs/code-structure.md section 4).
  template <class Law>
  inline void GranularStepper<Law>::contact_forces(ContactWork* work)
  {
    pair_forces(pair_law_, lists_.pair_scan_order(), lists_.n_pair_rows_to_scan(), lists_.pairs(), p_, dt_, work,
                chunk_, guard_);
    wall_forces(wall_law_, cavity_, lists_.rotated(), lists_.busy_rows(), lists_.walls(), p_, dt_, wrench_, work,
                chunk_, guard_);
    if (guard_.too_deep)
      throw std::runtime_error("a contact's overlap passed " +
                               std::to_string(static_cast<int>(ContactGuard::overlap_fraction * 100.0 + 0.5)) +
                               " % of its effective radius at t = " + std::to_string(time_) +
                               " s: the run went unstable (reduce time/dt)");
  }

  template <class Law>
  void GranularStepper<Law>::step(const pdamp::CavityMotion& motion_next)
  {
    const std::uint32_t   n  = p_.size();
    const Eigen::Vector3d dc = motion_next.position_world - cavity_.motion().position_world;
    cavity_.move_to(motion_next);
    lists_.cavity_moved(motion_next);
    // Velocity Verlet in one pass per step: the second half kick of the previous step and the
    // first of this one are applied together (velocities stay at the half step between steps;
    // full-step values are formed on demand, full_step_velocities.h). Then drift and forces reset.
    // The arrays of Vector3d are walked as 3n contiguous doubles with per-component kick factors,
    // so the loop vectorises (dem/step_kernels.h: in a shaken bed it was half the cost of a step).
    const double kick = velocities_.lagging() ? dt_ : 0.5 * dt_;
    if (!kicks_.hold(n, kick))
      kicks_.refresh(p_, gravity_, kick);
    // (An empty fill has no first element to take data() of: data()->data() on its nullptr is UB.)
    const auto flat = [](std::vector<Eigen::Vector3d>& v) { return v.empty() ? nullptr : v.front().data(); };
    kernels::kick_drift_reset(3 * std::size_t{n}, dt_, kicks_.per_mass(), kicks_.per_inertia(), kicks_.gravity(),
                              flat(p_.position_world), flat(p_.velocity_world), flat(p_.omega_world),
                              flat(p_.force_world), flat(p_.torque_world));
    // Largest displacement relative to the cavity this step, for the list check. A sum keeps a
    // NaN that std::max drops, to stop a blow-up.
    double       sum2 = 0.0;
    const double s2   = kernels::max_relative_displacement_squared(n, dt_, flat(p_.velocity_world),
                                                                   dc.data(), sum2);
    if (!std::isfinite(sum2))
      throw std::runtime_error("DEM went unstable (non-finite particle motion) at t = " + std::to_string(time_) +
                               " s: reduce time/dt");
    velocities_.on_step();
    time_ += dt_;
    ++n_steps_;
    if (lists_.must_rebuild(motion_next, s2, p_))
      rebuild();
    wrench_ = pdamp::CavityWrench{};
    contact_forces(&work_);
  }

  template <class Law>
  void GranularStepper<Law>::carry_with_cavity(const pdamp::CavityMotion& to)
  {
    const double              before = ledger().mechanical();
    const pdamp::CavityMotion from   = cavity_.motion();
    const Eigen::Matrix3d     turn   = to.rotation_world * from.rotation_world.transpose();
    // The stored (half-step) velocities and the full-step ones differ by the step's kick only,
    // which is relative to the cavity and carried with the rest.
    for (std::uint32_t i = 0; i < p_.size(); ++i)
    {
      const Eigen::Vector3d r_from = p_.position_world[i] - from.position_world;
      const Eigen::Vector3d v_rel  = p_.velocity_world[i] - from.velocity_world -
                                    from.angular_velocity_world.cross(r_from);
      const Eigen::Vector3d r_to   = turn * r_from;
      p_.position_world[i]          = to.position_world + r_to;
      p_.velocity_world[i]          = to.velocity_world + to.angular_velocity_world.cross(r_to) + turn * v_rel;
      p_.omega_world[i] = to.angular_velocity_world + turn * (p_.omega_world[i] - from.angular_velocity_world);
      p_.force_world[i]  = turn * p_.force_world[i];
      p_.torque_world[i] = turn * p_.torque_world[i];
    }
    wrench_.force_world  = turn * wrench_.force_world;
    wrench_.moment_world = turn * wrench_.moment_world;
    cavity_.place_at(to);
    lists_.cavity_moved(to);
    rebuild(); // also marks the full-step velocity caches stale
    initial_mechanical_ += ledger().mechanical() - before;
  }

  template <class Law>
  void GranularStepper<Law>::throw_fill(const Eigen::Vector3d& velocity_world)
  {
    const double before = ledger().mechanical();
    for (std::uint32_t i = 0; i < p_.size(); ++i)
      p_.velocity_world[i] += velocity_world;
    rebuild(); // also marks the full-step velocity caches stale
    initial_mechanical_ += ledger().mechanical() - before;
  }

  template <class Law>
  EnergyLedger GranularStepper<Law>::ledger() const
  {
    EnergyLedger L;
    for (std::uint32_t i = 0; i < p_.size(); ++i)
    {
      const double          m = p_.mass(i);
      const Eigen::Vector3d v = velocities_.velocity(p_, i), w = velocities_.omega(p_, i);
      L.kinetic_translational += 0.5 * m * v.squaredNorm();
      L.kinetic_rotational += 0.5 / p_.inv_inertia[i] * w.squaredNorm();
      L.gravitational -= m * gravity_.dot(p_.position_world[i]);
    }
    const StoredEnergy u = stored_energy(pair_law_, wall_law_, lists_.pairs(), lists_.walls(), p_, cavity_);
    L.stored_normal          = u.normal;
    L.stored_tangential      = u.tangential_pp + u.tangential_pw;
    L.work_walls             = work_.walls_input;
    L.dissipated_normal      = work_.normal_pp + work_.normal_pw - u.normal;
    L.dissipated_friction_pp = work_.tangential_pp - u.tangential_pp;
    L.dissipated_friction_pw = work_.tangential_pw - u.tangential_pw;
    L.initial_mechanical     = initial_mechanical_;
    L.verlet_end_terms       = verlet_end_term() + initial_end_term_;
    return L;
  }

  template <class Law>
  void GranularStepper<Law>::check_ledger(const double time_s)
  {
    const EnergyLedger now = ledger();
    pdamp::dem::check_ledger(now, time_s);
    check_dissipation(now, checked_, time_s);
    checked_ = dissipation_mark(now, time_s);
  }

  template <class Law>
  double GranularStepper<Law>::verlet_end_term() const
  {
    double sum = 0.0;
    for (std::uint32_t i = 0; i < p_.size(); ++i)
    {
      const Eigen::Vector3d F = p_.force_world[i] + p_.mass(i) * gravity_;
      sum += F.squaredNorm() * p_.inv_mass[i] + p_.torque_world[i].squaredNorm() * p_.inv_inertia[i];
    }
    return 0.125 * dt_ * dt_ * sum;
  }

  template <class Law>
  std::uint32_t GranularStepper<Law>::smallest_sphere() const
  {
    std::uint32_t s = 0;
    for (std::uint32_t i = 1; i < p_.size(); ++i)
      if (p_.radius[i] < p_.radius[s])
        s = i;
    return s;
  }

  template <class Law>
  double GranularStepper<Law>::collision_time(double speed) const
  {
    if (p_.size() == 0)
      return 0.0;
    const std::uint32_t s = smallest_sphere();
    const double R = p_.radius[s], m = p_.mass(s);
    return std::min(pair_law_.collision_time(0.5 * R, 0.5 * m, speed), wall_law_.collision_time(R, m, speed));
  }
} // namespace pdamp::dem
