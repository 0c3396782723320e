#include "dem/neighbour_grid.h"

#include "dem/contact_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pdamp::dem
{
  int NeighbourGrid::cell_of(const Eigen::Vector3d& p, int axis) const noexcept
  {
    const double c = std::floor((p[axis] - lower_[axis]) * inv_cell_[axis]);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(n_[axis] - 1)));
  }

  void NeighbourGrid::bin(const std::vector<Eigen::Vector3d>& p_cavity,
                          const std::vector<double>& radius, const std::vector<std::uint32_t>& id,
                          const BoxCavity& cavity, double skin)
  {
    if (!(skin >= 0.0))
      throw std::invalid_argument("NeighbourGrid: skin must not be negative");
    skin_ = skin;
    const std::size_t n = radius.size();
    const double r_max  = n > 0 ? *std::max_element(radius.begin(), radius.end()) : 0.0;
    const double width  = std::max(2.0 * r_max + skin, 1e-12);
    const Eigen::Vector3d h = cavity.half_size();
    // Cells no narrower than the cut-off, and no more than ~8 per particle (a nearly empty box
    // needs no fine grid), so memory and the bin pass stay O(n).
    const double max_cells = std::max(64.0, 8.0 * static_cast<double>(n));
    double       w         = width;
    for (;;)
    {
      double total = 1.0;
      for (int d = 0; d < 3; ++d)
        total *= std::max(1.0, std::floor(2.0 * h[d] / w));
      if (total <= max_cells)
        break;
      w *= 1.25;
    }
    std::size_t n_cells = 1;
    for (int d = 0; d < 3; ++d)
    {
      n_[d]        = static_cast<int>(std::max(1.0, std::floor(2.0 * h[d] / w)));
      lower_[d]    = -h[d];
      inv_cell_[d] = n_[d] / (2.0 * h[d]);
      n_cells *= static_cast<std::size_t>(n_[d]);
    }
    // Counting sort of particle indices by cell.
    cell_start_.assign(n_cells + 1, 0);
    cell_of_particle_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      const Eigen::Vector3d& p = p_cavity[i];
      const std::uint32_t    c = static_cast<std::uint32_t>(
        (cell_of(p, 2) * n_[1] + cell_of(p, 1)) * n_[0] + cell_of(p, 0));
      cell_of_particle_[i] = c;
      ++cell_start_[c + 1];
    }
    for (std::size_t c = 0; c < n_cells; ++c)
      cell_start_[c + 1] += cell_start_[c];
    cell_particles_.resize(n);
    std::vector<std::uint32_t>& fill = local_fill_;
    fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      cell_particles_[fill[cell_of_particle_[i]]++] = static_cast<std::uint32_t>(i);
    index_of_id_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      index_of_id_[id[i]] = static_cast<std::uint32_t>(i);
  }

  void NeighbourGrid::pairs(const std::vector<Eigen::Vector3d>& p_cavity,
                            const std::vector<double>& radius, const std::vector<std::uint32_t>& id,
                            std::vector<std::uint64_t>& key, std::vector<std::uint32_t>& first,
                            std::vector<std::uint32_t>& second)
  {
    key.clear();
    first.clear();
    second.clear();
    // Loop over stable ids so that the keys come out sorted without a global sort.
    for (std::uint32_t id_a = 0; id_a < index_of_id_.size(); ++id_a)
    {
      const std::uint32_t    a  = index_of_id_[id_a];
      const Eigen::Vector3d& pa = p_cavity[a];
      const int cx = cell_of(pa, 0), cy = cell_of(pa, 1), cz = cell_of(pa, 2);
      local_.clear();
      // The three x-neighbour cells of a (y, z) row are contiguous in cell_particles_: one range.
      const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, n_[0] - 1);
      for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, n_[2] - 1); ++z)
        for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, n_[1] - 1); ++y)
        {
          const std::size_t row = static_cast<std::size_t>((z * n_[1] + y) * n_[0]);
          for (std::uint32_t k = cell_start_[row + x0]; k < cell_start_[row + x1 + 1]; ++k)
          {
            const std::uint32_t b = cell_particles_[k];
            if (id[b] <= id_a)
              continue;
            const double cut = radius[a] + radius[b] + skin_;
            if ((p_cavity[b] - pa).squaredNorm() < cut * cut)
              local_.emplace_back(id[b], b);
          }
        }
      // Insertion sort: a particle has a handful of candidates.
      for (std::size_t u = 1; u < local_.size(); ++u)
        for (std::size_t v = u; v > 0 && local_[v] < local_[v - 1]; --v)
          std::swap(local_[v], local_[v - 1]);
      for (const auto& [id_b, b] : local_)
      {
        key.push_back(pair_key(id_a, id_b));
        first.push_back(a);
        second.push_back(b);
      }
    }
  }

  void NeighbourGrid::walls(const std::vector<Eigen::Vector3d>& p_cavity,
                            const std::vector<double>& radius, const std::vector<std::uint32_t>& id,
                            const BoxCavity& cavity, std::vector<std::uint64_t>& key,
                            std::vector<std::uint32_t>& first,
                            std::vector<std::uint32_t>& second) const
  {
    key.clear();
    first.clear();
    second.clear();
    for (std::uint32_t id_a = 0; id_a < index_of_id_.size(); ++id_a)
    {
      const std::uint32_t a = index_of_id_[id_a];
      for (std::uint32_t w = 0; w < 6; ++w)
        if (cavity.distance(p_cavity[a], w) < radius[a] + skin_)
        {
          key.push_back(wall_key(id[a], w));
          first.push_back(a);
          second.push_back(w);
        }
    }
  }
} // namespace pdamp::dem
