#pragma once
/**
 * @file coupled_stepper.h
 * @brief One explicit step of the structure with the damper at its tip (docs/design.md section 4).
 *
 * Order within a step of the structure (velocity Verlet for both sides, one force evaluation):
 *   1. the structure drifts to t + Dt (fem::Structure::drift); its cavity motion there is known;
 *   2. the DEM takes n = Dt/dt sub-steps with the walls on a cubic Hermite path between the cavity
 *      states at t and t + Dt (exact end points; n = 1 when the structure's stable step does not
 *      allow more), and the particles' wrench is averaged over the sub-steps;
 *   3. the structure takes that wrench as its load at t + Dt and finishes the step (kick).
 * So the coupling force is never a step late, and momentum goes back equal and opposite.
 */
#include "dem/stepper.h"
#include "fem/structure.h"

#include <cstdint>
#include <limits>

namespace pdamp::coupling
{
  /** @brief Energy account of the coupled system since the drive started [J]. */
  struct CoupledEnergies
  {
    double drive_work             = 0.0; ///< work of the harmonic drive (input)
    double structure_stored       = 0.0; ///< structure kinetic + strain energy, change since start
    double particles_stored       = 0.0; ///< particles' kinetic + gravitational + contact energy, change
    double structural_damping     = 0.0; ///< dissipated by the structure's damping (d)
    double dissipated_normal      = 0.0; ///< by viscoelastic / damped normal contact (a)
    double dissipated_friction_pp = 0.0; ///< by particle-particle friction (b)
    double dissipated_friction_pw = 0.0; ///< by particle-wall friction (c)
    /** @brief Work of the particles on the cavity plus work of the walls on the particles: zero
     * in the continuum; what is left is the multi-rate path's quadrature error. */
    double coupling_mismatch = 0.0;

    double dissipated() const
    {
      return structural_damping + dissipated_normal + dissipated_friction_pp + dissipated_friction_pw;
    }
    /** @brief Input - stored - dissipated; closes to the integrators' O(dt^2) error. */
    double residual() const { return drive_work - structure_stored - particles_stored - dissipated(); }
  };

  /**
   * @brief Refuse a structure step dt x substeps beyond the structure's stable step (the one
   * check, made by CoupledStepper and, before a fill settles, by the case's assembly).
   * @throws std::invalid_argument naming time/dt (one step per structure step) or time/substeps
   */
  void require_stable_structure_step(double dt, unsigned int substeps, double stable_step);

  /** @brief Steps a structure and, when there are particles, the DEM inside its cavity. */
  /** @brief The cavity's motion with its rotation left out (`cavity/rotation = none`). */
  inline CavityMotion translation_only(CavityMotion m)
  {
    m.rotation_world         = Eigen::Matrix3d::Identity();
    m.angular_velocity_world = Eigen::Vector3d::Zero();
    return m;
  }

  class CoupledStepper
  {
  public:
    /**
     * @param[in,out] structure the structure model (its drive is set by the caller)
     * @param[in,out] particles the DEM in the cavity, or nullptr for the structure alone
     * @param[in] dt        DEM step [s]
     * @param[in] substeps  DEM steps per structure step; 0: automatic, 1 with particles (exact
     *                      energy exchange, see the .cc), and without them the most that keeps
     *                      omega_max Dt <= 0.3 (20 structure steps per period of its highest mode)
     *                      and Dt <= accuracy_step
     * @param[in] accuracy_step longest structure step the answer's accuracy allows [s]
     * @param[in] follow_rotation false (`cavity/rotation = none`): the walls translate with the
     *            attachment but do not turn, and the fill's moment is not applied to the
     *            structure, so that the exchange of work stays exact (translation_only())
     * @throws std::invalid_argument naming time/dt or time/substeps when the structure step
     *         would exceed its stable step
     */
    CoupledStepper(fem::Structure& structure, dem::DemStepper* particles, double dt, unsigned int substeps,
                   double accuracy_step = std::numeric_limits<double>::infinity(), bool follow_rotation = true);

    /** @brief One structure step (substeps() DEM steps). */
    void step();

    /** @brief Structure step Dt = substeps() dt [s]. */
    double structure_step() const { return dt_ * n_sub_; }
    /** @brief DEM steps per structure step [-]. */
    unsigned int substeps() const { return n_sub_; }
    /** @brief Time since the stepper was built [s]. */
    double time() const { return structure_.time() - t0_; }
    /** @brief DEM steps taken [-]. */
    std::uint64_t dem_steps() const { return dem_steps_; }
    /** @brief Impulse of the particles' force on the cavity since the stepper was built [N s]. */
    const Eigen::Vector3d& impulse() const { return impulse_; }
    /** @brief Energies since the stepper was built (O(contacts) for the DEM part). */
    CoupledEnergies energies() const;

    /** @brief Save or restore its own state; the structure's and the DEM's are their owners'
     * to save (core/state_archive.h). */
    void checkpoint(StateArchive& a)
    {
      a.expect_equal(dt_, "DEM step time/dt");
      a.expect_equal(n_sub_, "time/substeps");
      a(t0_, dem_steps_, impulse_, structure_start_, dem_start_, pose_position_, pose_rotation_, pose_time_);
    }

  private:
    /// step() with one DEM step per structure step.
    void one_dem_step(double h);

    fem::Structure&   structure_;
    dem::DemStepper*  dem_;
    double            dt_;
    unsigned int      n_sub_;
    bool              follow_rotation_ = true;

    /// The walls' motion from the attachment's: as it is, or without its rotation.
    CavityMotion walls(const CavityMotion& attachment) const
    {
      return follow_rotation_ ? attachment : translation_only(attachment);
    }
    double            t0_;
    std::uint64_t     dem_steps_ = 0;
    Eigen::Vector3d   impulse_   = Eigen::Vector3d::Zero();
    fem::StructureEnergies structure_start_;
    dem::EnergyLedger      dem_start_;
    // The cavity's position and rotation vector after the last step's drift and the
    // structure's time then (one_dem_step()).
    Eigen::Vector3d pose_position_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d pose_rotation_ = Eigen::Vector3d::Zero();
    double          pose_time_     = std::numeric_limits<double>::quiet_NaN();
  };
} // namespace pdamp::coupling
