#pragma once
/**
 * @file fill_characterization.h
 * @brief A fill as a design object: the cavity alone, in prescribed vertical motion
 * z(t) = A (1 - cos w t) at the acceleration ratio Gamma = A w^2 / g, and what the fill does to
 * it (`pdamp characterize`; docs/reference/commands.md). The motion starts at rest, so that a
 * settled fill is not kicked off the floor by a velocity jump (cell_case()).
 *
 * - **Apparent mass** M* = F1 / a1, normalised by the fill's mass: the first harmonic of the
 *   vertical force the walls exert on the fill (its static weight removed) over the first
 *   harmonic of the cavity's acceleration, x(t) = Re(X e^{i w t}). A fill that moves with the
 *   cavity is M* = 1; one that leaves it is |M*| < 1.
 * - **Loss factor** eta = -Im M* / Re M*. With the e^{+i w t} convention a dissipating fill has
 *   Im M* < 0, so eta > 0. Over whole cycles of a pure sine the walls put in
 *   P = -1/2 w^3 A^2 m Im M* (only the first harmonic works against the wall's velocity), which in
 *   a steady state is the power the fill dissipates: each cell reports both, the identity its check.
 * - **Estimates**: the cycles after a ring-in (characterize/ring_in) are measured
 *   (characterize/cycles) and split into 8 batches of whole cycles; each quantity is the mean of
 *   its batch values with the batch means' standard error. An ensemble of fills
 *   (characterize/seeds) is their mean, with the larger of the spread over the fills and the
 *   fills' own errors.
 */
#include "coupling/case_parameters.h"
#include "coupling/fill_settling.h"
#include "coupling/shaken_cavity.h"
#include "dem/shake.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

namespace pdamp::coupling
{
  /** @brief One cell of the grid: a level, a frequency, a start and a fill. */
  struct CharacterizationCell
  {
    double       gamma        = 1.0;   ///< A w^2 / g [-]
    double       frequency_hz = 38.0;  ///< [Hz]
    bool         thrown       = false; ///< the fill thrown up after settling, else from rest on the floor
    unsigned int seed         = 0;     ///< added to particles/seed
  };

  /** @brief What one cell (or an ensemble of its fills) gives. Powers are means over the
   * measured cycles; every `_stderr` is a standard error. */
  struct CellEstimate
  {
    double        gamma        = 0.0;
    double        frequency_hz = 0.0;
    bool          thrown       = false;
    unsigned int  fills        = 0;   ///< fills averaged (1 for one run)
    double        fill_mass_kg = 0.0;
    double        amplitude_m  = 0.0; ///< A = Gamma g / w^2
    double        apparent_mass_re = 0.0, apparent_mass_re_stderr = 0.0; ///< Re M* / m [-]
    double        apparent_mass_im = 0.0, apparent_mass_im_stderr = 0.0; ///< Im M* / m [-]
    double        loss_factor = 0.0, loss_factor_stderr = 0.0;           ///< -Im M* / Re M* [-]
    double        power_w = 0.0, power_stderr_w = 0.0;                   ///< dissipated, every mechanism [W]
    double        power_normal_w = 0.0, power_friction_pp_w = 0.0, power_friction_pw_w = 0.0; ///< its split [W]
    double        first_harmonic_power_w = 0.0, first_harmonic_power_stderr_w = 0.0; ///< -1/2 w^3 A^2 m Im M* [W]
    /// What the fill's own energy gives up per unit time (a bed settling deeper: minus the change
    /// of its kinetic, gravitational and elastic energy over the cycles, per second) [W]
    double        released_power_w = 0.0, released_power_stderr_w = 0.0;
    /// The regime (dem::ShakeCycle): the fraction of the cycle with a sphere on the floor, on
    /// the lid, the lid's arrivals per cycle, and the mean phase w t where the floor's contact
    /// ends (circular mean over the cycles in which it ended; NaN if none did) [-, -, -, rad]
    double        floor_contact_fraction = 0.0, floor_contact_fraction_stderr = 0.0;
    double        lid_contact_fraction = 0.0, lid_impacts_per_cycle = 0.0;
    double        lift_off_phase_rad = 0.0;
    unsigned int  cycles = 0;                  ///< measured, per fill
    std::uint64_t under_resolved_contacts = 0; ///< dem/step_accuracy.h, over the fills
    double        settle_time_s = 0.0;         ///< settling of the fill the cell started from (mean over the fills) [s]
    /// the settled fills' largest kinetic energy over its at-rest limit (time/settle_kinetic
    /// x m g d; below 1: at rest) [-]
    double        settle_kinetic_ratio = 0.0;
    double        dt_s        = 0.0;
    double        wall_time_s = 0.0;           ///< over the fills

