#pragma once
/**
 * @file point_start.h
 * @brief How a frequency point's run begins (`time/start`, docs/design.md section 5).
 */
#include "core/named_options.h"

namespace pdamp::coupling
{
  /** @brief How a point's run begins (`time/start`, docs/design.md section 5). */
  enum class PointStart
  {
    steady,   ///< static equilibrium + the linear steady state with the fill as rigid added mass
    rest,     ///< static equilibrium, at rest
    /// as steady, the fill thrown upwards to half its free height (a start on a bouncing branch)
    thrown,
    continued ///< the state the previous point left (continuation sweeps), drive phase kept
  };

  /** @brief Keywords of PointStart (`continued` is what up/down sweeps do after their first
   * point; time/start refuses it). */
  inline const auto& option_names(PointStart)
  {
    static const NamedOption<PointStart> names[] = {
      {PointStart::steady, "steady"},
      {PointStart::rest, "rest"},
      {PointStart::thrown, "thrown"},
      {PointStart::continued, "continued"}};
    return names;
  }

} // namespace pdamp::coupling
