#include "coupling/damped_structure.h"

#include "core/constants.h"
#include "core/errors.h"
#include "coupling/case_fill.h"
#include "coupling/start_reach.h"
#include "dem/contact_law_registry.h"
#include "fem/cavity_envelope.h"
#include "fem/drive_calibration.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

namespace pdamp::coupling
{
  namespace
  {
    /**
     * @brief The first mode's decay time and its frequency with loaded_mass at the cavity (the
     * fill riding along) and with empty_mass (a simulated fill: none; a rigid one: all of it,
     * as it cannot move), from the lumped model of the case's beam (the first
     * mode of every beam model to within 1 %, docs/compare), which the point's stopping rule
     * needs only roughly.
     */
    coupling::TransientScales free_response(const CaseParameters& p, const double loaded_mass, const double empty_mass)
    {
      fem::StructureInputs c = structure_inputs(p);
      c.structure.model      = fem::StructureModel::lumped;
      c.added_mass           = empty_mass;
      const fem::ModalData empty = fem::describe_modes(c).modes;
      c.added_mass           = loaded_mass;
      const fem::ModalData loaded = fem::describe_modes(c).modes;
      const double zeta = std::min(empty.damping_ratio[0], loaded.damping_ratio[0]);
      coupling::TransientScales s;
      s.f_low      = loaded.frequencies_hz()[0];
      s.f_high     = empty.frequencies_hz()[0];
      s.decay_time = 1.0 / (zeta * two_pi * s.f_low);
      return s;
    }
  } // namespace

