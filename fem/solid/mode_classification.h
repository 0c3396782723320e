#pragma once
/**
 * @file mode_classification.h
 * @brief Names a solid mode shape after the beam motion it resembles (vertical bending,
 * lateral bending, torsion, axial, other) from its kinetic energy.
 *
 * Method: the nodes are grouped into cross-sections (planes of equal x; both meshes of the
 * model are structured, so every plane spans the section). In each section the nodal
 * displacement is fitted, weighted by the lumped nodal mass, with the rigid motion of the
 * section, u_x = a_0 + a_1 y + a_2 z, u_y = b_0 - t z, u_z = c_0 + t y (y, z from the
 * section's centroid; a_1, a_2 the bending rotations, t the twist). The kinetic energy of the
 * mode splits into its parts: vertical bending (c_0 and a_2 z), lateral bending (b_0 and
 * a_1 y), torsion (t), axial (a_0) and the rest, the deformation of the section itself
 * (plate-like width modes), called other. The largest share names the mode; modes of a class
 * are numbered in ascending frequency.
 */
#include <Eigen/Core>

#include <string>
#include <vector>

namespace pdamp::fem
{
  /** @brief Beam-like families of a solid mode. */
  enum class ModeClass
  {
    vertical_bending, ///< z deflection of the sections (the paper's modes)
    lateral_bending,  ///< y deflection
    torsion,          ///< twist about x
    axial,            ///< x stretching
    other             ///< section deformation (plate modes)
  };

  /** @brief `vertical bending`, `lateral bending`, `torsion`, `axial`, `other`. */
  std::string to_string(ModeClass c);

  /** @brief Kinetic-energy fractions of one mode, summing to 1 [-]. */
  struct ModeShares
  {
    double vertical = 0.0; ///< vertical bending
    double lateral  = 0.0; ///< lateral bending
    double torsion  = 0.0; ///< torsion
    double axial    = 0.0; ///< axial
    double other    = 0.0; ///< section deformation
  };

  /** @brief Class, order within the class and shares of a mode. */
  struct ModeClassification
  {
    ModeClass    kind  = ModeClass::other; ///< largest share
    unsigned int order = 0;                ///< 1 for the lowest mode of its class [-]
    ModeShares   shares;                   ///< the energy split
    /** @brief E.g. `vertical bending 2`. */
    std::string label() const { return to_string(kind) + " " + std::to_string(order); }
  };

  /**
   * @brief Energy shares of one nodal displacement field.
   * @param[in] points     support point of each nodal dof (3 x n) [m]
   * @param[in] components displacement component of each dof (0, 1, 2)
   * @param[in] weights    lumped mass of each dof [kg]
   * @param[in] field      nodal displacements (n) [m]
   * @param[in] plane_tolerance points closer than this in x form one section [m]
   */
  ModeShares section_shares(const Eigen::Matrix3Xd&          points,
                            const std::vector<unsigned int>& components,
                            const Eigen::VectorXd&           weights,
                            const Eigen::VectorXd&           field,
                            double                           plane_tolerance);

  /**
   * @brief Classify modes given as nodal fields (columns), numbered within each class.
   * @param[in] points, components, weights, plane_tolerance as for section_shares()
   * @param[in] fields nodal displacement of each mode (n x k), ascending in frequency
   */
  std::vector<ModeClassification> classify_modes(const Eigen::Matrix3Xd&          points,
                                                 const std::vector<unsigned int>& components,
                                                 const Eigen::VectorXd&           weights,
                                                 const Eigen::MatrixXd&           fields,
                                                 double                           plane_tolerance);
} // namespace pdamp::fem
