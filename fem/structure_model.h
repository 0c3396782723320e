#pragma once
/**
 * @file structure_model.h
 * @brief The structure models as one table (like the contact laws' registry,
 * dem/contact_law_registry.h): `structure/model`'s keyword, and what the rest of the program
 * needs to know of each model without naming it: whether it keeps K modes, whether deal.II
 * builds it, whether the cavity turns with it, and how its explicit stable step is found. No
 * model is compared by name anywhere else (the ctest `option_strings` checks it). The factories
 * are those of fem/structure_factory.h (the Eigen models) and fem/solid/solid_factory.h (the
 * deal.II ones), chosen by `needs_deal_ii`.
 */
#include "core/named_options.h"

#include <array>

namespace pdamp::fem
{
  /** @brief `structure/model`. */
  enum class StructureModel
  {
    lumped,     ///< the paper's mass-spring (Fig. 3): the cavity-centre z of mode 1
    eb,         ///< Euler-Bernoulli FE beam, every unknown stepped
    eb_modal,   ///< the EB beam's K lowest modes
    solid,      ///< deal.II 3D solid, the full mesh stepped (verification)
    solid_modal ///< the solid's K modes
  };

  /** @brief How a model's explicit stable step 2 / omega_max is found. */
  enum class StableStepRule
  {
    single_mode,  ///< 2 / omega_1 of its one coordinate
    all_unknowns, ///< 2 / omega_max of the FE beam's eigenvalues
    kept_modes,   ///< 2 / omega_K of the highest kept mode
    power_method  ///< the lumped-mass mesh's largest eigenvalue by power iterations
  };

  /** @brief One row of the table. */
  struct StructureModelTraits
  {
    StructureModel model;
    const char*    keyword;       ///< spelling in case files
    bool           modal;         ///< steps K modes: `structure/modes` applies
    bool           modes_auto;    ///< `structure/modes = auto` chooses its K (fem/modal_truncation.h)
    bool           needs_deal_ii; ///< built by pd::fem_solid (deal.II, MPI started first)
    bool           has_rotation;  ///< the cavity turns with the structure (continuum models)
    StableStepRule stable_step;
    const char*    description;   ///< one line for the help of structure/model
  };

  /** @brief Every model, the default first. */
  inline constexpr std::array<StructureModelTraits, 5> structure_models = {{
    {StructureModel::lumped, "lumped", false, false, false, false, StableStepRule::single_mode,
     "the paper's mass-spring (Fig. 3)"},
    {StructureModel::eb, "eb", false, false, false, true, StableStepRule::all_unknowns, "Euler-Bernoulli FE beam"},
    {StructureModel::eb_modal, "eb-modal", true, true, false, true, StableStepRule::kept_modes,
     "the EB beam's K lowest modes"},
    {StructureModel::solid, "solid", false, false, true, true, StableStepRule::power_method,
     "deal.II 3D solid, full mesh (verification)"},
    {StructureModel::solid_modal, "solid-modal", true, true, true, true, StableStepRule::kept_modes,
     "the deal.II solid's K modes"},
  }};

  /** @brief Keywords of StructureModel (core/named_options.h), from the table. */
  constexpr std::array<NamedOption<StructureModel>, structure_models.size()> option_names(StructureModel)
  {
    std::array<NamedOption<StructureModel>, structure_models.size()> names{};
    for (std::size_t i = 0; i < structure_models.size(); ++i)
      names[i] = {structure_models[i].model, structure_models[i].keyword};
    return names;
  }

  /** @brief The table's row of `model`. */
  constexpr const StructureModelTraits& traits(const StructureModel model)
  {
    for (const StructureModelTraits& t : structure_models)
      if (t.model == model)
        return t;
    return structure_models[0]; // unreachable: every value has its row
  }
} // namespace pdamp::fem
