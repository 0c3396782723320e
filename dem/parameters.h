#pragma once
/**
 * @file parameters.h
 * @brief Plain parameter structs of the DEM module (sections `particles`, `material`, `impact`,
 * `shake` of the case file; names as in docs/design.md section 6).
 *
 * `dem` cannot see deal.II, so the parameter-file glue lives in apps/parameter_file.cc. Every
 * struct has a `validate()` that throws std::invalid_argument naming the entry and the value; the
 * glue checks ranges with bounded patterns first, `validate()` checks what a pattern cannot
 * (relations between entries). Defaults are the paper's scene (Olson 2003, section 3).
 */
#include <string>

namespace pdamp::dem
{
  /** @brief Section `particles`: the fill. */
  struct ParticlesParameters
  {
    unsigned int count    = 64;       ///< number of spheres [-]
    double       diameter = 1.59e-3;  ///< sphere diameter [m]
    unsigned int seed     = 1;        ///< seed of the random initial placement [-]
    std::string  start_file;          ///< LAMMPS data file with start positions; empty: random fill
    bool         rigid = false;       ///< the fill's mass as a rigid mass at the cavity centre (the paper's added-mass case)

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
    std::string contact_law     = "olson";  ///< `olson` (eqs. 11-13) or `hertz-mindlin` (peers' law)
    double      youngs_modulus  = 206.8e9;  ///< elastic modulus of `hertz-mindlin` [Pa] (the peers' value)
    double      restitution     = 0.8;      ///< Tsuji restitution coefficient of `hertz-mindlin` [-]
    /** Stiffness of the particle-wall contact: `rigid` (docs/design.md section 2:
     *  E* = E/(1-nu^2), G* = G/(2-nu), R* = R) or `pair` (the walls use the particle-particle E*
     *  and G*, as the peers' LAMMPS/LIGGGHTS decks do by passing the pair coefficients to their
     *  walls). */
    std::string wall_stiffness  = "rigid";
    /** Load increment of `olson` (olson_normal.h): `midpoint` (the paper's eqs. 11-12 as
     *  printed) or `exact` (the step's integral of alpha^(1/2) d(alpha): Hertz-exact at E1 = 0). */
    std::string olson_increment = "midpoint";

    void validate() const;
  };

  /** @brief Section `impact`: one sphere against a wall or an identical sphere. */
  struct ImpactParameters
  {
    std::string target    = "wall"; ///< `wall` or `sphere`
    double      speed     = 0.2;    ///< approach speed of each sphere [m/s]
    double      angle_deg = 0.0;    ///< angle of incidence from the normal [deg]
    double      spin      = 0.0;    ///< initial spin about the axis normal to the plane of incidence [rad/s]

    void validate() const;
  };

  /** @brief Section `shake`: the cavity on a prescribed vertical motion z(t). */
  struct ShakeParameters
  {
    std::string form      = "sin";       ///< `sin`: z = A sin(wt); `one-minus-cos`: z = A (1 - cos wt) (peers' decks)
    double      amplitude = 7.765319e-4; ///< A [m]; default gives 5 g at 40 Hz, as the peers' scene
    double      frequency = 40.0;        ///< [Hz]
    double      duration  = 0.1;         ///< shaking time after settling [s]
    double      window    = 0.1;         ///< averaging window at the end of the run [s]
    double      sample_interval   = 1e-4; ///< time between samples of the series written with -o [s]
    double      snapshot_interval = 1e-3; ///< time between particle snapshots written with -o; 0: none [s]

    void validate() const;
  };
} // namespace pdamp::dem