    /** @brief |M*| / m [-]. */
    double apparent_mass_magnitude() const;
    /** @brief arg M* [rad]: 0 for a fill moving with the cavity, negative when it dissipates. */
    double apparent_mass_phase_rad() const;
    /** @brief The power identity's check: (power - first-harmonic power) in units of their
     * combined standard error (NaN without errors) [-]. Zero in a steady state; a fill still
     * settling dissipates also what it releases (released_power_w). */
    double power_identity_gap() const;
  };

  /** @brief The case of one cell: p with its `shake` section set to the cell's motion
   * (z = A (1 - cos w t), from rest) and the run's length from `characterize` (ring-in and measured cycles,
   * each with a margin of a quarter cycle so that rounding to whole steps keeps them whole), and
   * the cell's fill seed. */
  CaseParameters cell_case(const CaseParameters& p, const CharacterizationCell& cell);

  /** @brief A cell's estimate from its shaken run's whole cycles (dem::ShakeResult::cycles).
   * @throws std::invalid_argument for fewer than 8 cycles */
  CellEstimate estimate_cell(const CharacterizationCell& cell, double fill_mass_kg, double amplitude_m,
                             const std::vector<dem::ShakeCycle>& cycles);

  /**
   * @brief The settled fills of one process. A fill (its seed, at its step) settles once, by the
   * coupled points' rule (coupling/fill_settling.h: time/settle at least, time/settle_max at
   * most, at rest below time/settle_kinetic x m g d), and every cell it starts shakes a copy.
   * A fixed settling time would leave a bed still settling at a high frequency, where the
   * ring-in's cycles are short (docs/characterize/README.md). A copy continues as the original
   * would (DemStepper::clone), so a cell's answer does not depend on the cells before it.
   */
  class SettledFills
  {
  public:
    struct Settled
    {
      std::unique_ptr<dem::DemStepper> fill;
      SettleReport                     report;
    };
    /** @brief The settled fill of a cell's case (`case_of_cell`, assembled as `cavity`), settled on first use.
     * @throws std::invalid_argument naming `time/settle...` for a bad rule */
    const Settled& of(const CaseParameters& case_of_cell, ShakenCavity& cavity);

  private:
    std::map<std::pair<unsigned int, double>, Settled> fills_; ///< by particles/seed and step
  };

  /**
   * @brief Run one cell: its fill assembled (coupling/shaken_cavity.h), settled or copied from
   * `settled`, shaken, estimated.
   * @param[in] at_safe_point called every 10000 steps of the shaking (may be empty; may throw
   *            to stop the cell, a signal's Interrupted)
   * @throws UsageError for a cell the step cannot resolve; RunFailure when the run goes unstable
   */
  CellEstimate run_cell(const CaseParameters& p, const CharacterizationCell& cell, SettledFills& settled,
                        const std::function<void()>& at_safe_point = {});

  /** @brief The ensemble of one cell's fills (same level, frequency and start).
   * @throws std::invalid_argument for none */
  CellEstimate combine_fills(const std::vector<CellEstimate>& fills);
} // namespace pdamp::coupling
