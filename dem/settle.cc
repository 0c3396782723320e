#include "dem/settle.h"

#include "core/invalid_parameter.h"

#include <cmath>

namespace pdamp::dem
{
  SettleResult settle(DemStepper& stepper, const SettleOptions& options)
  {
    if (!(options.duration >= 0.0) || !std::isfinite(options.duration))
      pdamp::reject_parameter("time/settle", options.duration, "must be finite and not negative");
    const double        t0 = stepper.time();
    const std::uint64_t k0 = stepper.n_steps();
    auto kinetic = [&]() {
      const EnergyLedger L = stepper.ledger();
      return L.kinetic_translational + L.kinetic_rotational;
    };
    // A whole number of steps, as the drive that follows counts its time from the last one.
    const auto n     = static_cast<std::uint64_t>(std::llround(options.duration / stepper.dt()));
    const auto n_min = static_cast<std::uint64_t>(std::llround(options.min_duration / stepper.dt()));
    const auto n_quiet = static_cast<std::uint64_t>(std::llround(options.quiet_time / stepper.dt()));
    std::uint64_t quiet_since = 0; // step from which every check was below the tolerance; 0: none
    for (std::uint64_t k = 1; k <= n; ++k)
    {
      stepper.step(options.motion);
      if (options.after_step)
        options.after_step();
      if (options.kinetic_tolerance_j > 0.0 && k % 100 == 0)
      {
        if (kinetic() >= options.kinetic_tolerance_j)
          quiet_since = 0;
        else if (quiet_since == 0)
          quiet_since = k;
        if (quiet_since != 0 && k >= n_min && k - quiet_since >= n_quiet)
          break;
      }
    }
    return {stepper.time() - t0, kinetic(), stepper.n_steps() - k0};
  }
} // namespace pdamp::dem
