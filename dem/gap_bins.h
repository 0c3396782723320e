#pragma once
/**
 * @file gap_bins.h
 * @brief Particle-pair rows ordered by their gap at the last neighbour rebuild, so that the
 * contact scan of a step can stop before the rows that cannot have closed yet.
 *
 * A shaken bed is a granular gas: most candidate pairs are apart by a good part of the skin. A
 * row whose gap at the rebuild exceeds twice the displacement bound since then cannot touch, so
 * the rows are kept in n_bins bins of skin/n_bins by gap and whole bins are skipped.
 */
#include "core/state_archive.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pdamp::dem
{
  /** @brief Pair rows by gap bin (stable: key order within a bin). */
  class GapBins
  {
  public:
    static constexpr int n_bins = 4; ///< bins of skin/n_bins; the last one takes every larger gap

    /**
     * @brief Counting sort of the rows by their gap |x_i - x_j| - reach.
     * @param[in] x      centres (any frame) [m]
     * @param[in] first  row -> index of i
     * @param[in] second row -> index of j
     * @param[in] reach  row -> R_i + R_j [m]
     * @param[in] skin   neighbour skin [m], >= 0 (0: every row in bin 0)
     */
    void sort(const std::vector<Eigen::Vector3d>& x, const std::vector<std::uint32_t>& first,
              const std::vector<std::uint32_t>& second, const std::vector<double>& reach, double skin);

    /**
     * @brief How many leading rows of order() may hold a closed contact once no particle has moved
     * more than `bound` relative to the cavity since the sort: bin b (gaps from b skin/n_bins)
     * can close only when 2 bound > b skin/n_bins. A row that touched before lies in such a bin,
     * since the bound only grows between rebuilds.
     * @param[in] bound displacement bound [m]
     * @param[in] skin  the skin of the sort [m]
     */
    std::size_t n_rows_within(double bound, double skin) const noexcept
    {
      for (int b = 1; b < n_bins; ++b)
        if (2.0 * bound * n_bins <= b * skin)
          return end_[b - 1];
      return order_.size();
    }

    /** @brief Row indices, bin by bin. */
    const std::uint32_t* order() const noexcept { return order_.data(); }

    /** @brief Save or restore the order and the bins' ends (core/state_archive.h). */
    void checkpoint(StateArchive& a) { a(order_, end_); }

  private:
    std::vector<std::uint32_t> order_;
    std::vector<std::uint8_t>  bin_of_row_; // scratch of sort()
    std::size_t                end_[n_bins] = {};
  };
} // namespace pdamp::dem
