#pragma once
/**
 * @file solid_factory.h
 * @brief Entry points of the deal.II solid for the program (`structure/model = solid |
 * solid-modal`): the steppable structure, the summary `pdamp modes` prints, and the mode
 * shapes as HDF5 + XDMF for ParaView.
 *
 * `solid`: the full mesh stepped explicitly with the lumped mass (solid_explicit_structure.h);
 * its stable step is far below the DEM step (tens of nanoseconds on the default mesh), so it
 * serves verification and the stability study. `solid-modal`: the modal reduction
 * (modal_reduction.h) of the consistent-mass modes, by default the first structure/modes
 * modes of any class (the cavity also sees the torsion and lateral modes the particles can
 * excite; the same choice as `eb-modal`), or the first K vertical-bending modes.
 *
 * PETSc/SLEPc must be initialised (dealii::Utilities::MPI::MPI_InitFinalize).
 */
#include "fem/parameters.h"
#include "fem/solid/mode_classification.h"
#include "fem/solid/solid_discretization.h"
#include "fem/solid/solid_model.h"
#include "fem/structure.h"
#include "fem/structure_factory.h"

#include <memory>
#include <string>
#include <vector>

namespace pdamp::fem
{
  /** @brief Modes damped in the full explicit model: max(structure/modes, this) [-]. */
  inline constexpr unsigned int solid_damped_modes = 12;

  /**
   * @brief The case's solid model as a Structure.
   * @param[in] c     case; c.structure.model must be `solid` or `solid-modal`
   * @param[in] solid mesh and element options
   * @param[in] which modes kept by `solid-modal`
   * @throws std::invalid_argument for another model or invalid parameters
   */
  std::unique_ptr<Structure> make_solid_structure(const StructureInputs&   c,
                                                  const SolidParameters& solid,
                                                  SolidModeSelection which = SolidModeSelection::first);

  /**
   * @brief The reference of `structure/modes = auto` for `solid-modal` (fem/modal_truncation.h):
   * the first solid_reference_modes_count(which) modes of the selection, consistent mass, solved once.
   * The solid has as many modes as unknowns, and no choice needs them all: 40 of any class reach
   * 20.5 kHz on the default mesh (16 vertical-bending ones beyond that), where a mode's static
   * share of the 38 Hz tip receptance is (38 / 20500)^2 = 3e-6 of the first's. A K chosen in the
   * upper half of the reference is refused (coupling/case_structure.h): the modes beyond it
   * would be too few to stand for the rest.
   */
  ModalData solid_reference_modes(const StructureInputs& c, const SolidParameters& solid, SolidModeSelection which);

  /** @brief How many modes solid_reference_modes() holds for a selection [-]. */
  constexpr unsigned int solid_reference_modes_count(const SolidModeSelection which)
  {
    return which == SolidModeSelection::first ? 40u : 16u;
  }

  /** @brief What `pdamp modes` reports for a solid case. */
  struct SolidModesReport
  {
    StructureModel model; ///< `solid` or `solid-modal`
    /** @brief The reported modes (structure/modes of them, or the selection of
     * `solid-modal`): frequencies, modal and effective masses, projections. */
    ModalData                       modes;
    std::vector<ModeClassification> classes;      ///< class and order of each reported mode
    std::vector<unsigned int>       mode_numbers; ///< 1-based position in the solid's spectrum
    std::string                     mass;         ///< `consistent` or `lumped` modal mass
    /** @brief Largest step of the model as stepped: 2/omega_max of the full mesh (`solid`) or
     * 2/omega_K (`solid-modal`) [s]. */
    double stable_step = 0.0;
    /** @brief 2/omega_max of the full explicit mesh with the lumped mass, either model [s]. */
    double explicit_stable_step = 0.0;
    unsigned int   power_iterations = 0; ///< iterations for omega_max [-]
    SolidMeshStats mesh;                 ///< cells, dofs, unknowns, assembly time
    double         solve_seconds = 0.0;  ///< SLEPc wall time [s]
    double         drive_scale   = 0.0;  ///< stinger force per tip-equivalent force [-]
  };

  /**
   * @brief The solid's modes for `pdamp modes`.
   * @param[in] c     case (`solid` or `solid-modal`)
   * @param[in] solid mesh and element options
   * @param[in] which selection for `solid-modal`
   */
  SolidModesReport describe_solid_modes(const StructureInputs&   c,
                                        const SolidParameters& solid,
                                        SolidModeSelection     which = SolidModeSelection::first);

  /**
   * @brief describe_solid_modes() and the reported mode shapes on the mesh as
   * `<path>.h5` + `<path>.xdmf` (datasets `mode_01`, ..., `frequencies_hz`; attributes
   * `mode_01_class`, ...); ParaView opens the .xdmf.
   * @param[in] path_without_extension output name; its directory must exist
   * @return the report
   */
  SolidModesReport write_solid_modes(const std::string&     path_without_extension,
                                     const StructureInputs&   c,
                                     const SolidParameters& solid,
                                     SolidModeSelection     which = SolidModeSelection::first);
} // namespace pdamp::fem
