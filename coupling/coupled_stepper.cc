#include "coupling/coupled_stepper.h"

#include "core/invalid_parameter.h"

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>

namespace pdamp::coupling
{
  namespace
  {
    Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R)
    {
      if (R == Eigen::Matrix3d::Identity()) // the lumped model's cavity never turns
        return Eigen::Vector3d::Zero();
      const Eigen::AngleAxisd a(R);
      return a.angle() * a.axis();
    }

    Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& r)
    {
      const double angle = r.norm();
      return angle > 0.0 ? Eigen::AngleAxisd(angle, r / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
    }

    /// Cavity state at fraction s of a step of length h: cubic Hermite in position (exact at both
    /// ends, C1), rotation vector and angular velocity linear (the rotations are small).
    CavityMotion interpolate(const CavityMotion& a, const CavityMotion& b, const double s, const double h)
    {
      if (s >= 1.0)
        return b;
      const double s2 = s * s, s3 = s2 * s;
      CavityMotion m;
      m.position_world = (2 * s3 - 3 * s2 + 1) * a.position_world + (s3 - 2 * s2 + s) * h * a.velocity_world +
                         (-2 * s3 + 3 * s2) * b.position_world + (s3 - s2) * h * b.velocity_world;
      m.velocity_world = ((6 * s2 - 6 * s) * a.position_world + (-6 * s2 + 6 * s) * b.position_world) / h +
                         (3 * s2 - 4 * s + 1) * a.velocity_world + (3 * s2 - 2 * s) * b.velocity_world;
      m.rotation_world =
        rotation_matrix((1 - s) * rotation_vector(a.rotation_world) + s * rotation_vector(b.rotation_world));
      m.angular_velocity_world = (1 - s) * a.angular_velocity_world + s * b.angular_velocity_world;
      return m;
    }
  } // namespace

  void require_stable_structure_step(const double dt, const unsigned int substeps, const double stable_step)
  {
    if (!(dt * substeps > stable_step))
      return;
    std::ostringstream why;
    why << "the structure step " << dt * substeps << " s exceeds the structure's stable step " << stable_step << " s";
    reject_parameter(substeps == 1 ? "time/dt" : "time/substeps", substeps == 1 ? dt : double(substeps),
                     why.str().c_str());
  }

  CoupledStepper::CoupledStepper(fem::Structure& structure, dem::DemStepper* particles, const double dt,
                                 const unsigned int substeps, const double accuracy_step, const bool follow_rotation)
    : structure_(structure)
    , dem_(particles)
    , dt_(dt)
    , n_sub_(substeps)
    , follow_rotation_(follow_rotation)
    , t0_(structure.time())
  {
    if (!(dt > 0.0))
      reject_parameter("time/dt", dt, "must be positive");
    const double stable = structure.stable_step();
    if (n_sub_ == 0)
    {
      if (dem_ != nullptr)
        // With particles one DEM step per structure step. Longer structure steps lag each
        // contact impulse by up to Dt/2 (the mean wrench over [t, t + Dt] acts at t + Dt), which
        // puts an O(Dt / contact time) error into the energy exchange. Measured (lumped, 400mV,
        // 37.5 Hz, 1 s): 1 x 6.35 mm, mismatch / dissipated = 1e-8, 1.8e-2, 4.6e-2 for 1, 4, 8
        // sub-steps; 64 x 1.59 mm: 1e-8, 2.8e-4 (2), 2.0e-3 (8), 1.2e-2 (41). The structure step
        // is a small part of the cost of a step with particles, so exactness wins by default.
        n_sub_ = 1;
      else
        // omega_max Dt <= 0.3 with omega_max = 2 / stable (20 steps per period of the fastest
        // mode), and no longer than the caller's accuracy step (the drive period's resolution).
        n_sub_ = static_cast<unsigned int>(
          std::fmin(1e6, std::fmax(1.0, std::floor(std::fmin(0.15 * stable, accuracy_step) / dt))));
    }
    require_stable_structure_step(dt, n_sub_, stable);
    structure_start_ = structure.energies();
    if (dem_ != nullptr)
      dem_start_ = dem_->ledger();
  }

  void CoupledStepper::step()
  {
    const double h = structure_step();
    if (dem_ == nullptr)
    {
      structure_.step(h);
      return;
    }
    if (n_sub_ == 1)
    {
      one_dem_step(h);
      return;
    }
    const CavityMotion before = walls(structure_.attachment_motion());
    structure_.drift(h);
    const CavityMotion after = walls(structure_.attachment_motion());
    CavityWrench       mean;
    // The walls move with each DEM step's mean velocity (c_{k+1} - c_k) / dt, the half-step
    // velocity the particles have in that step's contacts (velocity Verlet) and the one the
    // ledger's wall work uses; the structure's predicted full-step velocity would put dt/2 a of
    // spurious relative velocity into every wall contact.
    const double    dt_dem     = h / n_sub_;
    Eigen::Vector3d c_previous = before.position_world, r_previous = rotation_vector(before.rotation_world);
    for (unsigned int k = 1; k <= n_sub_; ++k)
    {
      CavityMotion m = k == n_sub_ ? after : interpolate(before, after, static_cast<double>(k) / n_sub_, h);
      const Eigen::Vector3d r  = rotation_vector(m.rotation_world);
      m.velocity_world         = (m.position_world - c_previous) / dt_dem;
      m.angular_velocity_world = (r - r_previous) / dt_dem;
      c_previous               = m.position_world;
      r_previous               = r;
      dem_->step(m);
      mean.force_world += dem_->wrench().force_world;
      mean.moment_world += dem_->wrench().moment_world;
    }
    mean.force_world /= n_sub_;
    mean.moment_world = follow_rotation_ ? Eigen::Vector3d(mean.moment_world / n_sub_) : Eigen::Vector3d::Zero();
    dem_steps_ += n_sub_;
    impulse_ += h * mean.force_world;
    structure_.apply_wrench(mean);
    structure_.kick();
  }

  void CoupledStepper::one_dem_step(const double h)
  {
    // The step() loop for one sub-step, which needs the poses only: the walls' velocities are
    // formed from them as there, and the step starts at the pose the last one drifted to (the
    // kick does not move the structure) unless the structure moved since.
    if (structure_.time() != pose_time_)
    {
      const CavityMotion start = walls(structure_.attachment_pose());
      pose_position_           = start.position_world;
      pose_rotation_           = rotation_vector(start.rotation_world);
    }
    structure_.drift(h);
    CavityMotion          m = walls(structure_.attachment_pose());
    const Eigen::Vector3d r = rotation_vector(m.rotation_world);
    m.velocity_world         = (m.position_world - pose_position_) / h;
    m.angular_velocity_world = (r - pose_rotation_) / h;
    dem_->step(m);
    CavityWrench w = dem_->wrench();
    if (!follow_rotation_)
      w.moment_world = Eigen::Vector3d::Zero();
    ++dem_steps_;
    impulse_ += h * w.force_world;
    structure_.apply_wrench(w);
    structure_.kick();
    pose_position_ = m.position_world;
    pose_rotation_ = r;
    pose_time_     = structure_.time();
  }

  CoupledEnergies CoupledStepper::energies() const
  {
    const fem::StructureEnergies s = structure_.energies();
    CoupledEnergies              e;
    e.drive_work         = s.drive_work - structure_start_.drive_work;
    e.structure_stored   = (s.kinetic + s.strain) - (structure_start_.kinetic + structure_start_.strain);
    e.structural_damping = s.dissipated - structure_start_.dissipated;
    const double wrench_work = s.wrench_work - structure_start_.wrench_work;
    if (dem_ != nullptr)
    {
      const dem::EnergyLedger d = dem_->ledger();
      e.particles_stored        = d.mechanical() - dem_start_.mechanical();
      e.dissipated_normal       = d.dissipated_normal - dem_start_.dissipated_normal;
      e.dissipated_friction_pp  = d.dissipated_friction_pp - dem_start_.dissipated_friction_pp;
      e.dissipated_friction_pw  = d.dissipated_friction_pw - dem_start_.dissipated_friction_pw;
      e.coupling_mismatch       = wrench_work + (d.work_walls - dem_start_.work_walls);
    }
    else
      e.coupling_mismatch = wrench_work;
    return e;
  }
} // namespace pdamp::coupling
