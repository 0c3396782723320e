#pragma once
/**
 * @file structure_builder.h
 * @brief The structure of a case for any `structure/model`: the Eigen models (`lumped`, `eb`,
 * `eb-modal`) from fem/structure_factory.h, the deal.II solid (`solid`, `solid-modal`) from
 * fem/solid/solid_factory.h with the `solid` section. The solid needs PETSc and SLEPc, so MPI is
 * started here, and only here, when a solid model is asked for (apps/session/mpi_session.h).
 *
 * deal.II-free: the solid library's headers are plain Eigen.
 */
#include "apps/setup/case_parameters.h"
#include "fem/solid/solid_factory.h"
#include "fem/structure.h"
#include "fem/structure_factory.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pdamp
{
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
   * bending plane, half the inside length-height diagonal. Zero without a simulated fill (an
   * empty cavity, or `particles/rigid`, whose mass is in the structure's modes).
   */
  fem::FillLoad fill_load(const CaseParameters& p);

  /**
   * @brief Resolve `structure/modes = auto` in c: fem::choose_case_modes at each frequency, the
   * largest K kept (one frequency: that point's own K; several: the K that serves them all, for
   * `pdamp modes` over a band and for a continued sweep's branch, whose points share one state),
   * with the largest truncation error of that K over them. A fixed K, or any K of a model that
   * steps all its unknowns (lumped, eb, solid), is returned as it is, with a NaN truncation error
   * (not computed).
   * @throws std::invalid_argument for auto on a model it is not chosen for, or no frequency
   */
  fem::ModeChoice resolve_modes(fem::StructureInputs& c, const std::vector<double>& frequencies,
                                const fem::FillLoad& fill);

  /** @brief Whether `structure/model` names a deal.II solid model (`solid`, `solid-modal`). */
  bool is_solid_model(fem::StructureModel model);

  /**
   * @brief The steppable structure of a case.
   * @param[in] p the case (its `solid` section is read for the solid models)
   * @param[in] c the structure inputs derived from p (structure_inputs(), plus any added mass)
   * @throws std::invalid_argument naming the entry for invalid input
   */
  std::unique_ptr<fem::Structure> make_case_structure(const CaseParameters& p, const fem::StructureInputs& c);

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
  CaseModes describe_case_modes(const CaseParameters& p, const fem::StructureInputs& c,
                                const std::string& shapes_path = {});
} // namespace pdamp
