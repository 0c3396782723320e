#pragma once
/**
 * @file point_regime.h
 * @brief What a fill did at a frequency point (coupling::PointRun::result says which).
 */
#include "core/named_options.h"

namespace pdamp::coupling
{
  /** @brief What the fill did over a point's averaged cycles. */
  enum class PointRegime
  {
    no_fill,    ///< no simulated fill (empty cavity, rigid mass)
    ride_along, ///< the fill moves with the cavity as added mass
    bouncing    ///< the fill lifts off and impacts
  };

  /** @brief Keywords of PointRegime, as in the results files and the JSON. */
  inline const auto& option_names(PointRegime)
  {
    static const NamedOption<PointRegime> names[] = {
      {PointRegime::no_fill, "no-fill"}, {PointRegime::ride_along, "ride-along"}, {PointRegime::bouncing, "bouncing"}};
    return names;
  }
} // namespace pdamp::coupling
