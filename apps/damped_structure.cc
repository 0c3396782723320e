#include "apps/damped_structure.h"

#include "apps/fill.h"
#include "apps/run_context.h"
#include "apps/structure_builder.h"
#include "dem/contact_law_registry.h"
#include "fem/drive_calibration.h"

#include <iostream>

namespace pdamp
{
  DampedStructure::DampedStructure(const CaseParameters& p)
    : p_(p)
  {
    try
    {
      // The drive levels are calibrated on the empty-cavity beam (docs/design.md section 1).
      force_ = fem::level_tip_force(p.drive.level, p.drive.force, fem::calibrated_tip_force(p.beam, p.cavity));
      fem::StructureInputs c = structure_inputs(p);
      if (p.particles.rigid)
        c.added_mass = fill_mass(p);
      structure_ = make_case_structure(p, c);
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
    if (p.particles.count == 0 || p.particles.rigid)
      return;

    // The fill, placed in the cavity at the structure's rest position.
    dem::Particles        particles = initial_fill(p);
    const CavityMotion    rest      = structure_->attachment_motion();
    for (auto& x : particles.position_world)
      x = rest.rotation_world * x + rest.position_world;
    dem::StepperSetup setup;
    setup.material    = p.material;
    setup.inside_size = inside_size(p);
    setup.dt          = p.time.dt;
    setup.motion      = rest;
    dem_              = dem::make_stepper(std::move(particles), setup);
  }

  coupling::PointResult DampedStructure::run(const double frequency, const bool fresh,
                                             const std::function<void(double)>&                      progress,
                                             const std::function<void(double, const fem::Structure&)>& on_step)
  {
    coupling::PointSetup setup;
    setup.drive               = fem::HarmonicDrive{force_, frequency};
    setup.dt                  = p_.time.dt;
    setup.substeps            = p_.time.substeps;
    setup.start               = fresh || !used_ ? p_.time.start : coupling::PointStart::continued;
    setup.steady.batch_cycles = p_.steady.batch_cycles;
    setup.steady.tolerance    = p_.steady.tolerance;
    setup.steady.min_time     = p_.time.min;
    setup.steady.max_time     = p_.time.max;
    setup.on_progress         = progress;
    setup.on_step             = on_step;
    try
    {
      if (dem_ != nullptr && settled_ == nullptr)
      {
        // Once per case, with the structure at rest (its weight and the fill's are left out
        // while settling, docs/design.md section 1).
        coupling::FillSettling rules;
        rules.min_time         = p_.time.settle;
        rules.max_time         = p_.time.settle_max;
        rules.kinetic_fraction = p_.time.settle_kinetic;
        settling_              = coupling::settle_fill(*structure_, *dem_, rules);
        if (!settling_.at_rest)
          std::cerr << "pdamp: warning: the fill is not at rest after time/settle_max = " << p_.time.settle_max
                    << " s: kinetic energy " << settling_.kinetic_energy_j << " J, above "
                    << settling_.kinetic_limit_j << " J (time/settle_kinetic x m g d)\n";
        settled_ = dem_->clone();
      }
      else if (setup.start != coupling::PointStart::continued && used_ && settled_ != nullptr)
        dem_ = settled_->clone(); // the structure needs no rebuild: a fresh start resets its whole state

      used_                   = true;
      coupling::PointResult r = coupling::run_frequency_point(*structure_, dem_.get(), setup);
      r.settle_time_s           = settling_.time_s;
      r.settle_kinetic_energy_j = settling_.kinetic_energy_j;
      return r;
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
    catch (const std::runtime_error& e)
    {
      throw RunFailure(e.what());
    }
  }
} // namespace pdamp
