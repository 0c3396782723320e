#include "fem/solid/solid_factory.h"

#include "core/invalid_parameter.h"
#include "fem/carried_body.h"
#include "fem/linear_structure.h"
#include "fem/modal_reduction.h"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace pdamp::fem
{
  namespace
  {
    void require_solid(const StructureInputs& c)
    {
      c.structure.validate();
      if (!traits(c.structure.model).needs_deal_ii)
        reject_parameter("structure/model", option_keyword(c.structure.model),
                         "is not a solid model (solid or solid-modal)");
    }

    // The full model's damped lumped-mass modes.
    SolidModes damped_modes(const SolidModel& m)
    {
      return m.modes(SolidMass::lumped, std::max(m.structure_inputs().structure.modes, solid_damped_modes));
    }

    struct Described
    {
      SolidModesReport report;
      Eigen::MatrixXd  shapes; // reduced shapes of the reported modes
    };

    Described describe(const SolidModel& m, const SolidModeSelection which)
    {
      const StructureInputs& c = m.structure_inputs();
      const unsigned int   k = c.structure.modes;
      Described            out;
      SolidModesReport&    r = out.report;
      r.model                = c.structure.model;
      r.mesh                 = m.discretization().stats();

      const SolidModes     lumped = damped_modes(m);
      const SolidExplicitStructure full(m.explicit_setup(lumped));
      r.explicit_stable_step = full.stable_step();
      r.power_iterations     = full.power_iterations();

      const bool       modal = traits(c.structure.model).modal;
      const SolidModes modes =
        modal ? m.modes_for(SolidMass::consistent, which, k) : lumped;
      const std::vector<unsigned int> kept =
        modes.selection(modal ? which : SolidModeSelection::first, k);
      r.mass          = modal ? "consistent" : "lumped";
      r.modes         = modes.selected(modal ? which : SolidModeSelection::first, k);
      r.solve_seconds = modes.solve_seconds;
      r.drive_scale   = modes.drive_scale;
      r.stable_step   = modal ? 2.0 / r.modes.omega[r.modes.omega.size() - 1] : r.explicit_stable_step;
      out.shapes.resize(modes.shapes.rows(), static_cast<Eigen::Index>(kept.size()));
      for (std::size_t i = 0; i < kept.size(); ++i)
      {
        r.classes.push_back(modes.classes[kept[i]]);
        r.mode_numbers.push_back(kept[i] + 1);
        out.shapes.col(static_cast<Eigen::Index>(i)) = modes.shapes.col(kept[i]);
      }
      return out;
    }

    LinearSystem solid_modal_system(const SolidModel& m, const SolidModeSelection which)
    {
      const unsigned int k     = m.structure_inputs().structure.modes;
      const SolidModes   modes = m.modes_for(SolidMass::consistent, which, k);
      return modal_system(modes.selected(which, k));
    }
  } // namespace

  std::unique_ptr<Structure> make_solid_structure(const StructureInputs&     c,
                                                  const SolidParameters&   solid,
                                                  const SolidModeSelection which)
  {
    require_solid(c);
    if (!traits(c.structure.model).modal) // solid: the full mesh, an added mass on the cavity's body
    {
      const SolidModel m(c, solid);
      return std::make_unique<SolidExplicitStructure>(m.explicit_setup(damped_modes(m)));
    }
    // As the Eigen reductions carry an added mass (fem/carried_body.h): the empty solid's modes
    // with the body through the attachment, the structure a simulated fill acts on.
    LinearSystem s = solid_modal_system(SolidModel(without_added_mass(c), solid), which);
    if (c.added_mass > 0.0)
      carry_rigid_body(s, c.added_mass, box_inertia_per_mass(c.cavity));
    return std::make_unique<LinearStructure>(std::move(s));
  }

  ModalData solid_reference_modes(const StructureInputs& c, const SolidParameters& solid,
                                  const SolidModeSelection which)
  {
    require_solid(c);
    StructureInputs reference     = c;
    reference.structure.modes      = solid_reference_modes_count(which);
    reference.structure.modes_auto = false;
    const SolidModel m(reference, solid);
    return m.modes_for(SolidMass::consistent, which, reference.structure.modes)
      .selected(which, reference.structure.modes);
  }

  SolidModesReport describe_solid_modes(const StructureInputs&     c,
                                        const SolidParameters&   solid,
                                        const SolidModeSelection which)
  {
    require_solid(c);
    return describe(SolidModel(c, solid), which).report;
  }

  SolidModesReport write_solid_modes(const std::string&       path_without_extension,
                                     const StructureInputs&     c,
                                     const SolidParameters&   solid,
                                     const SolidModeSelection which)
  {
    require_solid(c);
    const SolidModel m = SolidModel(c, solid);
    const Described  d = describe(m, which);
    std::vector<std::string> names, labels;
    std::vector<double>      hz;
    for (std::size_t i = 0; i < d.report.classes.size(); ++i)
    {
      char name[16];
      std::snprintf(name, sizeof name, "mode_%02u", d.report.mode_numbers[i]);
      names.emplace_back(name);
      labels.push_back(d.report.classes[i].label());
      hz.push_back(d.report.modes.frequencies_hz()[static_cast<Eigen::Index>(i)]);
    }
    m.discretization().write_fields(path_without_extension, d.shapes, names, hz, labels);
    return d.report;
  }
} // namespace pdamp::fem
