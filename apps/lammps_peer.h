#pragma once
/**
 * @file lammps_peer.h
 * @brief Runs the LAMMPS peer (Debian `lammps`, binary `lmp`) on pdamp's deck bench/in.lammps
 * and reads back its timing and power, for `pdamp bench`.
 */
#include <string>

namespace pdamp
{
  /** @brief What the LAMMPS peer reports (a timing run without diagnostics, then a power run). */
  struct LammpsRun
  {
    double us_per_step = 0.0; ///< LAMMPS' own "Loop time" of the shaking run per step [us]
    double power_w     = 0.0; ///< mean power the walls put into the bed over the shaking run [W]
  };

  /** @brief True when `lmp` is on the PATH. */
  bool lammps_available();

  /**
   * @brief Run the deck on one rank in a scratch directory.
   * @param[in] deck       bench/in.lammps
   * @param[in] data_file  start positions (LAMMPS data file)
   * @param[in] diameter   the fill's sphere diameter (sets the neighbour skin, 0.025 d) [m]
   * @param[in] dt         time step [s]
   * @param[in] settle     settling time at rest [s]
   * @param[in] duration   shaking time [s]
   * @throws RunFailure when LAMMPS fails or its output cannot be read
   */
  LammpsRun run_lammps(const std::string& deck, const std::string& data_file, double diameter, double dt,
                       double settle, double duration);
} // namespace pdamp
