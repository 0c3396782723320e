#pragma once
/**
 * @file lammps_peer.h
 * @brief Runs the LAMMPS peer (Debian `lammps`, binary `lmp`) on pdamp's deck bench/in.lammps
 * and reads back its timing and power, for `pdamp bench`.
 */
#include <string>

namespace pdamp
{
  /** @brief The scene handed to LAMMPS. */
  struct LammpsScene
  {
    std::string deck;      ///< bench/in.lammps
    std::string data_file; ///< start positions (LAMMPS data file)
    double diameter = 0.0; ///< the fill's sphere diameter (sets the neighbour skin, 0.025 d) [m]
    double dt       = 0.0; ///< time step [s]
    double settle   = 0.0; ///< settling time at rest [s]
    double duration = 0.0; ///< shaking time [s]
    double amplitude = 7.765318840e-4; ///< wall motion A of z = A (1 - cos wt) [m]
    double frequency = 40.0;           ///< its frequency [Hz]
  };

  /** @brief True when `lmp` is on the PATH. */
  bool lammps_available();

  /**
   * @brief One timing run on one rank without diagnostics (LAMMPS as used in production).
   * @return LAMMPS' own "Loop time" of the shaking run per step [us]
   * @throws RunFailure when LAMMPS fails or its output cannot be read
   */
  double lammps_us_per_step(const LammpsScene& scene);

  /**
   * @brief One run with the diagnostics on (their per-step variables cost more than the physics
   * for small fills, hence a run of its own).
   * @return mean power the walls put into the bed over the shaking run [W]
   * @throws RunFailure when LAMMPS fails or its output cannot be read
   */
  double lammps_input_power(const LammpsScene& scene);
} // namespace pdamp
