#include "coupling/case_structure.h"

#include "core/invalid_parameter.h"
#include "coupling/case_fill.h"

#include <cmath>
#include <limits>
#include <string>

namespace pdamp::coupling
{
  fem::FillLoad fill_load(const CaseParameters& p)
  {
    if (p.particles.count == 0)
      return {};
    return {fill_mass(p), 0.5 * std::hypot(p.cavity.length, p.cavity.height)};
  }

  ReferenceModes reference_modes_of(const fem::StructureInputs& c, const ReferenceModesFactory& reference)
  {
    if (reference)
      return reference(c);
    return {fem::reference_modes(c), true};
  }

  fem::ModeChoice resolve_modes(fem::StructureInputs& c, const std::vector<double>& frequencies,
                                const fem::FillLoad& fill, const ReferenceModesFactory& reference)
  {
    // K means nothing to the models that step all their unknowns.
    if (!c.structure.modes_auto || !fem::traits(c.structure.model).modal)
      return {c.structure.modes, std::numeric_limits<double>::quiet_NaN()};
    fem::require_modes_auto(c.structure.model);
    // Before the reference is solved (the solid's takes seconds); choose_modes_over checks it too.
    if (frequencies.empty())
      reject_parameter("structure/modes", "auto", "needs at least one drive frequency");
    const ReferenceModes  all    = reference_modes_of(c, reference);
    const fem::ModeChoice choice = fem::choose_modes_over(all.modes, frequencies, c.structure.modes_tolerance, fill);
    if (!all.complete && 2 * choice.modes > all.modes.n_modes())
      reject_parameter("structure/modes", "auto",
                       ("needs " + std::to_string(choice.modes) + " of the " + std::to_string(all.modes.n_modes()) +
                        " reference modes for structure/modes_tolerance, more than half of them (set K)")
                         .c_str());
    c.structure.modes      = choice.modes;
    c.structure.modes_auto = false;
    return choice;
  }
} // namespace pdamp::coupling
