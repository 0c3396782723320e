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
    const auto n = static_cast<std::uint64_t>(std::llround(options.duration / stepper.dt()));
    for (std::uint64_t k = 1; k <= n; ++k)
    {
      stepper.step(options.motion);
      if (options.after_step)
        options.after_step();
      if (options.kinetic_tolerance_j > 0.0 && k % 1000 == 0 && kinetic() < options.kinetic_tolerance_j)
        break;
    }
    return {stepper.time() - t0, kinetic(), stepper.n_steps() - k0};
  }
} // namespace pdamp::dem