  DampedStructure::DampedStructure(const CaseParameters& p, const std::vector<double>& frequencies,
                                   CaseStructureFactory make_structure, ReferenceModesFactory reference)
    : p_(p)
    , make_structure_(std::move(make_structure))
  {
    // The reference modes do not depend on the frequency: one answer serves every point.
    reference_ = [reference = std::move(reference), known = std::make_shared<std::optional<ReferenceModes>>()](
                   const fem::StructureInputs& c) {
      if (!*known)
        *known = reference_modes_of(c, reference);
      return **known;
    };
    const bool     filled    = p.particles.count > 0;
    const bool     simulated = filled && p.particles.model != dem::FillModel::rigid;
    rigid_points_            = filled && p.particles.model != dem::FillModel::dem;
    dem::Particles particles = simulated ? initial_fill(p) : dem::Particles{};
    try
    {
      // The drive levels are calibrated on the empty-cavity beam (docs/design.md section 1).
      force_  = fem::level_tip_force(p.drive.level, p.drive.force, fem::calibrated_tip_force(p.beam, p.cavity));
      inputs_ = structure_inputs(p); // empty: a rigid fill is carried by built()
      fill_   = fill_load(p);
      if (simulated) // the fill as it will run (a start file's spheres may differ from the nominal)
        fill_.mass = particles.total_mass();
      // structure/modes = auto: each frequency's own K (a point's K does not depend on the run's
      // other frequencies), one structure per K. The points of a continued sweep share one state,
      // so one structure with the largest K of them all.
      shared_modes_ = coupling::is_continuation(p.sweep.mode) && frequencies.size() > 1;
      if (shared_modes_)
      {
        fem::StructureInputs c = inputs_;
        shared_                = resolve_modes(c, frequencies, fill_, reference_).modes;
      }
      for (const double f : frequencies)
        (void)select(f, !simulated && filled);
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
    step_       = step_without_contacts(p);
    rigid_step_ = step_;
    try
    {
      transient_ = free_response(p, filled ? fill_.mass : 0.0, simulated ? 0.0 : fill_.mass);
      if (rigid_points_)
        rigid_transient_ = free_response(p, fill_.mass, fill_.mass);
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
    if (!simulated)
      return;

    // The fill, placed in the cavity at the structure's rest position (the same for every K).
    const dem::ImpactSpeeds impacts = fastest_impacts(p, particles, cavity_motions(frequencies));
    const CavityMotion      rest    = structure_->attachment_motion();
    rest_                           = rest;
    for (auto& x : particles.position_world)
      x = rest.rotation_world * x + rest.position_world;
    dem::StepperSetup setup;
    setup.material    = p.material;
    setup.inside_size = inside_size(p);
    setup.dt          = p.time.dt;
    setup.options.skin_fraction = p.particles.skin;
    setup.motion      = rest;

    // The fastest impact (dem/impact_bound.h, from the cavity motions above). One structure step
    // per DEM step with particles unless time/substeps says otherwise; the structure's stable
    // step bounds the automatic step and refuses a fixed one here, before the fill settles.
    const unsigned int n_sub  = p.time.substeps == 0 ? 1u : p.time.substeps;
    double             stable = std::numeric_limits<double>::infinity(); // the most modes' step binds
    for (const Built& b : structures_)
      stable = std::min(stable, b.structure->stable_step());
    // 0.9: the automatic step keeps a margin below the central difference's limit 2 / omega_max,
    // where its highest mode would neither grow nor decay.
    // The chosen step is a value of its own (step_), recorded in the results; the user's
    // parameters stay as they were given.
    step_ = choose_step(p, particles, setup, impacts, cavity_speed_, 0.9 * stable / n_sub,
                        ReportedAnswer::tip_amplitude);
    try
    {
      require_stable_structure_step(step_.dt, n_sub, stable);
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
    // The fill's stepper, once, with the step it runs at.
    setup.dt = step_.dt;
    dem_     = dem::make_stepper(std::move(particles), setup);
  }

  fem::Structure& DampedStructure::built(const double frequency, const bool carries)
  {
    auto at = std::find_if(modes_.begin(), modes_.end(), [&](const auto& m) { return m.first == frequency; });
    if (at == modes_.end())
    {
      // The rigid fill is carried as the simulated one loads the structure, so one rule and one
      // K for both (fill_ is the fill's load either way).
      fem::StructureInputs c = inputs_;
      fem::ModeChoice      m = resolve_modes(c, {frequency}, fill_, reference_);
      if (shared_modes_ && std::isfinite(m.truncation_error)) // chosen by auto (a fixed K: NaN)
        m = {shared_, fem::truncation_error(reference_(inputs_).modes, shared_, frequency, fill_)};
      modes_.emplace_back(frequency, m);
      at = std::prev(modes_.end());
    }
    return built_with(at->second.modes, carries);
  }

  fem::Structure& DampedStructure::built_with(const unsigned int modes, const bool carries)
  {
    auto found = std::find_if(structures_.begin(), structures_.end(),
                              [&](const Built& b) { return b.modes == modes && b.carries == carries; });
    if (found == structures_.end())
    {
      fem::StructureInputs c = inputs_;
      c.structure.modes      = modes;
      c.structure.modes_auto = false;
      c.added_mass           = carries ? fill_.mass : 0.0;
      structures_.push_back({modes, carries, make_structure_(c)});
      found = std::prev(structures_.end());
    }
    return *found->structure;
  }

  fem::Structure& DampedStructure::select(const double frequency, const bool carries)
  {
    structure_ = &built(frequency, carries);
    return *structure_;
  }

  std::complex<double> DampedStructure::rigid_acceleration(const double frequency)
  {
    try
    {
      const std::complex<double> z = built(frequency, true).attachment_receptance(frequency).drive(2);
      return -z * force_ * std::pow(two_pi * frequency, 2) / gravity;
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
  }

  double DampedStructure::rigid_gamma(const double frequency) { return std::abs(rigid_acceleration(frequency)); }

  double DampedStructure::start_reach(const double frequency, const std::complex<double> a,
                                      const coupling::PointStart start)
  {
    // The free response rings at the loaded structure's first natural frequency (the lumped
    // estimate) or, where the drive is near another mode, near the drive frequency itself: the
    // larger of the two reaches (coupling/start_reach.h).
    const double f_n   = rigid_transient_.f_low;
    const auto   reach = [&](const std::complex<double> a_from, const double f_from) {
      return std::max(coupling::drive_step_reach(a_from, f_from, a, frequency, f_n),
                      coupling::drive_step_reach(a_from, f_from, a, frequency, frequency));
    };
    const coupling::PointStart effective = effective_start(start);
    if (effective == coupling::PointStart::rest)
      return reach(0.0, frequency);
    // A simulated fill hands over its last frequency's state: the steady state there when it
    // rode along and its point stopped converged (a bouncing one keeps the point simulated,
    // fill_model_at); what an unconverged point leaves is judged as a start from rest. A rigid
    // point hands over the steady state at this frequency (point_setup): the steady start.
    if (effective == coupling::PointStart::continued && last_fill_ == coupling::PointFill::dem)
      return last_converged_ ? reach(rigid_acceleration(last_frequency_), last_frequency_) : reach(0.0, frequency);
    return std::abs(a);
  }

  std::vector<dem::CavityShaking> DampedStructure::cavity_motions(const std::vector<double>& frequencies)
  {
    // The walls' fastest motion at each frequency over the structures the fill can make, from the
    // empty cavity to all of it riding along (fem/cavity_envelope.h): no particle damping, an
    // upper bound. The farthest wall point is a corner, half the inside diagonal from the centre.
    const double                    lever = 0.5 * inside_size(p_).norm();
    // A rigid fill's rotary inertia per mass, that of the factory's tip body (fem/tip_body.h).
    const double j = rigid_fill_inertia_per_mass(p_);
    std::vector<dem::CavityShaking> motions;
    try
    {
      for (const double f : frequencies)
      {
        const fem::CavityEnvelope e =
          fem::cavity_motion_envelope(select(f).attachment_receptance(f), f, force_, fill_.mass, lever, j);
        motions.push_back({e.speed, e.amplitude, two_pi * f});
        cavity_speed_ = std::max(cavity_speed_, e.speed);
      }
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
    return motions;
  }

  fem::ModeChoice DampedStructure::mode_choice() const
  {
    fem::ModeChoice most{0, 0.0};
    for (const auto& [f, m] : modes_)
    {
      most.modes = std::max(most.modes, m.modes);
      // A fixed K has no prediction (NaN), and so has the run.
      most.truncation_error = std::isnan(m.truncation_error) ? m.truncation_error
                                                             : std::max(most.truncation_error, m.truncation_error);
    }
    return most;
  }

  std::vector<unsigned int> DampedStructure::modes_by_frequency() const
  {
    std::vector<unsigned int> k;
    for (const auto& [f, m] : modes_)
      k.push_back(m.modes);
    return k;
  }

  coupling::PointResult DampedStructure::finish(coupling::PointRun& point, const double frequency,
                                                const coupling::PointFill model, const double gamma)
  {
    point.run();
    coupling::PointResult r = point.result();
    r.fill_model            = model;
    r.rigid_gamma           = gamma;
    if (model == coupling::PointFill::rigid)
      r.regime = coupling::PointRegime::ride_along; // by construction
    if (model == coupling::PointFill::dem)
    {
      r.fast_closings           = dem_->n_fast_closings() - fast_before_;
      r.settle_time_s           = settling_.time_s;
      r.settle_kinetic_energy_j = settling_.kinetic_energy_j;
    }
    last_fill_      = model;
    last_regime_    = r.regime;
    last_frequency_ = frequency;
    last_converged_ = r.converged;
    return r;
  }

  void DampedStructure::checkpoint(StateArchive& a)
  {
    a(settling_, used_, fast_before_, last_fill_, last_regime_, last_frequency_, last_converged_, point_fill_, point_gamma_);
    bool settled = settled_ != nullptr;
    a.expect_equal(dem_ != nullptr, "fill (simulated or not)");
    a(settled);
    if (a.loading() && settled && settled_ == nullptr)
      settled_ = dem_->clone(); // its state follows
    if (a.loading() && !settled)
      settled_.reset(); // a state from before the fill first settled (rigid points before it)
    if (settled)
      settled_->checkpoint(a);
    if (dem_ != nullptr)
      dem_->checkpoint(a);
    // Which structure holds the state (its K, empty or carrying), then the state.
    const auto current = std::find_if(structures_.begin(), structures_.end(),
                                      [&](const Built& b) { return b.structure.get() == structure_; });
    unsigned int k       = current->modes;
    bool         carries = current->carries;
    a(k, carries);
    if (a.loading())
    {
      const bool known = std::any_of(modes_.begin(), modes_.end(), [&](const auto& m) { return m.second.modes == k; });
      if (!known)
        throw std::invalid_argument("--restart: the checkpoint's structure keeps " + std::to_string(k) +
                                    " modes, which this run's frequencies do not use");
      structure_ = &built_with(k, carries); // a carrying one is built when a rigid point first needs it
    }
    structure_->checkpoint(a);
  }

  coupling::PointStart DampedStructure::effective_start(const coupling::PointStart start) const
  {
    return start != coupling::PointStart::continued ? start : (used_ ? coupling::PointStart::continued : p_.time.start);
  }

  coupling::PointFill DampedStructure::fill_model_at(const double reach, const coupling::PointStart start) const
  {
    if (p_.particles.count == 0)
      return coupling::PointFill::none;
    if (dem_ == nullptr)
      return coupling::PointFill::rigid;
    if (p_.particles.model == dem::FillModel::dem)
      return coupling::PointFill::dem;
    // A thrown start asks for the bouncing branch; a fill that bounced keeps bouncing below 1 g.
    const coupling::PointStart effective = effective_start(start);
    const bool bouncing_on = effective == coupling::PointStart::thrown ||
                             (effective == coupling::PointStart::continued &&
                              last_fill_ == coupling::PointFill::dem && last_regime_ == coupling::PointRegime::bouncing);
    return reach < p_.particles.rigid_below && !bouncing_on ? coupling::PointFill::rigid : coupling::PointFill::dem;
  }

  coupling::PointSetup DampedStructure::point_setup(const double frequency, const coupling::PointStart start,
                                                    const coupling::PointFill model,
                                                    const std::function<void(double)>&                      progress,
                                                    const std::function<void(double, const fem::Structure&)>& on_step,
                                                    const PointCheckpoint& checkpoint)
  {
    const bool rigid = model == coupling::PointFill::rigid;
    const coupling::TransientScales& scales = rigid ? rigid_transient_ : transient_;
    coupling::PointSetup setup;
    setup.drive               = fem::HarmonicDrive{force_, frequency};
    setup.dt                  = rigid ? rigid_step_.dt : step_.dt;
    setup.substeps            = p_.time.substeps;
    setup.follow_rotation     = p_.cavity.rotation == fem::CavityRotation::follow;
    setup.start               = effective_start(start);
    // The rigid fill's steady state is its answer, and the state it hands a DEM point is that
    // steady state with the bed carried along (file comment).
    const bool handed_over = model == coupling::PointFill::dem && setup.start == coupling::PointStart::continued &&
                             last_fill_ == coupling::PointFill::rigid;
    if ((rigid && setup.start != coupling::PointStart::rest) || handed_over)
      setup.start = coupling::PointStart::steady;
    setup.steady.batch_cycles = p_.steady.batch_cycles;
    setup.steady.tolerance    = p_.steady.tolerance;
    setup.steady.min_time     = p_.time.min;
    setup.steady.max_time     = p_.time.max;
    setup.steady.min_window   = coupling::averaging_window(scales, frequency);
    setup.steady.decay_time   = scales.decay_time;
    setup.on_progress         = progress;
    setup.on_step             = on_step;
    if (checkpoint.at_cycle_end)
      setup.at_cycle_end = [this, &checkpoint](const std::function<void(StateArchive&)>& save_point) {
        checkpoint.at_cycle_end([this, &save_point](StateArchive& a) {
          this->checkpoint(a);
          save_point(a);
        });
      };
    return setup;
  }

  coupling::PointResult DampedStructure::resume(const double frequency, const coupling::PointSetup& setup,
                                                StateArchive& restore)
  {
    // The state, settled bed included, is the checkpoint's. The point is built on it as a first
    // run builds it (which moves the structure and the fill to its start), then the states are
    // put back and the point's own part read.
    used_ = true;
    const coupling::PointFill model = point_fill_;
    if (structure_ != &built(frequency, model == coupling::PointFill::rigid))
      throw std::invalid_argument("--restart: the checkpoint's structure is not the one of drive/frequency = " +
                                  std::to_string(frequency) + " Hz");
    dem::DemStepper* fill = model == coupling::PointFill::dem ? dem_.get() : nullptr;
    StateArchive     kept = StateArchive::for_saving();
    structure_->checkpoint(kept);
    if (dem_ != nullptr)
      dem_->checkpoint(kept);
    coupling::PointRun point(*structure_, fill, setup);
    StateArchive back = StateArchive::for_loading(kept.bytes());
    structure_->checkpoint(back);
    if (dem_ != nullptr)
      dem_->checkpoint(back);
    point.checkpoint(restore);
    restore.expect_end();
    return finish(point, frequency, model, point_gamma_);
  }

  coupling::PointResult DampedStructure::run(const double frequency, const coupling::PointStart start,
                                             const std::function<void(double)>&                      progress,
                                             const std::function<void(double, const fem::Structure&)>& on_step,
                                             const PointCheckpoint& checkpoint)
  {
    try
    {
      if (checkpoint.restore != nullptr)
      {
        this->checkpoint(*checkpoint.restore);
        return resume(frequency, point_setup(frequency, start, point_fill_, progress, on_step, checkpoint),
                      *checkpoint.restore);
      }
      // Without rigid points (no fill, or particles/model = dem) nothing is predicted: NaN.
      double gamma = std::numeric_limits<double>::quiet_NaN(), reach = gamma;
      if (rigid_points_)
      {
        const std::complex<double> a = rigid_acceleration(frequency);
        gamma                        = std::abs(a);
        reach                        = start_reach(frequency, a, start);
      }
      const coupling::PointFill  model = fill_model_at(reach, start);
      const coupling::PointSetup setup = point_setup(frequency, start, model, progress, on_step, checkpoint);
      point_fill_                      = model;
      point_gamma_                     = gamma;
      select(frequency, model == coupling::PointFill::rigid);
      if (model == coupling::PointFill::dem && settled_ == nullptr)
      {
        // Once per case, in the cavity held at its rest pose (its weight and the fill's are left
        // out while settling, docs/design.md section 1), whatever points ran rigid before.
        settling_ = coupling::settle_fill(rest_, *dem_, coupling::settling_rules(p_.time));
        if (!settling_.at_rest)
          std::cerr << "pdamp: warning: the fill is not at rest after time/settle_max = " << p_.time.settle_max
                    << " s: kinetic energy " << settling_.kinetic_energy_j << " J, above "
                    << settling_.kinetic_limit_j << " J (time/settle_kinetic x m g d)\n";
        settled_ = dem_->clone();
      }
      else if (model == coupling::PointFill::dem && setup.start != coupling::PointStart::continued && used_)
        dem_ = settled_->clone(); // the structure needs no rebuild: a fresh start resets its whole state

      used_        = true;
      fast_before_ = dem_ != nullptr ? dem_->n_fast_closings() : 0;
      coupling::PointRun point(*structure_, model == coupling::PointFill::dem ? dem_.get() : nullptr, setup);
      return finish(point, frequency, model, gamma);
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
    catch (const Interrupted&)
    {
      throw; // a signal, not a failure: the checkpoint is written
    }
    catch (const RunFailure&)
    {
      throw; // a checkpoint that cannot be written
    }
    catch (const std::runtime_error& e)
    {
      throw RunFailure(e.what());
    }
  }
} // namespace pdamp::coupling
