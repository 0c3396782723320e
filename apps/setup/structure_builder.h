#pragma once
/**
 * @file structure_builder.h
 * @brief The structure of a case for any `structure/model`: the Eigen models (`lumped`, `eb`,
 * `eb-modal`) from fem/structure_factory.h, the deal.II solid (`solid`, `solid-modal`) from
 * fem/solid/solid_factory.h with the `solid` section. The solid needs PETSc and SLEPc, so MPI is
 * started here, and only here, when a solid model is asked for (apps/session/mpi_session.h).
 *
 * The case's inputs to them (its sections, the fill's load, the modes resolved) are
 * coupling/case_structure.h. deal.II-free: the solid library's headers are plain Eigen.
 */
#include "coupling/case_structure.h"
#include "fem/solid/solid_factory.h"
#include "fem/structure.h"
#include "fem/structure_factory.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pdamp
{
  /** @brief Whether `structure/model` names a deal.II solid model (`solid`, `solid-modal`). */
  bool is_solid_model(fem::StructureModel model);

  /**
   * @brief The steppable structure of a case.
   * @param[in] p the case (its `solid` section is read for the solid models)
   * @param[in] c the structure inputs derived from p (coupling::structure_inputs(), plus any added mass)
   * @throws std::invalid_argument naming the entry for invalid input
   */
  std::unique_ptr<fem::Structure> make_case_structure(const coupling::CaseParameters& p, const fem::StructureInputs& c);

  /** @brief make_case_structure() for the case p, as coupling::DampedStructure takes it. */
  coupling::CaseStructureFactory case_structure_factory(const coupling::CaseParameters& p);

  /** @brief The reference modes of `structure/modes = auto` for the case's model, as
   * coupling::DampedStructure and coupling::resolve_modes take them: the solid's first
   * fem::solid_reference_modes_count (fem::solid_reference_modes), incomplete; empty for the beam
   * models (the EB beam's own, all of them). */
  coupling::ReferenceModesFactory case_reference_modes(const coupling::CaseParameters& p);

  /** @brief What `pdamp modes` reports; exactly one of the two reports is set. */
  struct CaseModes
  {
    std::optional<fem::ModesReport>      beam;  ///< `lumped`, `eb`, `eb-modal`: shapes at the EB nodes
    std::optional<fem::SolidModesReport> solid; ///< `solid`, `solid-modal`: classes, mesh, timings

    fem::StructureModel   model() const { return beam ? beam->model : solid->model; }
    const fem::ModalData& modes() const { return beam ? beam->modes : solid->modes; }
    /** @brief Largest explicit step of the model as stepped [s]. */
    double stable_step() const { return beam ? beam->stable_step : solid->stable_step; }
  };

  /**
   * @brief The modes of a case's structure.
   * @param[in] p, c        as for make_case_structure()
   * @param[in] shapes_path solid models only: when not empty, the mode shapes on the mesh are
   *                        written as `<shapes_path>.h5` + `<shapes_path>.xdmf` (ParaView)
   * @throws std::invalid_argument naming the entry for invalid input
   */
  CaseModes describe_case_modes(const coupling::CaseParameters& p, const fem::StructureInputs& c,
                                const std::string& shapes_path = {});
} // namespace pdamp
