#include "apps/setup/structure_builder.h"

#include "apps/session/mpi_session.h"


namespace pdamp
{
  bool is_solid_model(const fem::StructureModel model) { return fem::traits(model).needs_deal_ii; }

  std::unique_ptr<fem::Structure> make_case_structure(const coupling::CaseParameters& p, const fem::StructureInputs& c)
  {
    if (!is_solid_model(c.structure.model))
      return fem::make_structure(c);
    require_mpi();
    return fem::make_solid_structure(c, p.solid, c.structure.mode_selection);
  }

  coupling::CaseStructureFactory case_structure_factory(const coupling::CaseParameters& p)
  {
    return [p](const fem::StructureInputs& c) { return make_case_structure(p, c); };
  }

  coupling::ReferenceModesFactory case_reference_modes(const coupling::CaseParameters& p)
  {
    if (!is_solid_model(p.structure.model))
      return {};
    return [solid = p.solid](const fem::StructureInputs& c) {
      require_mpi();
      return coupling::ReferenceModes{fem::solid_reference_modes(c, solid, c.structure.mode_selection), false};
    };
  }

  CaseModes describe_case_modes(const coupling::CaseParameters& p, const fem::StructureInputs& c, const std::string& shapes_path)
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
