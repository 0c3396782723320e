#pragma once
/**
 * @file solid_model.h
 * @brief The solid of a case (mesh, matrices, stinger) and its modes: frequencies, classes,
 * and the projections a modal reduction needs (ModalData), as beam_model.h does for the EB
 * beam.
 *
 * Drive: a z force at the stinger, on the bottom face's centreline at x = drive/location
 * (a shaker under the beam), scaled by phi_c1 / phi_s1 so that the first-mode modal force is
 * that of the tip-equivalent force at the cavity (structure.h). Damping: beam/damping_ratio on
 * every mode (beam_model.h gives the reasons).
 *
 * Mass: the modal analysis of `solid-modal` uses the consistent mass (Gauss quadrature; its
 * frequencies converge from above), the full explicit `solid` the lumped one (Gauss-Lobatto)
 * and its own modes; both converge to the same limit.
 */
#include "fem/modal_data.h"
#include "fem/solid/mode_classification.h"
#include "fem/solid/solid_discretization.h"
#include "fem/solid/solid_explicit_structure.h"
#include "fem/structure_factory.h"

#include <string>
#include <vector>

namespace pdamp::fem
{
  /** @brief Which mass matrix a modal analysis uses. */
  enum class SolidMass
  {
    consistent, ///< Gauss quadrature
    lumped      ///< Gauss-Lobatto quadrature (the explicit model's)
  };

  /** @brief The lowest modes of the solid. */
  struct SolidModes
  {
    SolidMass                       mass = SolidMass::consistent; ///< mass matrix used
    Eigen::MatrixXd                 shapes;  ///< reduced unknowns x modes, phi^T M phi = 1
    std::vector<ModeClassification> classes; ///< per mode
    ModalData                       data;    ///< all modes, model `solid`
    double                          drive_scale   = 0.0; ///< phi_c1 / phi_s1 [-]
    double                          solve_seconds = 0.0; ///< SLEPc wall time [s]

    /** @brief Indices of the kept modes (ascending); std::invalid_argument if fewer exist. */
    std::vector<unsigned int> selection(SolidModeSelection which, unsigned int k) const;
    /** @brief ModalData of the kept modes. */
    ModalData selected(SolidModeSelection which, unsigned int k) const;
  };

  /** @brief The solid of a case with its stinger load. */
  class SolidModel
  {
  public:
    /**
     * @param[in] c     case: beam, cavity, added mass, structure (modes), drive location
     * @param[in] solid mesh and element options
     */
    SolidModel(const StructureInputs& c, const SolidParameters& solid);

    /** @brief Mesh and matrices. */
    const SolidDiscretization& discretization() const { return disc_; }
    /** @brief The case. */
    const StructureInputs& structure_inputs() const { return case_; }
    /** @brief Reduced load of a unit z force at the stinger [-]. */
    const Eigen::VectorXd& stinger_load() const { return stinger_; }

    /**
     * @brief The n lowest modes with SLEPc, sign fixed as solve_eigenmodes() does (cavity z
     * displacement positive, else the largest entry), classified and projected.
     * @param[in] mass consistent or lumped
     * @param[in] n    modes, at least 1 [-]
     * @throws std::invalid_argument when the stinger sits at a node of mode 1
     */
    SolidModes modes(SolidMass mass, unsigned int n) const;

    /**
     * @brief The lowest modes that contain k of the selected kind (more are computed until
     * they do, up to all unknowns).
     */
    SolidModes modes_for(SolidMass mass, SolidModeSelection which, unsigned int k) const;

    /**
     * @brief The explicit full model's matrices, drive and damping from lumped-mass modes.
     * @param[in] lumped_modes modes(SolidMass::lumped, n): the damped modes and drive scale
     */
    SolidExplicitSetup explicit_setup(const SolidModes& lumped_modes) const;

  private:
    StructureInputs       case_;
    SolidDiscretization disc_;
    Eigen::VectorXd     stinger_;
  };
} // namespace pdamp::fem
