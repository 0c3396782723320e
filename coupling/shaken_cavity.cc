#include "coupling/shaken_cavity.h"

#include "core/constants.h"
#include "coupling/case_fill.h"

#include <limits>

namespace pdamp::coupling
{
  ShakenCavity assemble_shaken_cavity(const CaseParameters& p)
  {
    ShakenCavity c;
    c.setup.shake                         = p.shake;
    c.setup.stepper.material              = p.material;
    c.setup.stepper.inside_size           = inside_size(p);
    c.setup.stepper.options.skin_fraction = p.particles.skin;
    c.setup.settle_s                      = p.time.settle;
    c.fill                                = initial_fill(p);
    // The walls move as z(t), one speed and amplitude for either form (sin, 1 - cos); no
    // structure bounds the step.
    const double             omega = two_pi * p.shake.frequency;
    const dem::CavityShaking motion{omega * p.shake.amplitude, p.shake.amplitude, omega};
    c.step = c.fill.size() == 0 ? step_without_contacts(p)
                                : choose_step(p, c.fill, c.setup.stepper, fastest_impacts(p, c.fill, {motion}),
                                              motion.speed, std::numeric_limits<double>::infinity(),
                                              ReportedAnswer::dissipated_power);
    c.setup.stepper.dt = c.step.dt;
    return c;
  }
} // namespace pdamp::coupling
