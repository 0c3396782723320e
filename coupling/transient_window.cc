#include "coupling/transient_window.h"

#include <algorithm>
#include <cmath>

namespace pdamp::coupling
{
  double averaging_window(const TransientScales& s, const double frequency)
  {
    if (!(s.decay_time > 0.0))
      return 0.0;
    const double decays  = window_decay_times * s.decay_time;
    const double outside = std::max({s.f_low - frequency, frequency - s.f_high, 0.0});
    const double beat    = outside > 0.0 ? std::min(1.0 / outside, 2.0 * decays) : 2.0 * decays;
    return std::max(decays, beat);
  }
} // namespace pdamp::coupling
