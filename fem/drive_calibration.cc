#include "fem/drive_calibration.h"

#include "core/invalid_parameter.h"
#include "fem/beam_model.h"
#include "fem/tip_body.h"

#include <cmath>

namespace pdamp::fem
{
  double calibrated_tip_force(const ModalData& empty_cavity_modes, const double target_amplitude)
  {
    if (!(target_amplitude > 0.0))
      reject_parameter("calibration amplitude", target_amplitude, "must be positive");
    const LumpedEquivalent l    = lumped_equivalent(empty_cavity_modes);
    const double           zeta = empty_cavity_modes.damping_ratio[0];
    if (!(zeta > 0.0))
      reject_parameter("beam/damping_ratio", zeta,
                       "must be positive for the calibrated drive levels 200mV and 400mV");
    // Peak of the damped single-mode receptance (drive_calibration.h).
    return target_amplitude * l.stiffness * 2.0 * zeta * std::sqrt(1.0 - zeta * zeta);
  }

  double calibrated_tip_force(const BeamParameters&   beam,
                              const CavityParameters& cavity,
                              const double            target_amplitude)
  {
    beam.validate();
    cavity.validate();
    // The stinger position does not enter mode 1's tip quantities; the free end is passed only
    // because build_beam_model needs a location that drives mode 1.
    const BeamModel m = build_beam_model(beam, cavity_tip_body(beam, cavity, 0.0),
                                         beam.mass_matrix, beam.length);
    return calibrated_tip_force(m.modal_data(1), target_amplitude);
  }

  double level_tip_force(const std::string& level, const double force, const double force_200mv)
  {
    if (level == "200mV")
      return force_200mv;
    if (level == "400mV")
      return 2.0 * force_200mv;
    if (level == "force")
    {
      if (!(force >= 0.0) || !std::isfinite(force))
        reject_parameter("drive/force", force, "must be finite and not negative");
      return force;
    }
    reject_parameter("drive/level", level, "must be 200mV, 400mV or force");
  }
} // namespace pdamp::fem
