#pragma once
/**
 * @file initial_fill.h
 * @brief Initial fills: random non-overlapping placement from a seed, or start positions from a
 * LAMMPS data file (the peers' `data.fill*` format, atom_style sphere). Reading takes a stream;
 * opening files is the caller's business.
 */
#include "dem/parameters.h"
#include "dem/particles.h"

#include <Eigen/Core>

#include <cstdint>
#include <istream>
#include <vector>

namespace pdamp::dem
{
  /**
   * @brief `count` spheres of `diameter` at uniformly random, mutually non-overlapping positions
   * inside the cavity (random sequential addition, std::mt19937_64 seeded with `seed`), at rest.
   * Where random addition jams (1000 tries for a sphere), `count` points of a simple cubic
   * lattice of pitch diameter + gap drawn at random instead, or for spheres too large for that
   * lattice, corners of the centres' box at least that pitch apart. Positions in the cavity frame =
   * world frame of a cavity at rest at the origin.
   * @param[in] particles   count, diameter, seed
   * @param[in] material    density
   * @param[in] inside_size cavity inside dimensions x, y, z [m]
   * @param[in] gap         extra clearance between spheres and from walls [m], >= 0
   * @throws std::invalid_argument if the lattice does not hold them either
   */
  Particles random_fill(const ParticlesParameters& particles, const MaterialParameters& material,
                        const Eigen::Vector3d& inside_size, double gap = 0.0);

  /** @brief One `Atoms` line of a LAMMPS atom_style sphere data file. */
  struct LammpsAtom
  {
    std::uint32_t   id;       ///< atom id (1-based in the file)
    double          diameter; ///< [m]
    double          density;  ///< [kg/m^3]
    Eigen::Vector3d position; ///< file coordinates [m]
  };

  /** @brief Contents of a LAMMPS data file that pdamp uses. */
  struct LammpsData
  {
    Eigen::Vector3d         lo = Eigen::Vector3d::Zero(); ///< xlo ylo zlo [m]
    Eigen::Vector3d         hi = Eigen::Vector3d::Zero(); ///< xhi yhi zhi [m]
    std::vector<LammpsAtom> atoms;                        ///< sorted by id
  };

  /**
   * @brief Parse a LAMMPS data file (header counts, box bounds, `Atoms` section with lines
   * `id type diameter density x y z`, up to the next section's keyword; other sections are
   * skipped).
   * @throws std::runtime_error on malformed input (an Atoms line that does not parse, an id
   *         outside 1..2^32-1 or given twice, a diameter or density that is not finite and
   *         positive, a non-finite coordinate, a second Atoms section) or an atom count that is not the Atoms section's
   */
  LammpsData read_lammps_data(std::istream& in);

  /**
   * @brief Particles (at rest) from a data file, placed in the cavity frame.
   * @param[in] data          parsed file
   * @param[in] inside_centre the cavity's inside centre in file coordinates [m] (peers: box
   *                          9.45 x 6.68 x 9.45 mm with its corner at the origin)
   * @param[in] swap_xy       exchange x and y (the peers' box is the paper's cavity with x and y
   *                          swapped)
   */
  Particles particles_from_lammps(const LammpsData& data, const Eigen::Vector3d& inside_centre,
                                  bool swap_xy);
} // namespace pdamp::dem
