#pragma once
/**
 * @file start_reach.h
 * @brief The largest cavity acceleration a point's start can reach with the fill riding along:
 * what `particles/model = auto` compares with particles/rigid_below (coupling/damped_structure.h).
 *
 * With the fill riding along the structure is linear, so a point's response is the steady
 * state at its drive frequency plus the free response that its start leaves: the difference
 * between the state it starts from and that steady state, ringing at the loaded structure's
 * natural frequency f_n and decaying. The free response of one lightly damped mode started
 * with displacement x0 and velocity v0 has the acceleration amplitude
 * omega_n^2 sqrt(x0^2 + (v0 / omega_n)^2), at most, and the steady part adds its own amplitude:
 *
 * - from the steady start there is no free response: the reach is the steady level |a_to|;
 * - a continuation starts from the last frequency's steady state (a rigid point's, or a
 *   simulated fill's that rode along, whose response equals the rigid one within what
 *   docs/rigid-fill measures), with the drive's phase kept; the initial difference is that of
 *   the two frequencies' steady phasors at the switch, and the largest free response over the
 *   phase at which the switch falls is taken;
 * - from rest the state is zero, the same formula with a_from = 0: twice the steady level at
 *   f = f_n, more below it (a free response at f_n > f accelerates (f_n / f)^2 more for the
 *   same displacement).
 *
 * It is exact for one mode (the lumped model) up to the damping's share over the first cycle.
 * For a modal structure f_n is the mode near the drive, whose phasor change dominates the
 * difference between two frequencies of a resonance; the others change by O(df / |f_m - f|).
 */
#include <complex>

namespace pdamp::coupling
{
  /**
   * @brief The largest cavity acceleration [same unit as the phasors] when the drive steps from
   * f_from, in its steady state with cavity acceleration phasor a_from, to f_to, whose steady
   * phasor is a_to, on a structure whose free response rings at f_n: |a_to| + the largest
   * free response over the switch's phase (file comment).
   * @param[in] a_from the steady acceleration phasor at f_from (0: a start from rest)
   * @param[in] f_from [Hz] (> 0; any positive value with a_from = 0)
   * @param[in] a_to   the steady acceleration phasor at f_to
   * @param[in] f_to   [Hz] (> 0)
   * @param[in] f_n    the natural frequency of the free response [Hz] (> 0)
   * @throws std::invalid_argument for a frequency that is not positive
   */
  double drive_step_reach(std::complex<double> a_from, double f_from, std::complex<double> a_to, double f_to,
                          double f_n);
} // namespace pdamp::coupling
