#pragma once
/**
 * @file parameters.h
 * @brief Plain parameter structs of the structure models (sections `beam`, `cavity`, `structure`,
 * `solid`; names as in docs/design.md section 6). Defaults: the paper's scene (docs/design.md
 * section 1).
 *
 * The cavity section lives here because the cavity is, for the structure, a rigid body bolted to
 * the beam's top face at the tip; the DEM side only receives its inside dimensions.
 */
#include "core/named_options.h"
#include "core/scene_defaults.h"
#include "fem/structure_model.h"

#include <array>

#include <string>

namespace pdamp::fem
{
  /** @brief `beam/mass_matrix`: how the Euler-Bernoulli beam's mass is discretised. */
  enum class MassMatrix
  {
    consistent, ///< M_e of the cubic shape functions
    lumped      ///< HRZ diagonal (larger stable step)
  };
  /** @brief Keywords of MassMatrix (core/named_options.h). */
  constexpr std::array<NamedOption<MassMatrix>, 2> option_names(MassMatrix)
  {
    return {{{MassMatrix::consistent, "consistent"}, {MassMatrix::lumped, "lumped"}}};
  }

  /** @brief `cavity/rotation`: whether the fill's cavity turns with the structure. */
  enum class CavityRotation
  {
    follow, ///< the cavity moves as the structure's attachment: translation and rotation
    none    ///< translation only; the fill's moment is not applied (lumped vs continuum studies)
  };
  /** @brief Keywords of CavityRotation. */
  constexpr std::array<NamedOption<CavityRotation>, 2> option_names(CavityRotation)
  {
    return {{{CavityRotation::follow, "follow"}, {CavityRotation::none, "none"}}};
  }

  /** @brief `structure/mode_selection`: which modes a solid modal reduction keeps. */
  enum class SolidModeSelection
  {
    first,           ///< the lowest K modes of any class (default, as `eb-modal`)
    vertical_bending ///< the lowest K vertical-bending modes (no torsion or lateral motion)
  };
  /** @brief Keywords of SolidModeSelection. */
  constexpr std::array<NamedOption<SolidModeSelection>, 2> option_names(SolidModeSelection)
  {
    return {{{SolidModeSelection::first, "first"}, {SolidModeSelection::vertical_bending, "vertical-bending"}}};
  }

  /** @brief Section `beam`: the aluminium cantilever (6061-T6 values assumed, docs/design.md
   * section 1). */
  struct BeamParameters
  {
    double       length         = 0.3048;  ///< L [m]
    double       width          = 0.0381;  ///< b [m]
    double       thickness      = 4.45e-3; ///< h [m]
    double       youngs_modulus = 68.9e9;  ///< E [Pa]
    double       poisson        = 0.33;    ///< nu [-] (solid model only)
    double       density        = 2700.0;  ///< rho [kg/m^3]
    double       damping_ratio  = 0.002;   ///< modal damping ratio of mode 1 [-] (loss factor 0.004)
    unsigned int elements       = 20;      ///< Euler-Bernoulli elements [-]
    MassMatrix   mass_matrix    = MassMatrix::consistent; ///< EB beam mass (pdamp's addition)

    void validate() const;
  };

  /** @brief Section `cavity`: the rigid box at the free end (inside dimensions; docs/design.md
   * section 1). */
  struct CavityParameters
  {
    double length  = scene_defaults::cavity_length;  ///< inside length along the beam, x [m]
    double width   = scene_defaults::cavity_width;   ///< inside width across the beam, y [m]
    double height  = scene_defaults::cavity_height;  ///< inside height, z = vibration direction [m]
    double mass    = 2.0e-3;   ///< empty cavity mass [kg] (assumed)
    double offset  = 6.325e-3; ///< inside centre above the beam's top face [m] (1.6 mm floor + height/2)
    double setback = 5.0e-3;   ///< inside centre's distance from the free end, along x [m] (pdamp's addition)
    CavityRotation rotation = CavityRotation::follow; ///< whether the cavity turns with the structure

    void validate() const;
  };

  /** @brief Section `structure`: which structure model carries the cavity. */
  struct StructureParameters
  {
    StructureModel model = StructureModel::lumped; ///< the table of fem/structure_model.h
    unsigned int modes = 4;        ///< modes kept by the modal models, K [-]; unused when modes_auto
    /// `structure/modes = auto`: at each drive frequency the fewest modes whose truncation error
    /// (the drive's tip receptance and the cavity's own receptance to the fill's force and
    /// moment, fem/modal_truncation.h) is within modes_tolerance
    bool         modes_auto = false;
    /// relative to the point's damped tip amplitude [-]. 1e-3: the default steady/tolerance, so
    /// that what the truncation leaves out is below what the amplitude is measured to
    double       modes_tolerance = 1e-3;
    /// which K modes `solid-modal` keeps: `first` (the lowest K of any class) or
    /// `vertical-bending` (the lowest K vertical-bending modes); the beam models have only
    /// vertical bending, where the two are the same (pdamp's addition)
    SolidModeSelection mode_selection = SolidModeSelection::first;

    void validate() const;
  };

  /** @brief Section `solid`: the deal.II solid model. */
  struct SolidParameters
  {
    unsigned int refinement = 1;  ///< global refinements of the generated bar mesh [-]
    unsigned int degree     = 2;  ///< polynomial degree of the elements [-] (Q1 locks in bending)
    std::string  mesh_file;       ///< mesh in meshes/ to read instead of generating one; empty: generate

    void validate() const;
  };
} // namespace pdamp::fem
