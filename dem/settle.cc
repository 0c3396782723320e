#include "dem/settle.h"

#include "core/invalid_parameter.h"

namespace pdamp::dem
{
  SettleResult settle(DemStepper& stepper, double max_time, double kinetic_tolerance_j,
                      const pdamp::CavityMotion& motion)
  {
    if (!(max_time >= 0.0))
      pdamp::reject_parameter("time/settle", max_time, "must not be negative");
    const double        t0 = stepper.time();
    const std::uint64_t k0 = stepper.n_steps();
    auto kinetic = [&]() {
      const EnergyLedger L = stepper.ledger();
      return L.kinetic_translational + L.kinetic_rotational;
    };
    // Half a step of margin so that round-off in the time sum does not add a step.
    while (stepper.time() - t0 < max_time - 0.5 * stepper.dt())
    {
      stepper.step(motion);
      if (kinetic_tolerance_j > 0.0 && (stepper.n_steps() - k0) % 1000 == 0 &&
          kinetic() < kinetic_tolerance_j)
        break;
    }
    return {stepper.time() - t0, kinetic(), stepper.n_steps() - k0};
  }
} // namespace pdamp::dem
