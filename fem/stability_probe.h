#pragma once
/**
 * @file stability_probe.h
 * @brief The explicit step limit of a structure model measured, not assumed (`pdamp modes
 * --measure-stability`, docs/speed-accuracy/README.md part (e)): free vibration from a random
 * state, which holds every mode, is stepped at trial steps, and a step is unstable when the
 * displacement grows beyond a bound. Bisection between a stable and an unstable step gives the
 * largest stable step; for central differences it is 2 / omega_max (Hughes sec. 9.1.2), the
 * step the model's stable_step() computes and every run refuses to exceed.
 *
 * Why the bound detects instability: at dt = (1 + e) 2 / omega_max the highest mode grows by
 * about exp(2 sqrt(2 e)) per step, so over 4000 steps a growth of 1e6 is reached from e ~ 1e-5;
 * below the limit its amplitude stays within 1 / sqrt(1 - (omega_max dt / 2)^2) of its start
 * (22x at 0.999 of the limit), so a stable step never passes the bound unless it is within
 * ~1e-6 of the limit.
 */
namespace pdamp::fem
{
  class CentralDifferenceStructure;

  /** @brief What the probe found. */
  struct StableStepMeasurement
  {
    double       computed_s = 0.0; ///< the model's stable_step() [s]
    double       measured_s = 0.0; ///< largest step found stable [s]
    double       unstable_s = 0.0; ///< smallest step found unstable [s] (measured_s < unstable_s)
    unsigned int trials     = 0;   ///< trial runs of n_steps each [-]
  };

  /**
   * @brief Bisect for the largest stable step of s, to a relative bracket of `resolution`.
   * Leaves s at rest at t = 0 (set_state), its drive unchanged, no wrench held.
   * @param[in] n_steps    steps per trial run [-]
   * @param[in] growth     a trial is unstable when |u| exceeds growth x |u(0)| (or is not finite)
   * @param[in] resolution relative width of the final bracket [-]
   */
  StableStepMeasurement measure_stable_step(CentralDifferenceStructure& s, unsigned int n_steps = 4000,
                                            double growth = 1e6, double resolution = 1e-4);
} // namespace pdamp::fem
