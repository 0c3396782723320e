#include "fem/solid/solid_model.h"

#include "core/invalid_parameter.h"
#include "fem/solid/solid_eigensolver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pdamp::fem
{
  std::vector<unsigned int> SolidModes::selection(const SolidModeSelection which,
                                                  const unsigned int       k) const
  {
    std::vector<unsigned int> kept;
    for (unsigned int i = 0; i < classes.size() && kept.size() < k; ++i)
      if (which == SolidModeSelection::first || classes[i].kind == ModeClass::vertical_bending)
        kept.push_back(i);
    if (k < 1 || kept.size() < k)
      reject_parameter("structure/modes", k, "more modes of that kind than were computed");
    return kept;
  }

  ModalData SolidModes::selected(const SolidModeSelection which, const unsigned int k) const
  {
    const std::vector<unsigned int> kept = selection(which, k);
    const auto                      n    = static_cast<Eigen::Index>(kept.size());
    ModalData                       d;
    d.model                 = data.model;
    d.attachment_rest_world = data.attachment_rest_world;
    d.omega.resize(n);
    d.damping_ratio.resize(n);
    d.attachment.resize(6, n);
    d.drive.resize(n);
    d.participation.resize(n);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      const auto j        = static_cast<Eigen::Index>(kept[static_cast<std::size_t>(i)]);
      d.omega[i]          = data.omega[j];
      d.damping_ratio[i]  = data.damping_ratio[j];
      d.attachment.col(i) = data.attachment.col(j);
      d.drive[i]          = data.drive[j];
      d.participation[i]  = data.participation[j];
    }
    d.validate();
    return d;
  }

  SolidModel::SolidModel(const StructureInputs& c, const SolidParameters& solid)
    : case_(c)
    , disc_(c.beam, c.cavity, c.added_mass, solid)
  {
    if (!(c.drive_location > 0.0 && c.drive_location <= c.beam.length))
      reject_parameter("drive/location", c.drive_location, "must lie in (0, beam/length]");
    stinger_ = disc_.point_load(Eigen::Vector3d(c.drive_location, 0.0, -0.5 * c.beam.thickness),
                                Eigen::Vector3d::UnitZ());
  }

  SolidModes SolidModel::modes(const SolidMass mass, const unsigned int n) const
  {
    const auto& m = mass == SolidMass::lumped ? disc_.lumped_mass() : disc_.consistent_mass();
    SparseEigenpairs e = lowest_eigenpairs(disc_.stiffness(), m, n);
    const unsigned int body = disc_.body_index();

    SolidModes out;
    out.mass          = mass;
    out.solve_seconds = e.solve_seconds;
    // Sign convention of solve_eigenmodes() (modal_data.h), for reproducible output.
    for (Eigen::Index i = 0; i < e.shapes.cols(); ++i)
    {
      auto         phi = e.shapes.col(i);
      Eigen::Index largest;
      const double peak      = phi.cwiseAbs().maxCoeff(&largest);
      const double tip       = phi[body + 2];
      const double reference = std::abs(tip) > 1e-9 * peak ? tip : phi[largest];
      if (reference < 0.0)
        phi = -phi;
    }

    const Eigen::MatrixXd nodal = disc_.expansion() * e.shapes;
    // Node planes of the structured meshes are exact to rounding; 1e-9 L separates them.
    out.classes = classify_modes(disc_.dof_points(), disc_.dof_components(),
                                 disc_.dof_lumped_mass(), nodal, 1e-9 * case_.beam.length);

    const double phi_c1 = e.shapes(body + 2, 0);
    const double phi_s1 = stinger_.dot(e.shapes.col(0));
    if (!(std::abs(phi_s1) > 1e-6 * std::abs(phi_c1)))
      reject_parameter("drive/location", case_.drive_location, "lies at a node of mode 1");
    out.drive_scale = phi_c1 / phi_s1;

    ModalData& d            = out.data;
    d.model                 = "solid";
    d.omega                 = e.omega;
    d.damping_ratio         = Eigen::VectorXd::Constant(n, case_.beam.damping_ratio);
    d.attachment            = e.shapes.bottomRows<6>();
    d.drive                 = out.drive_scale * (e.shapes.transpose() * stinger_);
    d.participation         = e.shapes.transpose() * (m * disc_.rigid_translation(2));
    d.attachment_rest_world = disc_.attachment_rest_world();
    d.validate();
    out.shapes = std::move(e.shapes);
    return out;
  }

  SolidModes SolidModel::modes_for(const SolidMass mass, const SolidModeSelection which,
                                   const unsigned int k) const
  {
    // Vertical bending is every second or third mode of the bar in the band of interest;
    // start with 3k + 4 and double until enough are found.
    const unsigned int limit = disc_.n_unknowns() - 1;
    unsigned int       n     = which == SolidModeSelection::first ? k : 3 * k + 4;
    for (;;)
    {
      n = std::min(n, limit);
      SolidModes m = modes(mass, n);
      unsigned int found = 0;
      for (const auto& c : m.classes)
        found += (which == SolidModeSelection::first || c.kind == ModeClass::vertical_bending);
      if (found >= k || n == limit)
        return m;
      n *= 2;
    }
  }

  SolidExplicitSetup SolidModel::explicit_setup(const SolidModes& lumped_modes) const
  {
    if (lumped_modes.mass != SolidMass::lumped)
      throw std::invalid_argument("explicit solid: damping needs the lumped-mass modes");
    SolidExplicitSetup s;
    s.model         = "solid";
    s.stiffness     = disc_.stiffness();
    s.lumped_mass   = disc_.lumped_mass();
    s.body_index    = disc_.body_index();
    s.drive         = lumped_modes.drive_scale * stinger_;
    s.damped_shapes = lumped_modes.shapes;
    s.damped_omega  = lumped_modes.data.omega;
    s.damping_ratio = lumped_modes.data.damping_ratio;
    s.rest_world    = disc_.attachment_rest_world();
    return s;
  }
} // namespace pdamp::fem
