#pragma once
/**
 * @file scene_defaults.h
 * @brief Default values that several modules' parameter structs share, written once: the
 * paper's scene (Olson 2003, section 3; docs/design.md section 1). Each struct's default refers
 * here, so a module built alone (dem/ without fem/) starts from the same scene.
 */

namespace pdamp::scene_defaults
{
  /// Cavity inside length along the beam, x [m].
  inline constexpr double cavity_length = 6.68e-3;
  /// Cavity inside width across the beam, y [m].
  inline constexpr double cavity_width = 9.45e-3;
  /// Cavity inside height, z = the vibration direction [m].
  inline constexpr double cavity_height = 9.45e-3;
  /// The paper's fixed time step [s].
  inline constexpr double time_step = 0.5e-6;
} // namespace pdamp::scene_defaults
