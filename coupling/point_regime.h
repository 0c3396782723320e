#pragma once
/**
 * @file point_regime.h
 * @brief What a fill did at a frequency point (coupling::PointRun::result says which), and how
 * the point carried it.
 */
#include "core/named_options.h"

namespace pdamp::coupling
{
  /** @brief What the fill did over a point's averaged cycles. */
  enum class PointRegime
  {
    no_fill,    ///< an empty cavity
    ride_along, ///< the fill moves with the cavity as added mass (a rigid fill always)
    bouncing    ///< the fill lifts off and impacts
  };

  /** @brief Keywords of PointRegime, as in the results files and the JSON. */
  inline const auto& option_names(PointRegime)
  {
    static const NamedOption<PointRegime> names[] = {
      {PointRegime::no_fill, "no-fill"}, {PointRegime::ride_along, "ride-along"}, {PointRegime::bouncing, "bouncing"}};
    return names;
  }

  /** @brief How a point carried its fill (`particles/model`, `auto` resolved per point). */
  enum class PointFill
  {
    none,  ///< an empty cavity
    dem,   ///< the spheres simulated
    rigid  ///< the fill's mass as a rigid body at the cavity centre (fem/carried_body.h)
  };

  /** @brief Keywords of PointFill. */
  inline const auto& option_names(PointFill)
  {
    static const NamedOption<PointFill> names[] = {
      {PointFill::none, "none"}, {PointFill::dem, "dem"}, {PointFill::rigid, "rigid"}};
    return names;
  }
} // namespace pdamp::coupling
