#pragma once
/**
 * @file ledger_guard.h
 * @brief The particles' energy ledger as a run-time check (docs/speed-accuracy/README.md,
 * "Run-time guards"): wall work - change of mechanical energy - dissipated must close, relative
 * to the energy the particles turned over, or the run stops (exit 1 in the CLI, results so far
 * kept).
 *
 * Why it closes: contact work is the trapezoidal work over each step's displacement, and
 * velocity Verlet's kinetic-energy change differs from it by dt^2 / (8 m) (F_{n+1}^2 - F_n^2)
 * per step (F the total force; torques alike), a sum that telescopes to its end terms
 * (EnergyLedger::verlet_end_terms). The guard allows twice those and `ledger_tolerance` of the
 * turnover beyond them. Measured (the peers' 64 gas, hertz-mindlin, 1 us, 5 steps per fastest
 * contact, checked every 10000 steps): the residual is the end terms to 4 digits (|residual| /
 * end terms 0.9966-1.0000 at the largest checks, up to 6.7e-4 of the turnover while a stiff
 * contact was loaded); what is left beyond them is round-off. Coupled (lumped, 400mV, 38 Hz, 0.2
 * s, `pdamp run ... --json`, at the end): |residual + coupling mismatch| / turnover 6e-8 for 512
 * spheres at 0.74 us (3.06 steps per contact, the refusal's edge), 4e-8 for 64 at 1.4 us, 1.4e-7 /
 * 2.0e-7 for 1 / 64 spheres with 8 sub-steps. A blow-up that stays finite, or a bookkeeping error,
 * leaks beyond the end terms; non-finite energies always fail.
 *
 * A contact law can also create energy and keep the ledger closed: the created energy is booked
 * as negative dissipation (dissipated = contact work - the energy open contacts hold), which the
 * residual cannot see. So each mechanism's cumulative dissipation (normal, friction
 * particle-particle, friction particle-wall) must not fall between two checks (check_dissipation):
 * a law that dissipates only adds to it. What may make it fall without a law creating energy:
 * the open contacts' part, work minus the energy they hold, carries velocity Verlet's shadow of
 * their elastic energy, which is its end terms dt^2/8 |F|^2/m (the same form as the residual's;
 * exactly so for a linear spring), and round-off; allowed are twice the end terms at both checks
 * and `ledger_tolerance` of the turnover, as for the residual. Measured: shaken and resting
 * 64-sphere beds (olson at 0.5 and 1 us, hertz-mindlin at 0.5 us; 5 g, 1.2 g, at rest; 1 s each,
 * checked every 10000 steps) never fall at all; checked every 200 steps the friction terms fall
 * by up to 8.7e-4 of the turnover (olson at 1 us, sign chatter of the always-sliding law) and the
 * normal term by 1.3e-4, so a check far more often than the run's would need more room. A wall
 * impact at dt = t_c / 2.5 that creates energy (e^2 = 1.24) falls by half the turnover, the
 * 5-degree chatter impact at 0.5 us (e_t = -2.14) by 1.2 % of it (tests/dem/ledger_guard_test.cc).
 * The check is per mechanism and summed over all contacts: a rare impact that creates energy
 * among many that dissipate more passes; a step at which the law creates energy in most impacts,
 * or a friction force that chatters, stops the run.
 *
 * The structure's own ledger is not held to this tolerance: its central differences leave a
 * bounded O((omega Dt)^2) term (fem/structure.h) that reaches 8e-6 of the turnover for the
 * lumped model alone at its automatic step at 38 Hz (21 us) and grows as 1/f^2 below the
 * resonance, while its stability is guaranteed up front (the stable-step refusal); the coupled
 * run checks that its energies are finite (coupling/frequency_point.cc).
 */
#include "dem/energy_ledger.h"

namespace pdamp::dem
{
  /// Largest accepted excess of |residual| over twice the end terms, relative to the turnover:
  /// round-off is ~1e-14 of it (above); 1e-4 still catches a leak of 0.01 % of the energy turned over.
  inline constexpr double ledger_tolerance = 1e-4;

  /**
   * @brief |error| / turnover, +infinity when either is not finite.
   * @param[in] error    a ledger's residual [J]
   * @param[in] turnover sum of the magnitudes of its terms (input, stored change, dissipated)
   *                     [J]; 0 gives 0 for a zero error
   */
  double relative_ledger_error(double error, double turnover);

  /** @brief The particles' turnover: |wall work| + |mechanical change| + dissipated [J]. */
  double turnover(const EnergyLedger& l);

  /**
   * @brief Throws std::runtime_error ("energy ledger at t = ... the run went unstable") when
   * the residual beyond twice the ledger's verlet_end_terms passes ledger_tolerance of the
   * turnover.
   * @param[in] time_s the run's time, for the message [s]
   */
  void check_ledger(const EnergyLedger& l, double time_s);

  /** @brief Each mechanism's cumulative dissipation at a check, what the next one compares with [J]. */
  struct DissipationMark
  {
    double normal      = 0.0; ///< EnergyLedger::dissipated_normal
    double friction_pp = 0.0; ///< EnergyLedger::dissipated_friction_pp
    double friction_pw = 0.0; ///< EnergyLedger::dissipated_friction_pw
    double end_terms   = 0.0; ///< EnergyLedger::verlet_end_terms then
    double time_s      = 0.0; ///< when [s]
  };

  /** @brief The mark of ledger l at time_s. */
  DissipationMark dissipation_mark(const EnergyLedger& l, double time_s);

  /**
   * @brief Throws std::runtime_error ("energy ledger at t = ...: <mechanism> dissipation fell by
   * ... since t = ...: the contact law created energy (reduce time/dt)") when a mechanism's
   * dissipation fell since `before` by more than twice the end terms at both checks plus
   * ledger_tolerance of the turnover now (non-finite values fail).
   * @param[in] now    the ledger now
   * @param[in] before the mark of the last check (construction: all zero)
   * @param[in] time_s the run's time now, for the message [s]
   */
  void check_dissipation(const EnergyLedger& now, const DissipationMark& before, double time_s);
} // namespace pdamp::dem
