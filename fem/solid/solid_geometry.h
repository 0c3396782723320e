#pragma once
/**
 * @file solid_geometry.h
 * @brief Geometry of the solid cantilever (docs/design.md sections 1, 3), free of deal.II so that
 * the mesh script, the tests and the model agree on one definition.
 *
 * Frame (as every structure model, structure.h): origin at the beam root on the neutral axis,
 * x along the beam (0..L), y across it (-b/2..b/2), z up (-h/2..h/2); the top face is z = h/2.
 *
 * Cavity footprint (an assumption: the paper gives no drawing). The cavity is a box of the
 * given inside dimensions with walls as thick as its floor, 1.6 mm (docs/design.md section 1),
 * bonded to the top face over its whole outside base: x in [x_c - l/2 - t, x_c + l/2 + t],
 * y in [-w/2 - t, w/2 + t], x_c = L - setback. Where that leaves less than one wall thickness
 * between the box and the free end (the scene: 0.06 mm), the footprint is taken to the end
 * (the box sits flush with it), which also avoids a sliver of elements. Parts beyond the bar
 * are cut off. The scene's footprint is x in [L - 9.94 mm, L], |y| <= 6.325 mm.
 */
#include "fem/parameters.h"

#include <Eigen/Core>

#include <vector>

namespace pdamp::fem
{
  /** @brief Assumed cavity wall thickness, that of its floor (docs/design.md section 1) [m]. */
  inline constexpr double cavity_wall_thickness = 1.6e-3;

  /** @brief Growth factor of consecutive root-part element lengths, from the root [-]. */
  inline constexpr double solid_root_grading = 1.1;

  /** @brief The rectangle of the top face bonded to the cavity. */
  struct Footprint
  {
    double x_min = 0.0; ///< [m]
    double x_max = 0.0; ///< [m]
    double y_min = 0.0; ///< [m]
    double y_max = 0.0; ///< [m]
    /** @brief Area (x_max - x_min)(y_max - y_min) [m^2]. */
    double area() const { return (x_max - x_min) * (y_max - y_min); }
  };

  /**
   * @brief The cavity's footprint on the top face (rule in the file comment).
   * @throws std::invalid_argument when the footprint does not lie on the bar
   */
  Footprint cavity_footprint(const BeamParameters& beam, const CavityParameters& cavity);

  /** @brief The cavity's inside centre at rest, (L - setback, 0, h/2 + offset) [m]. */
  Eigen::Vector3d cavity_centre(const BeamParameters& beam, const CavityParameters& cavity);

  /**
   * @brief Element edges of the structured hexahedral mesh, per direction, for
   * GridGenerator::subdivided_hyper_rectangle and the Gmsh file (scripts/write_solid_mesh.py
   * writes refinement 0 with the same rule).
   *
   * Refinement 0: along x, the root part [0, x_min] in ceil(x_min / (b/2)) elements whose
   * lengths grow from the root by the factor solid_root_grading (the clamp's singular
   * Poisson restraint sits there), and the footprint in one; across y, the footprint strip and each side strip in one element;
   * one element through the thickness. Every element then has its footprint edges on mesh lines
   * and an aspect ratio below 8 (root part 8.2 to 34 mm x 12.7 x 4.45 mm for the scene). Refinement r splits
   * every element into 2^r per direction (the same mesh as r global refinements).
   */
  struct SolidMeshLayout
  {
    std::vector<double> x_steps; ///< element lengths along x, summing to L [m]
    std::vector<double> y_steps; ///< element widths along y, summing to b [m]
    std::vector<double> z_steps; ///< element heights along z, summing to h [m]

    /** @brief Number of hexahedra [-]. */
    unsigned int n_cells() const
    {
      return static_cast<unsigned int>(x_steps.size() * y_steps.size() * z_steps.size());
    }
  };

  /**
   * @brief The layout for a refinement level.
   * @param[in] beam       bar dimensions
   * @param[in] footprint  the cavity footprint (its edges become mesh lines)
   * @param[in] refinement r, 0..6 [-]
   */
  SolidMeshLayout solid_mesh_layout(const BeamParameters& beam,
                                    const Footprint&      footprint,
                                    unsigned int          refinement);
} // namespace pdamp::fem
