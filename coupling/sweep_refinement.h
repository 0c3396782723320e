#pragma once
/**
 * @file sweep_refinement.h
 * @brief Where a sweep adds frequencies to its own grid (docs/design.md section 5, "Peaks the
 * grid resolves"): a curve's peak is known only as well as the points around it, and a lightly
 * damped resonance (half-power width ~0.15 Hz at zeta = 0.2 %) falls between the points of any
 * grid fixed before the answer is known.
 *
 * Applied to one curve (the points of one start, or of one continuation branch), sorted by
 * frequency, after each round of points:
 * - the peak is the largest point; where it is not at an end of the grid its half-power width W
 *   is read off the curve (linear interpolation to A_peak / sqrt 2 on each side; one side
 *   doubled when the other is missing; the grid's span when both are);
 * - the intervals next to the peak are halved until both are at most `peak_resolution` x W (the
 *   peak frequency is then bracketed to that), and further until both neighbours lie within
 *   `amplitude_resolution` of the peak amplitude, or within two standard errors of their
 *   difference (no point between them can then rise above the peak by more than that: its
 *   amplitude is resolved to its own error, or to the resolution for a deterministic curve, whose
 *   error is rounding; a Lorentzian peak needs neighbours within W/44 for 1e-3);
 * - any interval whose ends differ by more than `jump_fraction` of the peak amplitude, beyond
 *   three standard errors of the difference, is halved until it is at most `peak_resolution` x W
 *   wide: a jump between branches, or a steep flank.
 * No new frequency comes closer than `min_step` to a point already there.
 */
#include <vector>

namespace pdamp::coupling
{
  /** @brief The rules' thresholds (see the file comment). */
  struct RefinementRules
  {
    double peak_resolution      = 0.1;  ///< interval at the peak and at jumps, in half-power widths [-]
    double amplitude_resolution = 1e-3; ///< relative difference of the peak's neighbours below which it is resolved [-]
    double jump_fraction        = 0.2;  ///< neighbour difference, of the peak amplitude, that is refined [-]
    double min_step             = 1e-3; ///< no two frequencies closer than this [Hz]
  };

  /** @brief One point of a curve. */
  struct CurvePoint
  {
    double frequency = 0.0; ///< [Hz]
    double amplitude = 0.0; ///< [m]
    double error     = 0.0; ///< standard error of the amplitude [m]
  };

  /** @brief A curve's peak as its points resolve it. */
  struct CurvePeak
  {
    bool   interior            = false; ///< not at an end of the grid (else nothing below is bracketed)
    double frequency           = 0.0;   ///< of the largest point [Hz]
    double amplitude           = 0.0;   ///< the largest point's amplitude [m]
    double amplitude_stderr    = 0.0;   ///< its standard error [m]
    double frequency_bracket   = 0.0;   ///< half the span between the peak's neighbours [Hz]
    double half_power_width    = 0.0;   ///< W as read off the curve [Hz] (the span when unresolved)
  };

  /**
   * @brief The peak of a curve.
   * @param[in] curve at least one point, sorted by frequency
   */
  CurvePeak curve_peak(const std::vector<CurvePoint>& curve);

  /**
   * @brief The frequencies to add to a curve (sorted, none closer than rules.min_step to a
   * point of the curve or to each other); empty when the curve is resolved.
   * @param[in] curve sorted by frequency
   * @param[in] rules thresholds
   */
  std::vector<double> refinement_frequencies(const std::vector<CurvePoint>& curve, const RefinementRules& rules = {});
} // namespace pdamp::coupling
