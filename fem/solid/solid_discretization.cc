// The deal.II part of the solid model: mesh, assembly and the rigid-body reduction
// (solid_discretization.h), and the HDF5/XDMF output of fields on the mesh.
#include "fem/solid/solid_discretization.h"

#include "core/invalid_parameter.h"
#include "fem/carried_body.h"

#include <deal.II/base/hdf5.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_component_interpretation.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools_point_value.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pdamp::fem
{
  namespace
  {
    using Triplet = Eigen::Triplet<double>;

    constexpr dealii::types::boundary_id root_id      = 1;
    constexpr dealii::types::boundary_id footprint_id = 2;

    // Mark the generated bar's faces: root face x = 0, footprint on the top face (tolerance: a
    // millionth of the thickness, far below any element size).
    void mark_boundaries(dealii::Triangulation<3>& tria,
                         const BeamParameters&     beam,
                         const Footprint&          f)
    {
      const double eps = 1e-6 * beam.thickness;
      for (const auto& cell : tria.active_cell_iterators())
        for (const auto& face : cell->face_iterators())
        {
          if (!face->at_boundary())
            continue;
          const dealii::Point<3> c = face->center();
          if (std::abs(c[0]) < eps)
            face->set_boundary_id(root_id);
          else if (std::abs(c[2] - 0.5 * beam.thickness) < eps && c[0] > f.x_min &&
                   c[0] < f.x_max && c[1] > f.y_min && c[1] < f.y_max)
            face->set_boundary_id(footprint_id);
          else
            face->set_boundary_id(0);
        }
    }

    void make_mesh(dealii::Triangulation<3>& tria,
                   const BeamParameters&     beam,
                   const Footprint&          f,
                   const SolidParameters&    solid)
    {
      if (solid.mesh_file.empty())
      {
        const SolidMeshLayout l = solid_mesh_layout(beam, f, solid.refinement);
        dealii::GridGenerator::subdivided_hyper_rectangle(
          tria, {l.x_steps, l.y_steps, l.z_steps},
          dealii::Point<3>(0.0, -0.5 * beam.width, -0.5 * beam.thickness),
          dealii::Point<3>(beam.length, 0.5 * beam.width, 0.5 * beam.thickness));
        mark_boundaries(tria, beam, f);
        return;
      }
      std::ifstream in(solid.mesh_file);
      if (!in)
        reject_parameter("solid/mesh_file", solid.mesh_file, "cannot be opened");
      dealii::GridIn<3> grid_in;
      grid_in.attach_triangulation(tria);
      try
      {
        grid_in.read_msh(in);
      }
      catch (const dealii::ExceptionBase& e)
      {
        std::ostringstream info; // the reason only, on one line, not deal.II's whole report
        e.print_info(info);
        reject_parameter("solid/mesh_file", solid.mesh_file, one_line(info.str()).c_str());
      }
      catch (const std::exception& e)
      {
        reject_parameter("solid/mesh_file", solid.mesh_file, one_line(e.what()).c_str());
      }
      if (solid.refinement > 6)
        reject_parameter("solid/refinement", solid.refinement, "must not exceed 6");
      tria.refine_global(solid.refinement);
    }

    // Total area of the faces with a boundary id.
    double boundary_area(const dealii::Triangulation<3>& tria, const dealii::types::boundary_id id)
    {
      double area = 0.0;
      for (const auto& cell : tria.active_cell_iterators())
        for (const auto& face : cell->face_iterators())
          if (face->at_boundary() && face->boundary_id() == id)
            area += face->measure();
      return area;
    }

    // Box inertia at the centre of mass (fem/carried_body.h, as tip_body.h about y).
    Eigen::Matrix<double, 6, 6> box_body_mass(const CavityParameters& cavity, const double added_mass)
    {
      const double m = cavity.mass + added_mass;
      Eigen::Matrix<double, 6, 1> d;
      d << m, m, m, m * box_inertia_per_mass(cavity);
      return d.asDiagonal();
    }

    Eigen::SparseMatrix<double> symmetric(const Eigen::SparseMatrix<double>& a)
    {
      // Congruences are symmetric up to rounding; exact symmetry is what Cholesky and the
      // SLEPc GHEP solver assume.
      Eigen::SparseMatrix<double> s = 0.5 * (a + Eigen::SparseMatrix<double>(a.transpose()));
      s.prune(0.0);
      return s;
    }
  } // namespace

  struct SolidDiscretization::Mesh
  {
    explicit Mesh(const unsigned int degree)
      : fe(dealii::FE_Q<3>(degree), 3)
    {}
    dealii::Triangulation<3> tria;
    dealii::FESystem<3>      fe;
    dealii::DoFHandler<3>    dof_handler;
  };

  SolidDiscretization::~SolidDiscretization()                                = default;
  SolidDiscretization::SolidDiscretization(SolidDiscretization&&) noexcept = default;
  SolidDiscretization& SolidDiscretization::operator=(SolidDiscretization&&) noexcept = default;

  SolidDiscretization::SolidDiscretization(const BeamParameters&   beam,
                                           const CavityParameters& cavity,
                                           const double            added_mass,
                                           const SolidParameters&  solid)
  {
    const auto start = std::chrono::steady_clock::now();
    beam.validate();
    cavity.validate();
    solid.validate();
    if (solid.degree > 4)
      reject_parameter("solid/degree", solid.degree, "must lie between 1 and 4");
    if (!(added_mass >= 0.0) || !std::isfinite(added_mass))
      reject_parameter("added mass", added_mass, "must be finite and not negative");

    footprint_ = cavity_footprint(beam, cavity);
    centre_    = cavity_centre(beam, cavity);
    body_mass_ = box_body_mass(cavity, added_mass);

    mesh_ = std::make_unique<Mesh>(solid.degree);
    auto& tria = mesh_->tria;
    auto& dof  = mesh_->dof_handler;
    make_mesh(tria, beam, footprint_, solid);
    stats_.source         = solid.mesh_file.empty() ? "generated" : solid.mesh_file;
    stats_.refinement     = solid.refinement;
    stats_.degree         = solid.degree;
    stats_.n_cells        = tria.n_active_cells();
    stats_.footprint_area = boundary_area(tria, footprint_id);
    if (!(boundary_area(tria, root_id) > 0.0))
      reject_parameter("solid/mesh_file", stats_.source, "has no clamped root faces (boundary id 1)");
    if (!(stats_.footprint_area > 0.0))
      reject_parameter("solid/mesh_file", stats_.source,
                       "has no cavity footprint faces (boundary id 2)");

    dof.reinit(tria);
    dof.distribute_dofs(mesh_->fe);
    // A small bandwidth keeps the fill of the Cholesky factor in the modal solve low.
    dealii::DoFRenumbering::Cuthill_McKee(dof);
    const unsigned int n_dofs = static_cast<unsigned int>(dof.n_dofs());
    stats_.n_dofs             = n_dofs;

    // Support points and components of every nodal dof.
    {
      std::vector<dealii::Point<3>> points(n_dofs);
      dealii::DoFTools::map_dofs_to_support_points(dealii::MappingQ1<3>(), dof, points);
      dof_points_.resize(3, n_dofs);
      for (unsigned int i = 0; i < n_dofs; ++i)
        for (unsigned int d = 0; d < 3; ++d)
          dof_points_(d, i) = points[i][d];
    }
    dof_components_.assign(n_dofs, 0);

    // Element matrices: isotropic linear elasticity (Lame lambda, mu), consistent mass with
    // Gauss quadrature of degree + 1 points (exact for affine cells), lumped mass with
    // Gauss-Lobatto quadrature at the nodes (FE_Q's support points), diagonal by construction.
    const double E = beam.youngs_modulus, nu = beam.poisson, rho = beam.density;
    const double lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    const double mu     = E / (2.0 * (1.0 + nu));
    const auto&  fe     = mesh_->fe;
    dealii::FEValues<3> fv(fe, dealii::QGauss<3>(solid.degree + 1),
                           dealii::update_values | dealii::update_gradients |
                             dealii::update_JxW_values);
    dealii::FEValues<3> fv_lobatto(fe, dealii::QGaussLobatto<3>(solid.degree + 1),
                                   dealii::update_values | dealii::update_JxW_values);
    const unsigned int n_local = fe.n_dofs_per_cell();
    std::vector<dealii::types::global_dof_index> local(n_local);
    std::vector<unsigned int>                    comp(n_local);
    for (unsigned int i = 0; i < n_local; ++i)
      comp[i] = fe.system_to_component_index(i).first;

    std::vector<Triplet> k_triplets, m_triplets;
    k_triplets.reserve(static_cast<std::size_t>(stats_.n_cells) * n_local * n_local);
    m_triplets.reserve(static_cast<std::size_t>(stats_.n_cells) * n_local * n_local / 3);
    dof_lumped_mass_ = Eigen::VectorXd::Zero(n_dofs);
    Eigen::MatrixXd ke(n_local, n_local), me(n_local, n_local);
    for (const auto& cell : dof.active_cell_iterators())
    {
      fv.reinit(cell);
      fv_lobatto.reinit(cell);
      cell->get_dof_indices(local);
      ke.setZero();
      me.setZero();
      for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
      {
        const double jxw = fv.JxW(q);
        for (unsigned int i = 0; i < n_local; ++i)
        {
          const dealii::Tensor<1, 3> gi = fv.shape_grad(i, q);
          const double               vi = fv.shape_value(i, q);
          for (unsigned int j = 0; j < n_local; ++j)
          {
            const dealii::Tensor<1, 3> gj = fv.shape_grad(j, q);
            // sigma(u) : eps(v) with u = phi_j e_cj, v = phi_i e_ci (step-8's form).
            double k = lambda * gi[comp[i]] * gj[comp[j]] + mu * gi[comp[j]] * gj[comp[i]];
            if (comp[i] == comp[j])
            {
              k += mu * (gi * gj);
              me(i, j) += rho * vi * fv.shape_value(j, q) * jxw;
            }
            ke(i, j) += k * jxw;
          }
        }
      }
      for (unsigned int q = 0; q < fv_lobatto.n_quadrature_points; ++q)
        for (unsigned int i = 0; i < n_local; ++i)
        {
          const double v = fv_lobatto.shape_value(i, q);
          dof_lumped_mass_[static_cast<Eigen::Index>(local[i])] += rho * v * v * fv_lobatto.JxW(q);
        }
      for (unsigned int i = 0; i < n_local; ++i)
      {
        dof_components_[local[i]] = comp[i];
        for (unsigned int j = 0; j < n_local; ++j)
        {
          const auto r = static_cast<int>(local[i]), c = static_cast<int>(local[j]);
          k_triplets.emplace_back(r, c, ke(i, j));
          if (comp[i] == comp[j])
            m_triplets.emplace_back(r, c, me(i, j));
        }
      }
    }
    SparseMatrix k_full(n_dofs, n_dofs), m_full(n_dofs, n_dofs);
    k_full.setFromTriplets(k_triplets.begin(), k_triplets.end());
    m_full.setFromTriplets(m_triplets.begin(), m_triplets.end());
    k_triplets = {};
    m_triplets = {};

    // The bar's mass as each mass matrix sees it (no constraints, no cavity).
    for (unsigned int c = 0; c < 3; ++c)
    {
      Eigen::VectorXd r = Eigen::VectorXd::Zero(n_dofs);
      for (unsigned int i = 0; i < n_dofs; ++i)
        if (dof_components_[i] == c)
          r[i] = 1.0;
      bar_translation_mass_[0][c] = r.dot(m_full * r);
      bar_translation_mass_[1][c] = r.dot(dof_lumped_mass_.cwiseProduct(r));
    }

    // Reduction u = T q (solid_discretization.h).
    const dealii::IndexSet clamped =
      dealii::DoFTools::extract_boundary_dofs(dof, dealii::ComponentMask(), {root_id});
    const dealii::IndexSet tied =
      dealii::DoFTools::extract_boundary_dofs(dof, dealii::ComponentMask(), {footprint_id});
    stats_.n_clamped = static_cast<unsigned int>(clamped.n_elements());
    stats_.n_tied    = static_cast<unsigned int>(tied.n_elements());
    std::vector<Triplet> t_triplets;
    int                  n_free = 0;
    for (unsigned int i = 0; i < n_dofs; ++i)
      if (!clamped.is_element(i) && !tied.is_element(i))
        t_triplets.emplace_back(static_cast<int>(i), n_free++, 1.0);
    const int body = n_free;
    stats_.n_unknowns = static_cast<unsigned int>(n_free + 6);
    for (const auto i : tied)
    {
      if (clamped.is_element(i))
        reject_parameter("solid/mesh_file", stats_.source, "cavity footprint touches the root");
      const Eigen::Vector3d r  = dof_points_.col(static_cast<Eigen::Index>(i)) - centre_;
      const int             row = static_cast<int>(i);
      // u = U + theta x r, component by component.
      switch (dof_components_[i])
      {
        case 0:
          t_triplets.insert(t_triplets.end(), {{row, body + 0, 1.0}, {row, body + 4, r.z()},
                                               {row, body + 5, -r.y()}});
          break;
        case 1:
          t_triplets.insert(t_triplets.end(), {{row, body + 1, 1.0}, {row, body + 5, r.x()},
                                               {row, body + 3, -r.z()}});
          break;
        default:
          t_triplets.insert(t_triplets.end(), {{row, body + 2, 1.0}, {row, body + 3, r.y()},
                                               {row, body + 4, -r.x()}});
          break;
      }
    }
    const int n = static_cast<int>(stats_.n_unknowns);
    expansion_.resize(n_dofs, n);
    expansion_.setFromTriplets(t_triplets.begin(), t_triplets.end());

    SparseMatrix body_block(n, n);
    {
      std::vector<Triplet> b;
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          if (body_mass_(i, j) != 0.0)
            b.emplace_back(body + i, body + j, body_mass_(i, j));
      body_block.setFromTriplets(b.begin(), b.end());
    }
    const SparseMatrix tt = expansion_.transpose();
    stiffness_            = symmetric(SparseMatrix(tt * k_full * expansion_));
    consistent_mass_      = symmetric(SparseMatrix(tt * m_full * expansion_) + body_block);
    lumped_mass_ =
      symmetric(SparseMatrix(tt * dof_lumped_mass_.asDiagonal() * expansion_) + body_block);

    stats_.assembly_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  Eigen::VectorXd SolidDiscretization::point_load(const Eigen::Vector3d& point,
                                                  const Eigen::Vector3d& direction) const
  {
    dealii::Vector<double> f(mesh_->dof_handler.n_dofs());
    try
    {
      dealii::VectorTools::create_point_source_vector(
        dealii::MappingQ1<3>(), mesh_->dof_handler, dealii::Point<3>(point.x(), point.y(), point.z()),
        dealii::Point<3>(direction.x(), direction.y(), direction.z()), f);
    }
    catch (const std::exception&)
    {
      reject_parameter("drive/location", point.x(), "the drive point is not on the bar");
    }
    const Eigen::Map<const Eigen::VectorXd> fe(f.data(), static_cast<Eigen::Index>(f.size()));
    return expansion_.transpose() * fe;
  }

  Eigen::VectorXd SolidDiscretization::rigid_translation(const unsigned int component) const
  {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n_unknowns());
    // Free nodal unknowns are columns of T with a single unit entry.
    for (int col = 0; col < static_cast<int>(body_index()); ++col)
      for (SparseMatrix::InnerIterator it(expansion_, col); it; ++it)
        if (dof_components_[static_cast<std::size_t>(it.row())] == component)
          r[col] = 1.0;
    r[body_index() + component] = 1.0;
    return r;
  }

  Eigen::Matrix<double, 6, Eigen::Dynamic> SolidDiscretization::attachment_map() const
  {
    Eigen::Matrix<double, 6, Eigen::Dynamic> a =
      Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, n_unknowns());
    a.rightCols<6>().setIdentity();
    return a;
  }

  void SolidDiscretization::write_fields(const std::string&              path,
                                         const Eigen::MatrixXd&          fields,
                                         const std::vector<std::string>& names,
                                         const std::vector<double>&      values,
                                         const std::vector<std::string>& labels) const
  {
    const auto k = static_cast<std::size_t>(fields.cols());
    if (fields.rows() != static_cast<Eigen::Index>(n_unknowns()) || names.size() != k ||
        values.size() != k || labels.size() != k)
      throw std::invalid_argument("solid output: one name, value and label per field needed");
    const auto&                    dof = mesh_->dof_handler;
    dealii::DataOut<3>             data_out;
    std::vector<dealii::Vector<double>> nodal(k, dealii::Vector<double>(dof.n_dofs()));
    const std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation>
      vector_field(3, dealii::DataComponentInterpretation::component_is_part_of_vector);
    data_out.attach_dof_handler(dof);
    for (std::size_t i = 0; i < k; ++i)
    {
      Eigen::Map<Eigen::VectorXd>(nodal[i].data(), static_cast<Eigen::Index>(nodal[i].size())) =
        expansion_ * fields.col(static_cast<Eigen::Index>(i));
      data_out.add_data_vector(nodal[i], std::vector<std::string>(3, names[i]),
                               dealii::DataOut<3>::type_dof_data, vector_field);
    }
    // Subdivide higher-order cells so that the linear XDMF cells show the curved shapes.
    data_out.build_patches(stats_.degree);

    const std::string h5_path   = path + ".h5";
    const std::string h5_name   = h5_path.substr(h5_path.find_last_of('/') + 1);
    const MPI_Comm    comm      = MPI_COMM_SELF;
    dealii::DataOutBase::DataOutFilter filter(dealii::DataOutBase::DataOutFilterFlags(true, true));
    data_out.write_filtered_data(filter);
    data_out.write_hdf5_parallel(filter, h5_path, comm);
    const std::vector<dealii::XDMFEntry> entries{data_out.create_xdmf_entry(filter, h5_name, 0.0, comm)};
    data_out.write_xdmf_file(entries, path + ".xdmf", comm);

    // Frequencies and class labels next to the shapes, for scripts reading the file, and the SI
    // units of every dataset (DataOut writes none): the shapes are mass-normalised, phi^T M phi =
    // 1, so a displacement per sqrt(kg) m of modal coordinate, as in the beam models' files.
    dealii::HDF5::File file(h5_path, dealii::HDF5::File::FileAccessMode::open, comm);
    auto set = file.create_dataset<double>("frequencies_hz", std::vector<hsize_t>{k});
    set.write(values);
    set.set_attribute("units", std::string("Hz"));
    file.open_dataset("nodes").set_attribute("units", std::string("m"));
    file.open_dataset("cells").set_attribute("units", std::string("1"));
    for (std::size_t i = 0; i < k; ++i)
    {
      file.set_attribute(names[i] + "_class", labels[i]);
      file.open_dataset(names[i]).set_attribute("units", std::string("m/(kg^0.5 m)"));
    }
  }
} // namespace pdamp::fem
