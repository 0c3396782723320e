#include "apps/structure_builder.h"

#include "apps/mpi_session.h"

namespace pdamp
{
  bool is_solid_model(const std::string& model) { return model == "solid" || model == "solid-modal"; }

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
