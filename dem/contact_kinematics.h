#pragma once
/**
 * @file contact_kinematics.h
 * @brief What a contact law sees of one contact (docs/code-structure.md section 2), what it
 * returns, and the effective moduli of the two contact kinds (docs/design.md section 2).
 */
#include "core/constants.h"
#include "dem/parameters.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pdamp::dem
{
  /**
   * @brief a x b written out in scalars. Eigen's cross() builds its result through memory here,
   * and reading it back as one 16-byte load stalls store forwarding in the contact loops.
   */
  inline Eigen::Vector3d cross3(const Eigen::Vector3d& a, const Eigen::Vector3d& b) noexcept
  {
    const double x = a.y() * b.z() - a.z() * b.y();
    const double y = a.z() * b.x() - a.x() * b.z();
    const double z = a.x() * b.y() - a.y() * b.x();
    return Eigen::Vector3d(x, y, z);
  }

  /** @brief Scalar triple product (a x b) . c, in scalars (see cross3). */
  inline double triple(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) noexcept
  {
    return (a.y() * b.z() - a.z() * b.y()) * c.x() + (a.z() * b.x() - a.x() * b.z()) * c.y() +
           (a.x() * b.y() - a.y() * b.x()) * c.z();
  }

  /** @brief Particle-particle or particle-wall: selects the effective moduli of a law. */
  enum class ContactKind
  {
    particle_particle, ///< two identical-material spheres
    particle_wall      ///< sphere on a flat cavity face
  };

  /**
   * @brief Kinematics of one touching contact at the force evaluation of a step (positions at
   * t + dt, velocities at t + dt/2, as velocity-Verlet evaluates forces).
   *
   * Vectors are in one frame: world for particle-particle contacts, cavity for particle-wall
   * contacts (so wall springs are kept in the cavity frame, docs/code-structure.md section 3).
   */
  struct PairKinematics
  {
    double          overlap;      ///< alpha = R_i + R_j - d_ij (eq. 1), > 0 [m]
    double          v_n;          ///< relative normal velocity (v_i - v_j).n, < 0 approaching [m/s]
    double          R_star;       ///< R_i R_j/(R_i + R_j); R_i for a wall [m]
    double          m_star;       ///< m_i m_j/(m_i + m_j); m_i for a wall [kg]
    Eigen::Vector3d normal;       ///< unit normal from j (or the wall) to i [-]
    Eigen::Vector3d v_t;          ///< relative tangential velocity of the contact points, spin included [m/s]
  };

  /** @brief Normal part of a contact force, and the damping coefficient a tangential law may reuse. */
  struct NormalForce
  {
    double force;   ///< on i along `normal`, > 0 repulsive [N]
    double damping; ///< normal damping coefficient eta_n [N s/m] (0 for laws without one)
  };

  /** @brief Force on particle i (the other body gets the opposite). */
  struct ContactForce
  {
    double          normal;     ///< along PairKinematics::normal [N]
    Eigen::Vector3d tangential; ///< in the tangent plane, frame of the kinematics [N]
  };

  /** @brief Effective elastic constants of one contact kind. */
  struct EffectiveModuli
  {
    double E_scale; ///< E* / E: 1/(2(1-nu^2)) for identical spheres, 1/(1-nu^2) for a rigid wall [-]
    double G_star;  ///< effective shear modulus G* for the elastic modulus `youngs_modulus` [Pa]
  };

  /**
   * @brief E* / E and G* (docs/design.md section 2): 1/E* = sum (1-nu^2)/E, 1/G* = sum (2-nu)/G,
   * G = E/(2(1+nu)); a rigid wall contributes nothing. MaterialParameters::wall_stiffness = WallStiffness::pair
   * gives walls the particle-particle values (the peers' decks).
   * @param[in] m    material
   * @param[in] kind contact kind
   */
  inline EffectiveModuli effective_moduli(const MaterialParameters& m, ContactKind kind)
  {
    const bool   rigid_wall = kind == ContactKind::particle_wall && m.wall_stiffness == WallStiffness::rigid;
    const double bodies     = rigid_wall ? 1.0 : 2.0;
    const double G          = m.youngs_modulus / (2.0 * (1.0 + m.poisson));
    return {1.0 / (bodies * (1.0 - m.poisson * m.poisson)), G / (bodies * (2.0 - m.poisson))};
  }

  /**
   * @brief Elastic Hertz impact with F = 4/3 E* sqrt(R*) alpha^(3/2): maximum overlap
   * alpha_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) [m].
   */
  double hertz_max_overlap(double E_star, double R_star, double m_star, double speed);

  /** @brief Elastic Hertz impact: contact time 2 (alpha_max/v) int_0^1 (1-x^(5/2))^(-1/2) dx [s]. */
  double hertz_contact_time(double E_star, double R_star, double m_star, double speed);
} // namespace pdamp::dem
