#include "dem/step_envelopes.h"

namespace pdamp::dem
{
  namespace
  {
    // Measured by `scripts/speed_accuracy.py --parts a` (walls and pairs, 0.79 / 1.59 / 6.35 mm,
    // 0.05-1 m/s in 9 speeds, dt 10 ns - 1 us and t_c / 2 ... t_c / 32, reference dt 2.5 ns;
    // docs/speed-accuracy/impacts.md). The sizes collapse on t_c / dt but for olson's coarse
    // end: a step of several relaxation times tau1 (6.35 mm at <= 8 steps) loses more, and the
    // envelope keeps that worst case.
    constexpr StepEnvelope olson_midpoint = {{0.658, 0.592, 0.431, 0.272, 0.142, 0.103, 0.0435, 0.0329, 0.0249,
                                              0.0186, 0.00878, 0.0048, 0.00369, 0.00242, 0.00135, 0.000781,
                                              0.000451}};
    constexpr StepEnvelope olson_exact    = {{0.724, 0.578, 0.408, 0.268, 0.137, 0.0972, 0.0411, 0.0319, 0.0237,
                                              0.0179, 0.00839, 0.00456, 0.00349, 0.00234, 0.00131, 0.000763,
                                              0.000447}};
    constexpr StepEnvelope hertz_mindlin  = {{0.256, 0.163, 0.117, 0.0893, 0.0577, 0.0407, 0.0311, 0.0222, 0.0186,
                                              0.0133, 0.00982, 0.00728, 0.00561, 0.00411, 0.00307, 0.00254,
                                              0.00182}};
  } // namespace

  const StepEnvelope& olson_step_envelope(const MaterialParameters& material)
  {
    return material.olson_increment == OlsonIncrement::exact ? olson_exact : olson_midpoint;
  }

  const StepEnvelope& hertz_mindlin_step_envelope(const MaterialParameters&) { return hertz_mindlin; }
} // namespace pdamp::dem
