#pragma once
/**
 * @file case_structure.h
 * @brief What a case's structure is made of, before a model builds it: the structure sections,
 * the fill's load that the mode rule bounds, and `structure/modes = auto` resolved. Building
 * it is the caller's (CaseStructureFactory): the deal.II solid lives in fem/solid/, which
 * coupling/ does not see (the program's factory is apps/setup/structure_builder.h).
 */
#include "coupling/case_parameters.h"
#include "fem/modal_truncation.h"
#include "fem/structure.h"
#include "fem/structure_factory.h"

#include <functional>
#include <memory>
#include <vector>

namespace pdamp::coupling
{
  /** @brief Builds the steppable structure of the given inputs (the model's factory).
   * @throws std::invalid_argument naming the entry for invalid input */
  using CaseStructureFactory = std::function<std::unique_ptr<fem::Structure>(const fem::StructureInputs&)>;

  /** @brief The modes `structure/modes = auto` chooses from and measures the truncation error
   * against (fem/modal_truncation.h), for the inputs given. */
  struct ReferenceModes
  {
    fem::ModalData modes;
    /// every mode of the discretisation (the EB beam's 2N), so that any K up to all of them may
    /// be chosen; else (the solid's first 40) a K in the upper half is refused
    bool complete = true;
  };

  /** @brief The reference modes of a model the caller builds (the deal.II solid); empty: the EB
   * beam's, fem::reference_modes. Called once per structure that resolves its modes. */
  using ReferenceModesFactory = std::function<ReferenceModes(const fem::StructureInputs&)>;

  /** @brief The structure sections of a case; no added mass (the particles are simulated). */
  inline fem::StructureInputs structure_inputs(const CaseParameters& p)
  {
    fem::StructureInputs c;
    c.beam           = p.beam;
    c.cavity         = p.cavity;
    c.structure      = p.structure;
    c.drive_location = p.drive.location;
    return c;
  }

  /**
   * @brief The simulated fill's load on the cavity as the mode rule bounds it
   * (fem/modal_truncation.h): its mass, and the farthest wall point from the inside centre in the
   * bending plane, half the inside length-height diagonal; a rigid fill loads it alike
   * (fem/carried_body.h). Zero for an empty cavity.
   */
  fem::FillLoad fill_load(const CaseParameters& p);

  /**
   * @brief Resolve `structure/modes = auto` in c: fem::choose_modes_over the reference modes
   * (`reference`, or the EB beam's when it is empty), the largest K kept (one frequency: that
   * point's own K; several: the K that serves them all, for `pdamp modes` over a band and for a
   * continued sweep's branch, whose points share one state), with the largest truncation error
   * of that K over them. A fixed K, or any K of a model that steps all its unknowns (lumped, eb,
   * solid), is returned as it is, with a NaN truncation error (not computed).
   * @throws std::invalid_argument for auto on a model it is not chosen for, no frequency, or a K
   *         in the upper half of an incomplete reference
   */
  fem::ModeChoice resolve_modes(fem::StructureInputs& c, const std::vector<double>& frequencies,
                                const fem::FillLoad& fill, const ReferenceModesFactory& reference = {});

  /** @brief The reference modes of c: `reference`'s, or the EB beam's when it is empty. */
  ReferenceModes reference_modes_of(const fem::StructureInputs& c, const ReferenceModesFactory& reference);
} // namespace pdamp::coupling
