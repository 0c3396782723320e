#pragma once
/**
 * @file solid_discretization.h
 * @brief The deal.II solid cantilever (docs/design.md section 3) assembled into plain sparse
 * matrices: hexahedral mesh (generated or read), FE_Q(degree)^3 isotropic linear elasticity,
 * clamped root, the cavity as a rigid body tied to its footprint. deal.II stays behind this
 * header (pimpl), so that the models built on it compile without deal.II.
 *
 * Unknowns (the "reduced" vector q): the nodal displacements of all nodes that are neither
 * clamped (root face, boundary id 1) nor tied (top-face footprint, boundary id 2), followed by
 * the cavity's six rigid-body unknowns (U_x, U_y, U_z [m], theta_x, theta_y, theta_z [rad]) at
 * its inside centre X_c. A tied node at X moves with the body, u = U + theta x (X - X_c)
 * (small rotations), so the nodal vector is u = T q with a sparse T, and the reduced matrices
 * are the congruences T^T K T, T^T M T plus the body's own mass. This is the exact rigid
 * constraint (master-slave elimination) and needs no penalty or Lagrange multiplier; it was
 * chosen over deal.II's AffineConstraints because the six body unknowns are not DoFHandler
 * dofs, and with the elimination done once the rest of the code sees ordinary SPD matrices.
 * Consequences: a wrench (F, M) on the body does the virtual work F . dU + M . dtheta, which
 * T distributes onto the footprint nodes with exactly the virtual work of the rigid motion
 * (a consistent load distribution); the attachment map is the identity on the
 * body unknowns.
 *
 * The cavity body: mass cavity/mass + added mass at the inside centre, rotary inertia of a
 * uniform box of the inside dimensions (as tip_body.h), principal axes along x, y, z.
 */
#include "fem/parameters.h"
#include "fem/solid/solid_geometry.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <string>
#include <vector>

namespace pdamp::fem
{
  /** @brief Size and origin of a solid discretisation. */
  struct SolidMeshStats
  {
    std::string  source;        ///< `generated` or the mesh file read
    unsigned int refinement = 0; ///< global refinements applied [-]
    unsigned int degree     = 0; ///< polynomial degree [-]
    unsigned int n_cells    = 0; ///< hexahedra [-]
    unsigned int n_dofs     = 0; ///< nodal displacement dofs before constraints [-]
    unsigned int n_clamped  = 0; ///< dofs fixed at the root [-]
    unsigned int n_tied     = 0; ///< dofs slaved to the cavity body [-]
    unsigned int n_unknowns = 0; ///< reduced unknowns, n_dofs - n_clamped - n_tied + 6 [-]
    double       footprint_area = 0.0; ///< area of the tied faces [m^2]
    double       assembly_seconds = 0.0; ///< wall time of mesh, assembly and reduction [s]
  };

  /** @brief Mesh, matrices and maps of the solid cantilever with its cavity body. */
  class SolidDiscretization
  {
  public:
    using SparseMatrix = Eigen::SparseMatrix<double>;

    /**
     * @brief Build the mesh and assemble.
     * @param[in] beam       bar geometry and material (E, nu, rho)
     * @param[in] cavity     the cavity body (mass, inside size, place)
     * @param[in] added_mass rigid mass carried at the cavity centre [kg]
     * @param[in] solid      refinement, degree (1..4), optional mesh file (Gmsh .msh; its
     *                       boundary ids 1 = clamped root face, 2 = cavity footprint)
     * @throws std::invalid_argument naming the entry for bad parameters or an unusable mesh
     */
    SolidDiscretization(const BeamParameters&   beam,
                        const CavityParameters& cavity,
                        double                  added_mass,
                        const SolidParameters&  solid);
    ~SolidDiscretization();
    SolidDiscretization(SolidDiscretization&&) noexcept;
    SolidDiscretization& operator=(SolidDiscretization&&) noexcept;

    /** @brief Mesh and size summary. */
    const SolidMeshStats& stats() const { return stats_; }
    /** @brief Reduced unknowns n [-]. */
    unsigned int n_unknowns() const { return stats_.n_unknowns; }
    /** @brief Index of U_x in q; the body unknowns are q[i..i+5] [-]. */
    unsigned int body_index() const { return stats_.n_unknowns - 6; }

