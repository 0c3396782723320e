#pragma once
/**
 * @file constants.h
 * @brief Mathematical constants and gravity, defined once for every module (std C++17 has no
 * std::numbers).
 */

namespace pdamp
{
  /// pi to double precision.
  inline constexpr double pi = 3.14159265358979323846;
  /// 2 pi to double precision (exactly 2 * pi in binary floating point).
  inline constexpr double two_pi = 6.283185307179586476925286766559;
  /// |g| on the particles, the DEM's default gravity (docs/design.md section 1) [m/s^2].
  inline constexpr double gravity = 9.81;
} // namespace pdamp
