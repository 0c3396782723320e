#include "coupling/case_structure.h"

#include "coupling/case_fill.h"

#include <cmath>
#include <limits>

namespace pdamp::coupling
{
  fem::FillLoad fill_load(const CaseParameters& p)
  {
    if (p.particles.count == 0 || p.particles.rigid)
      return {};
    return {fill_mass(p), 0.5 * std::hypot(p.cavity.length, p.cavity.height)};
  }

  fem::ModeChoice resolve_modes(fem::StructureInputs& c, const std::vector<double>& frequencies,
                                const fem::FillLoad& fill)
  {
    // K means nothing to the models that step all their unknowns.
    if (!c.structure.modes_auto || !fem::traits(c.structure.model).modal)
      return {c.structure.modes, std::numeric_limits<double>::quiet_NaN()};
    const fem::ModeChoice choice = fem::choose_case_modes(c, frequencies, fill);
    c.structure.modes            = choice.modes;
    c.structure.modes_auto       = false;
    return choice;
  }
} // namespace pdamp::coupling