    /** @brief Reduced stiffness T^T K T [N/m, N, N m per unit q]. */
    const SparseMatrix& stiffness() const { return stiffness_; }
    /** @brief Reduced consistent mass (Gauss quadrature) with the cavity body [kg, ...]. */
    const SparseMatrix& consistent_mass() const { return consistent_mass_; }
    /** @brief Reduced lumped mass (Gauss-Lobatto quadrature, diagonal on the nodal unknowns,
     * a 6 x 6 block on the body's) with the cavity body [kg, ...]. */
    const SparseMatrix& lumped_mass() const { return lumped_mass_; }
    /** @brief T: nodal dofs per unit reduced unknown (n_dofs x n) [-, m/rad]. */
    const SparseMatrix& expansion() const { return expansion_; }

    /**
     * @brief r^T M r for a unit translation r along one axis of the unconstrained bar, no
     * cavity and no clamping: the bar's mass as the mass matrix sees it [kg].
     * @param[in] lumped    Gauss-Lobatto (true) or Gauss (false) mass
     * @param[in] component 0 = x, 1 = y, 2 = z
     */
    double bar_translation_mass(bool lumped, unsigned int component) const
    {
      return bar_translation_mass_[lumped ? 1 : 0][component];
    }

    /** @brief The cavity body's 6 x 6 mass matrix at its centre [kg, kg m^2]. */
    const Eigen::Matrix<double, 6, 6>& body_mass() const { return body_mass_; }

    /**
     * @brief Reduced load T^T f of a point force at a point of the bar (deal.II's
     * VectorTools::create_point_source_vector: the shape functions there).
     * @param[in] point     inside or on the bar [m]
     * @param[in] direction unit force direction [-]
     */
    Eigen::VectorXd point_load(const Eigen::Vector3d& point, const Eigen::Vector3d& direction) const;

    /** @brief q of a rigid unit translation along an axis of the support (0, 1, 2). */
    Eigen::VectorXd rigid_translation(unsigned int component) const;

    /** @brief A (6 x n): the body unknowns, cavity-centre displacement and rotation per unit q. */
    Eigen::Matrix<double, 6, Eigen::Dynamic> attachment_map() const;

    /** @brief The cavity's inside centre at rest [m]. */
    const Eigen::Vector3d& attachment_rest_world() const { return centre_; }

    /** @brief The tied footprint (from the cavity parameters). */
    const Footprint& footprint() const { return footprint_; }

    /** @brief Support point of every nodal dof (3 x n_dofs) [m]. */
    const Eigen::Matrix3Xd& dof_points() const { return dof_points_; }
    /** @brief Displacement component (0, 1, 2) of every nodal dof. */
    const std::vector<unsigned int>& dof_components() const { return dof_components_; }
    /** @brief Lumped (Gauss-Lobatto) bar mass at every nodal dof, no cavity [kg]. */
    const Eigen::VectorXd& dof_lumped_mass() const { return dof_lumped_mass_; }

    /**
     * @brief Write displacement fields (e.g. mode shapes) on the mesh as HDF5 + XDMF that
     * ParaView opens (DataOut::write_hdf5_parallel on MPI_COMM_SELF): `<path>.h5` with the
     * datasets `nodes`, `cells`, one 3-vector dataset per field, `frequencies_hz` and one
     * string attribute per field; `<path>.xdmf` referencing them.
     * @param[in] path   file name without extension (its directory must exist)
     * @param[in] fields reduced vectors, one column per field (n x k)
     * @param[in] names  dataset name per field, e.g. `mode_01`
     * @param[in] values per field, stored as dataset `frequencies_hz` [Hz]
     * @param[in] labels per field, stored as attribute `<name>_class`
     */
    void write_fields(const std::string&              path,
                      const Eigen::MatrixXd&          fields,
                      const std::vector<std::string>& names,
                      const std::vector<double>&      values,
                      const std::vector<std::string>& labels) const;

  private:
    struct Mesh;
    std::unique_ptr<Mesh> mesh_;

    SolidMeshStats              stats_;
    Footprint                   footprint_;
    Eigen::Vector3d             centre_;
    SparseMatrix                stiffness_, consistent_mass_, lumped_mass_, expansion_;
    Eigen::Matrix<double, 6, 6> body_mass_;
    double                      bar_translation_mass_[2][3] = {};
    Eigen::Matrix3Xd            dof_points_;
    std::vector<unsigned int>   dof_components_;
    Eigen::VectorXd             dof_lumped_mass_;
  };
} // namespace pdamp::fem
