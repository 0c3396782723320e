#pragma once
/**
 * @file parameters.h
 * @brief Plain parameter structs of the DEM module (sections `particles`, `material`, `impact`,
 * `shake` of the case file; names as in docs/design.md section 6).
 *
 * `dem` cannot see deal.II, so the parameter-file glue lives in apps/setup/parameter_file.cc. Every
 * struct has a `validate()` that throws std::invalid_argument naming the entry and the value; the
 * glue checks ranges with bounded patterns first, `validate()` checks what a pattern cannot
 * (relations between entries). Defaults are the paper's scene (Olson 2003, section 3).
 */
#include "core/named_options.h"

#include <array>
#include <string>

namespace pdamp::dem
{
  /** @brief `material/wall_stiffness`: the particle-wall contact's moduli (docs/design.md
   * section 2). */
  enum class WallStiffness
  {
    rigid, ///< a rigid flat wall: E* = E/(1-nu^2), G* = G/(2-nu), R* = R
    pair   ///< the particle-particle E* and G*, as the peers' LAMMPS/LIGGGHTS decks give walls
  };
  /** @brief Keywords of WallStiffness (core/named_options.h). */
  constexpr std::array<NamedOption<WallStiffness>, 2> option_names(WallStiffness)
  {
    return {{{WallStiffness::rigid, "rigid"}, {WallStiffness::pair, "pair"}}};
  }

  /** @brief `material/olson_increment`: how the `olson` law evaluates eqs. 11-12's load
   * increment alpha^(1/2) alpha-dot dt (olson_normal.h). */
  enum class OlsonIncrement
  {
    midpoint, ///< the paper's eqs. 11-12 as printed (midpoint overlap)
    exact     ///< the step's integral of alpha^(1/2) d(alpha): Hertz-exact at E1 = 0
  };
  /** @brief Keywords of OlsonIncrement. */
  constexpr std::array<NamedOption<OlsonIncrement>, 2> option_names(OlsonIncrement)
  {
    return {{{OlsonIncrement::midpoint, "midpoint"}, {OlsonIncrement::exact, "exact"}}};
  }

  /** @brief `material/damping`: how `hertz-mindlin`'s normal damping follows from
   * material/restitution (dem/hertz_tsuji_normal.h). */
  enum class NormalDamping
  {
    tsuji,      ///< Tsuji et al.'s fit alpha(e), as LAMMPS' `damping tsuji`: e = 0.8 gives 0.853 (the peers' decks)
    restitution ///< alpha solved for the restitution itself: an impact rebounds at material/restitution
  };
  /** @brief Keywords of NormalDamping. */
  constexpr std::array<NamedOption<NormalDamping>, 2> option_names(NormalDamping)
  {
    return {{{NormalDamping::tsuji, "tsuji"}, {NormalDamping::restitution, "restitution"}}};
  }

  /** @brief `impact/target`. */
  enum class ImpactTarget
  {
    wall,  ///< the cavity floor
    sphere ///< an identical sphere, approaching at the same speed
  };
  /** @brief Keywords of ImpactTarget. */
  constexpr std::array<NamedOption<ImpactTarget>, 2> option_names(ImpactTarget)
  {
    return {{{ImpactTarget::wall, "wall"}, {ImpactTarget::sphere, "sphere"}}};
  }

  /** @brief `shake/form`: the prescribed cavity motion z(t). */
  enum class ShakeForm
  {
    sin,          ///< z = A sin(wt)
    one_minus_cos ///< z = A (1 - cos wt) (the peers' decks: starts at rest)
  };
  /** @brief Keywords of ShakeForm. */
  constexpr std::array<NamedOption<ShakeForm>, 2> option_names(ShakeForm)
  {
    return {{{ShakeForm::sin, "sin"}, {ShakeForm::one_minus_cos, "one-minus-cos"}}};
  }

  /** @brief `particles/model`: how a point carries the fill. */
  enum class FillModel
  {
    dem,   ///< every sphere simulated
    rigid, ///< the fill's mass as a rigid body at the cavity centre (the paper's added-mass case)
    /// rigid where the largest cavity acceleration the point's start can reach, predicted with
    /// the fill rigid, is below particles/rigid_below (and the fill is not bouncing on from the
    /// point before, nor thrown), dem elsewhere
    automatic
  };
  /** @brief Keywords of FillModel. */
  constexpr std::array<NamedOption<FillModel>, 3> option_names(FillModel)
  {
    return {{{FillModel::dem, "dem"}, {FillModel::rigid, "rigid"}, {FillModel::automatic, "auto"}}};
  }

