#include "dem/initial_fill.h"

#include "core/invalid_parameter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace pdamp::dem
{
  namespace
  {
    /**
     * The corners of the box of half-widths `span` that the centres may take, in random order,
     * each kept if it is at least `cell` from those kept before. Spheres larger than half the
     * cavity's shortest side fit only far apart along its diagonals, where no lattice of pitch
     * `cell` reaches: two of 5.04 mm (the paper's fill mass halved) in the paper's cavity, whose
     * lattice holds one.
     */
    std::vector<Eigen::Vector3d> corner_fill(const Eigen::Vector3d& span, const double cell, std::mt19937_64& rng)
    {
      std::vector<Eigen::Vector3d> corners;
      for (int c = 0; c < 8; ++c)
        corners.emplace_back((c & 1 ? 1.0 : -1.0) * span[0], (c & 2 ? 1.0 : -1.0) * span[1],
                             (c & 4 ? 1.0 : -1.0) * span[2]);
      std::shuffle(corners.begin(), corners.end(), rng);
      std::vector<Eigen::Vector3d> kept;
      for (const Eigen::Vector3d& x : corners)
        if (std::all_of(kept.begin(), kept.end(),
                        [&](const Eigen::Vector3d& y) { return (x - y).norm() >= cell * (1.0 - 1e-12); }))
          kept.push_back(x);
      return kept;
    }

    /**
     * `count` of the points of a simple cubic lattice of pitch `cell` that spans the box of
     * half-widths `span`, drawn at random. Random sequential addition jams long before the
     * cavity is full, and soonest for spheres nearly as large as the cavity: 8 spheres of
     * 3.175 mm, which a 2 x 2 x 2 lattice holds in the paper's cavity, fail it, as do more than
     * about 650 of 0.79 mm, where the lattice holds 968. Settling randomises the lattice.
     * A lattice too small for `count` gives way to the box's corners (corner_fill).
     */
    std::vector<Eigen::Vector3d> lattice_fill(const unsigned int count, const Eigen::Vector3d& span,
                                              const double cell, std::mt19937_64& rng)
    {
      int n[3];
      for (int d = 0; d < 3; ++d)
        n[d] = static_cast<int>(std::floor(2.0 * span[d] / cell * (1.0 + 1e-12))) + 1;
      std::vector<Eigen::Vector3d> points;
      for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
          for (int i = 0; i < n[0]; ++i)
          {
            const int       idx[3] = {i, j, k};
            Eigen::Vector3d x;
            // Centred in the box: the lattice's slack shared between its two walls.
            for (int d = 0; d < 3; ++d)
              x[d] = (idx[d] - 0.5 * (n[d] - 1)) * cell;
            points.push_back(x);
          }
      std::shuffle(points.begin(), points.end(), rng);
      if (points.size() < count)
        points = corner_fill(span, cell, rng);
      if (points.size() < count)
        pdamp::reject_parameter("particles/count", count, "too many spheres for a random fill of this cavity");
      points.resize(count);
      return points;
    }
  } // namespace

  Particles random_fill(const ParticlesParameters& pp, const MaterialParameters& material,
                        const Eigen::Vector3d& inside_size, double gap)
  {
    pp.validate();
    const double    R    = 0.5 * pp.diameter;
    const double    clr  = R + gap;
    const Eigen::Vector3d span = 0.5 * inside_size - Eigen::Vector3d::Constant(clr);
    if (pp.count > 0 && !(span.minCoeff() >= 0.0))
      pdamp::reject_parameter("particles/diameter", pp.diameter, "does not fit in the cavity");
    std::mt19937_64                        rng(pp.seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // Hash grid of cell 2R + gap: a candidate is checked against the 27 surrounding cells only.
    const double  cell = 2.0 * R + gap;
    auto cell_key = [&](const Eigen::Vector3d& x) {
      const auto c = [&](int d) { return static_cast<std::int64_t>(std::floor(x[d] / cell)) + (1 << 20); };
      return (c(2) << 42) | (c(1) << 21) | c(0);
    };
    std::unordered_multimap<std::int64_t, std::uint32_t> grid;
    std::vector<Eigen::Vector3d>                        placed;
    const double min_d2 = cell * cell;
    for (unsigned int k = 0; k < pp.count; ++k)
    {
      bool ok = false;
      for (int attempt = 0; attempt < 1000 && !ok; ++attempt)
      {
        const Eigen::Vector3d x(span[0] * u(rng), span[1] * u(rng), span[2] * u(rng));
        ok = true;
        for (int dz = -1; dz <= 1 && ok; ++dz)
          for (int dy = -1; dy <= 1 && ok; ++dy)
            for (int dx = -1; dx <= 1 && ok; ++dx)
            {
              const auto range = grid.equal_range(cell_key(x + cell * Eigen::Vector3d(dx, dy, dz)));
              for (auto it = range.first; it != range.second && ok; ++it)
                ok = (placed[it->second] - x).squaredNorm() >= min_d2;
            }
        if (ok)
        {
          grid.emplace(cell_key(x), static_cast<std::uint32_t>(placed.size()));
          placed.push_back(x);
        }
      }
      if (!ok)
      {
        placed = lattice_fill(pp.count, span, cell, rng);
        break;
      }
    }
    Particles p;
    for (const Eigen::Vector3d& x : placed)
      p.add(x, Eigen::Vector3d::Zero(), R, material.density);
    return p;
  }

  LammpsData read_lammps_data(std::istream& in)
  {
    LammpsData  data;
    std::string line;
    long        n_atoms = -1;
    bool        atoms_section = false;
    bool        next_section  = false; // `line` is the keyword that ended the Atoms section
    auto fail = [](const std::string& why) { throw std::runtime_error("LAMMPS data file: " + why); };
    std::getline(in, line); // title line
    while (next_section || std::getline(in, line))
    {
      next_section = false;
      const std::string body = line.substr(0, line.find('#'));
      std::istringstream ls(body);
      double a = 0.0, b = 0.0;
      std::string w1, w2;
      // The count is a header line: after the Atoms section it would be a line of another section.
      if (!atoms_section && body.find("atoms") != std::string::npos && (ls >> n_atoms))
        continue;
      ls.clear();
      ls.str(body);
      if ((ls >> a >> b >> w1 >> w2) && (w1 == "xlo" || w1 == "ylo" || w1 == "zlo"))
      {
        const int d = w1[0] - 'x';
        data.lo[d]  = a;
        data.hi[d]  = b;
        continue;
      }
      ls.clear();
      ls.str(body);
      std::string section;
      if ((ls >> section) && section == "Atoms")
      {
        if (n_atoms < 0)
          fail("Atoms section before the atom count");
        if (atoms_section)
          fail("a second Atoms section");
        atoms_section = true;
        // The section runs to the next section's keyword (a line starting with a letter) or the
        // end of the file, as LAMMPS reads it: every line in it is an atom, however many the
        // count says (a longer section is a mismatch, not atoms to drop). The radius, not only
        // the diameter, must be positive (4.9e-324 halves to 0).
        while (std::getline(in, line))
        {
          const std::string  atom_line = line.substr(0, line.find('#'));
          std::istringstream as(atom_line);
          LammpsAtom         atom{};
          long               id = 0, type = 0;
          std::string        first;
          if (!(std::istringstream(atom_line) >> first))
            continue; // blank line
          if (std::isalpha(static_cast<unsigned char>(first[0])))
          {
            next_section = true;
            break;
          }
          if (!(as >> id >> type >> atom.diameter >> atom.density >> atom.position[0] >> atom.position[1] >>
                atom.position[2]) || id < 1 || id > static_cast<long>(UINT32_MAX) || !(0.5 * atom.diameter > 0.0) ||
              !(atom.density > 0.0) || !std::isfinite(atom.diameter) || !std::isfinite(atom.density) ||
              !atom.position.allFinite())
            fail("bad Atoms line: " + line);
          if (static_cast<long>(data.atoms.size()) == n_atoms)
            fail("atom count does not match the Atoms section");
          atom.id = static_cast<std::uint32_t>(id);
          data.atoms.push_back(atom);
        }
      }
    }
    if (n_atoms < 0 || static_cast<long>(data.atoms.size()) != n_atoms)
      fail("atom count does not match the Atoms section");
    std::sort(data.atoms.begin(), data.atoms.end(),
              [](const LammpsAtom& x, const LammpsAtom& y) { return x.id < y.id; });
    for (std::size_t i = 1; i < data.atoms.size(); ++i)
      if (data.atoms[i].id == data.atoms[i - 1].id)
        fail("atom id " + std::to_string(data.atoms[i].id) + " twice");
    return data;
  }

  Particles particles_from_lammps(const LammpsData& data, const Eigen::Vector3d& inside_centre,
                                  bool swap_xy)
  {
    Particles p;
    for (const LammpsAtom& a : data.atoms)
    {
      Eigen::Vector3d x = a.position - inside_centre;
      if (swap_xy)
        std::swap(x[0], x[1]);
      p.add(x, Eigen::Vector3d::Zero(), 0.5 * a.diameter, a.density);
    }
    return p;
  }
} // namespace pdamp::dem
