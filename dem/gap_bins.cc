#include "dem/gap_bins.h"

#include <algorithm>
#include <cmath>

namespace pdamp::dem
{
  void GapBins::sort(const std::vector<Eigen::Vector3d>& x, const std::vector<std::uint32_t>& first,
                     const std::vector<std::uint32_t>& second, const std::vector<double>& reach, const double skin)
  {
    const std::size_t n_rows = reach.size();
    bin_of_row_.resize(n_rows);
    std::size_t count[n_bins] = {};
    for (std::size_t r = 0; r < n_rows; ++r)
    {
      const double gap = (x[first[r]] - x[second[r]]).norm() - reach[r];
      const double b   = skin > 0.0 ? std::floor(gap / skin * n_bins) : 0.0;
      bin_of_row_[r]   = static_cast<std::uint8_t>(std::clamp(b, 0.0, n_bins - 1.0));
      ++count[bin_of_row_[r]];
    }
    std::size_t fill[n_bins], sum = 0;
    for (int b = 0; b < n_bins; ++b)
    {
      fill[b] = sum;
      sum += count[b];
      end_[b] = sum;
    }
    order_.resize(n_rows);
    for (std::size_t r = 0; r < n_rows; ++r)
      order_[fill[bin_of_row_[r]]++] = static_cast<std::uint32_t>(r);
  }
} // namespace pdamp::dem