  /** @brief Section `particles`: the fill. */
  struct ParticlesParameters
  {
    unsigned int count    = 64;       ///< number of spheres [-]
    double       diameter = 1.59e-3;  ///< sphere diameter [m]
    unsigned int seed     = 1;        ///< seed of the random initial placement [-]
    std::string  start_file;          ///< LAMMPS data file with start positions; empty: random fill
    FillModel    model = FillModel::automatic; ///< how a point carries the fill
    /// cavity acceleration / g that a point's start must stay below for `auto` to take the rigid
    /// fill [-]: the predicted steady level for the steady start and after a rigid point, about
    /// twice it from rest (a start transient beats up to twice the steady amplitude), after a
    /// simulated fill that rode along the level plus the free response of the step from its
    /// frequency (coupling/start_reach.h). 0.9: from the steady start every fill rides along up to 0.95 g and differs
    /// from the rigid one by <= 0.1 % +- 0.3 % there; the floor's corners move 2 % more than the
    /// cavity centre with its rotation (docs/rigid-fill).
    double       rigid_below = 0.9;
    /// neighbour skin / largest diameter (StepperOptions::skin_fraction): speed only, the
    /// contacts found are the same (docs/speed-accuracy, chart (d)) [-]
    double       skin = 0.025;

    void validate() const;
  };

  /** @brief Section `material`: one material for all spheres (paper, section 3). */
  struct MaterialParameters
  {
    double      density         = 7900.0;   ///< [kg/m^3] (stainless steel, assumed)
    double      poisson         = 0.30;     ///< [-] (assumed)
    double      E0              = 189.6e9;  ///< long-time modulus of Psi(t) = E0 + E1 exp(-t/tau1) [Pa] (eq. 6)
    double      E1              = 34.5e9;   ///< relaxing modulus [Pa] (eq. 6)
    double      tau1            = 2.0e-6;   ///< relaxation time [s] (eq. 6)
    double      friction        = 0.30;     ///< Coulomb coefficient, particle-particle and particle-wall [-] (eq. 13)
    /** A name of the contact-law registry (contact_law_registry.h): `olson` (eqs. 11-13) or
     *  `hertz-mindlin` (peers' law); validate() looks it up there. */
    std::string contact_law     = "olson";
    double      youngs_modulus  = 206.8e9;  ///< elastic modulus of `hertz-mindlin` [Pa] (the peers' value)
    double      restitution     = 0.8;      ///< restitution coefficient of `hertz-mindlin` [-]
    NormalDamping damping       = NormalDamping::tsuji; ///< how `hertz-mindlin`'s damping follows from it
    WallStiffness  wall_stiffness  = WallStiffness::rigid;     ///< particle-wall moduli
    OlsonIncrement olson_increment = OlsonIncrement::midpoint; ///< load increment of `olson`

    void validate() const;
  };

  /** @brief Section `impact`: one sphere against a wall or an identical sphere. */
  struct ImpactParameters
  {
    ImpactTarget target   = ImpactTarget::wall; ///< what the sphere hits
    double      speed     = 0.2;    ///< approach speed of each sphere [m/s]
    double      angle_deg = 0.0;    ///< angle of incidence from the normal [deg]
    double      spin      = 0.0;    ///< initial spin about the axis normal to the plane of incidence [rad/s]

    void validate() const;
  };

  /** @brief Section `shake`: the cavity on a prescribed vertical motion z(t). */
  struct ShakeParameters
  {
    ShakeForm   form      = ShakeForm::sin; ///< z(t)
    double      amplitude = 7.765319e-4; ///< A [m]; default gives 5 g at 40 Hz, as the peers' scene
    double      frequency = 40.0;        ///< [Hz]
    double      duration  = 0.1;         ///< shaking time after settling [s]
    double      window    = 0.1;         ///< averaging window at the end of the run [s]
    double      sample_interval   = 1e-4; ///< time between samples of the series written with -o [s]
    double      snapshot_interval = 1e-3; ///< time between particle snapshots written with -o; 0: none [s]

    void validate() const;
  };
} // namespace pdamp::dem
