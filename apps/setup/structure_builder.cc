#include "apps/setup/structure_builder.h"

#include "apps/setup/fill.h"
#include "apps/session/mpi_session.h"

#include <cmath>
#include <limits>

namespace pdamp
{
  bool is_solid_model(const fem::StructureModel model) { return fem::traits(model).needs_deal_ii; }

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

  std::unique_ptr<fem::Structure> make_case_structure(const CaseParameters& p, const fem::StructureInputs& c)
  {
    if (!is_solid_model(c.structure.model))
      return fem::make_structure(c);
    require_mpi();
    return fem::make_solid_structure(c, p.solid, c.structure.mode_selection);
  }

  CaseModes describe_case_modes(const CaseParameters& p, const fem::StructureInputs& c, const std::string& shapes_path)
  {
    CaseModes out;
    if (!is_solid_model(c.structure.model))
    {
      out.beam = fem::describe_modes(c);
      return out;
    }
    require_mpi();
    const fem::SolidModeSelection which = c.structure.mode_selection;
    out.solid = shapes_path.empty() ? fem::describe_solid_modes(c, p.solid, which)
                                    : fem::write_solid_modes(shapes_path, c, p.solid, which);
    return out;
  }
} // namespace pdamp
