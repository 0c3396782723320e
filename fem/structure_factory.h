#pragma once
/**
 * @file structure_factory.h
 * @brief From case parameters to a structure model (`structure/model` = `lumped`, `eb`,
 * `eb-modal`) and to the modal summary that `pdamp modes` prints. The deal.II models
 * (`solid`, `solid-modal`) are built by their own library and are refused here.
 */
#include "fem/linear_system.h"
#include "fem/modal_data.h"
#include "fem/modal_truncation.h"
#include "fem/parameters.h"
#include "fem/structure.h"

#include <Eigen/Core>

#include <memory>
#include <string>

namespace pdamp::fem
{
  /** @brief Everything that defines an Eigen structure model of a case. */
  struct StructureInputs
  {
    BeamParameters      beam;      ///< section `beam` (also `mass_matrix`)
    CavityParameters    cavity;    ///< section `cavity` (the empty cavity's mass)
    StructureParameters structure; ///< section `structure`: model and modes K
    /** @brief Rigid mass carried at the cavity centre, e.g. the fill's mass for the paper's
     * "added mass" case (docs/design.md section 1); 0 when particles are simulated [kg]. */
    double added_mass = 0.0;
    double drive_location = 0.0254; ///< stinger x_s from the root (`drive/location`) [m]
  };

  /** @brief The same structure with nothing added at the cavity: what a simulated fill acts on. */
  inline StructureInputs without_added_mass(StructureInputs c)
  {
    c.added_mass = 0.0;
    return c;
  }

  /**
   * @brief The LinearSystem of the case's model. `lumped`: m_eq, k_eq from mode 1 of the EB beam
   * with the empty cavity (beam/elements elements); `eb`: the beam itself; `eb-modal`: its first
   * structure/modes modes. An added mass is the tip body's on `eb` and is carried through the
   * attachment on the reduced models (fem/carried_body.h): m_eq + m, the empty beam's modes
   * with A^T D A; both are the same body.
   * @throws std::invalid_argument for invalid parameters, a deal.II model, or K > 2 N
   */
  LinearSystem build_system(const StructureInputs& c);

  /** @brief build_system() as a steppable Structure (a LinearStructure). */
  std::unique_ptr<Structure> make_structure(const StructureInputs& c);

  /**
   * @brief `structure/modes = auto` for `eb-modal`: at each drive frequency the fewest leading
   * modes of the case's EB beam whose truncation error (fem/modal_truncation.h: the drive's tip
   * receptance and the cavity's own receptance to the fill's force and moment) is within
   * structure/modes_tolerance, against all its 2 x beam/elements modes; the largest of those K
   * and the largest error it leaves at any of the frequencies (one frequency: its own K).
   * @param[in] c           the case's structure (an added mass is treated as `fill` is)
   * @param[in] frequencies drive frequencies [Hz], at least one
   * @param[in] fill        the simulated fill's load (zero for none or a rigid fill)
   * @throws std::invalid_argument for another model, no frequency or one not positive
   */
  ModeChoice choose_case_modes(const StructureInputs& c, const std::vector<double>& frequencies,
                               const FillLoad& fill);

  /** @brief Refuses `structure/modes = auto` for a model it is not chosen for.
   * @throws std::invalid_argument naming structure/modes */
  void require_modes_auto(StructureModel model);

  /** @brief Every mode of the case's EB beam, 2 x beam/elements: the reference of its truncation
   * error. @throws std::invalid_argument for a deal.II model */
  ModalData reference_modes(const StructureInputs& c);


  /** @brief What `pdamp modes` reports for a case. */
  struct ModesReport
  {
    StructureModel model;    ///< one of the Eigen models (fem/structure_model.h)
    ModalData   modes;       ///< frequencies, masses, projections (modal_data.h)
    double      stable_step; ///< 2 / omega_max of the model as stepped [s]
    /** @brief Node x coordinates [m], root included (lumped: the cavity centre only). */
    Eigen::VectorXd node_coordinates;
    /** @brief z deflection at the nodes of each mass-normalised mode, nodes x modes [m/(sqrt(kg) m)]. */
    Eigen::MatrixXd node_translation;
    /** @brief Slope dw/dx at the nodes of each mode, nodes x modes [rad/(sqrt(kg) m)]. */
    Eigen::MatrixXd node_rotation;
  };

  /**
   * @brief The first structure/modes modes of the case's model (all it has if fewer: 1 for
   * `lumped`, 2N for `eb`, K for `eb-modal`), with shapes at the EB nodes.
   */
  ModesReport describe_modes(const StructureInputs& c);
} // namespace pdamp::fem
