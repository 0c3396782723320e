#include "fem/structure_factory.h"

#include "core/invalid_parameter.h"
#include "fem/beam_model.h"
#include "fem/carried_body.h"
#include "fem/linear_structure.h"
#include "fem/modal_reduction.h"
#include "fem/tip_body.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pdamp::fem
{
  namespace
  {
    BeamModel case_beam_model(const StructureInputs& c)
    {
      c.beam.validate();
      c.cavity.validate();
      c.structure.validate();
      return build_beam_model(c.beam, cavity_tip_body(c.beam, c.cavity, c.added_mass),
                              c.beam.mass_matrix, c.drive_location);
    }

    void refuse_solid(const StructureModel model)
    {
      if (traits(model).needs_deal_ii)
        reject_parameter("structure/model", option_keyword(model),
                         "is built by the deal.II solid library, not by pdamp_fem");
    }

    unsigned int kept_modes(const StructureInputs& c, const BeamModel& m)
    {
      if (c.structure.modes > m.beam.n_unknowns())
        reject_parameter("structure/modes", c.structure.modes,
                         "must not exceed the beam's 2 x beam/elements unknowns");
      return c.structure.modes;
    }

    /// The z deflections of the beam's nodes (root included) per unit of each column of q_map.
    Eigen::MatrixXd nodal_deflection_map(const BeamModel& m, const Eigen::MatrixXd& q_map)
    {
      Eigen::MatrixXd d(m.beam.n_elements() + 1, q_map.cols());
      for (Eigen::Index j = 0; j < q_map.cols(); ++j)
      {
        Eigen::VectorXd w, theta;
        m.beam.nodal_values(q_map.col(j), w, theta);
        d.col(j) = w;
      }
      return d;
    }
  } // namespace

  LinearSystem build_system(const StructureInputs& c)
  {
    refuse_solid(c.structure.model);
    const StableStepRule rule = traits(c.structure.model).stable_step;
    // A reduced model carries an added mass as a simulated fill loads it: on the empty beam's
    // reduction, through the cavity's attachment (fem/carried_body.h). Reduced on the loaded
    // beam instead, the rigid fill would differ from a fill at rest by the reduction itself
    // (lumped: 0.15 % of the tip at 34 Hz, eb-modal 0.4 %) and be driven and damped otherwise.
    if (c.added_mass > 0.0 && rule != StableStepRule::all_unknowns)
    {
      LinearSystem s = build_system(without_added_mass(c));
      carry_rigid_body(s, c.added_mass, box_inertia_per_mass(c.cavity));
      return s;
    }
    const BeamModel m = case_beam_model(c);
    LinearSystem    s;
    Eigen::MatrixXd q_map; // beam unknowns per unit of the system's unknowns
    if (rule == StableStepRule::all_unknowns) // eb: the added mass is the tip body's, exactly A^T D A
    {
      s = m.system;
      // Damping is the empty cavity's in every case (the paper kept the beam's tuned c whatever
      // the cavity held): Rayleigh or modal ratios formed on the loaded beam would give a rigid
      // fill sqrt(1 + m_f / m_eq) = 1.0137 times the damping of the particle runs. So is the
      // drive: a level's tip-equivalent force becomes the stinger's through the empty beam's
      // mode 1, as for a simulated fill (the loaded mode's would drive it 0.35 % harder).
      if (c.added_mass > 0.0)
      {
        const LinearSystem e = case_beam_model(without_added_mass(c)).system; // the same unknowns
        s.damping             = e.damping;
        s.drive               = e.drive;
      }
      q_map = Eigen::MatrixXd::Identity(m.beam.n_unknowns(), m.beam.n_unknowns());
    }
    else if (rule == StableStepRule::kept_modes) // eb-modal
    {
      const unsigned int k = kept_modes(c, m);
      s     = modal_system(m.modal_data(k));
      q_map = m.modes.shapes.leftCols(k);
    }
    else // lumped (the only single-mode Eigen model): the coordinate is the cavity z of mode 1
    {
      const ModalData mode1 = m.modal_data(1);
      s     = lumped_system(lumped_equivalent(mode1), m.system.attachment_rest_world);
      q_map = m.modes.shapes.col(0) / mode1.attachment(2, 0);
    }
    s.node_x          = m.beam.node_coordinates();
    s.node_deflection = nodal_deflection_map(m, q_map);
    return s;
  }

  void require_modes_auto(const StructureModel model)
  {
    if (!traits(model).modes_auto)
      reject_parameter("structure/modes", "auto",
                       (std::string("is not chosen for structure/model = ") + option_keyword(model) + " (set K)").c_str());
  }

  ModeChoice choose_case_modes(const StructureInputs& c, const std::vector<double>& frequencies,
                               const FillLoad& fill)
  {
    require_modes_auto(c.structure.model);
    return choose_modes_over(reference_modes(c), frequencies, c.structure.modes_tolerance, fill);
  }

  ModalData reference_modes(const StructureInputs& c)
  {
    refuse_solid(c.structure.model);
    const BeamModel m = case_beam_model(c);
    return m.modal_data(m.beam.n_unknowns());
  }

  std::unique_ptr<Structure> make_structure(const StructureInputs& c)
  {
    return std::make_unique<LinearStructure>(build_system(c));
  }

  ModesReport describe_modes(const StructureInputs& c)
  {
    refuse_solid(c.structure.model);
    const BeamModel m = case_beam_model(c);
    ModesReport     r;
    r.model = c.structure.model;
    const StableStepRule rule = traits(c.structure.model).stable_step;

    if (rule == StableStepRule::single_mode) // lumped
    {
      const LinearSystem s = build_system(c); // as it is stepped: m_eq + the added mass
      r.modes = project_modes(s, solve_eigenmodes(s.stiffness, s.mass, s.attachment),
                              Eigen::VectorXd::Constant(1, m.damping_ratio), 1);
      r.modes.model    = "lumped";
      r.stable_step    = 2.0 / r.modes.omega[0];
      r.node_coordinates = Eigen::VectorXd::Constant(1, s.attachment_rest_world.x());
      r.node_translation = Eigen::MatrixXd::Constant(1, 1, r.modes.attachment(2, 0));
      r.node_rotation    = Eigen::MatrixXd::Zero(1, 1);
      return r;
    }

    const unsigned int k = rule == StableStepRule::kept_modes
                             ? kept_modes(c, m)
                             : std::min(c.structure.modes, m.beam.n_unknowns());
    r.modes = m.modal_data(k);
    // The EB model is stepped with all its unknowns, the modal one with the kept modes.
    r.stable_step = rule == StableStepRule::all_unknowns ? 2.0 / m.modes.omega.maxCoeff()
                                              : 2.0 / r.modes.omega[k - 1];
    r.node_coordinates = m.beam.node_coordinates();
    const Eigen::Index n_nodes = r.node_coordinates.size();
    r.node_translation.resize(n_nodes, k);
    r.node_rotation.resize(n_nodes, k);
    for (unsigned int i = 0; i < k; ++i)
    {
      Eigen::VectorXd w, theta;
      m.beam.nodal_values(m.modes.shapes.col(i), w, theta);
      r.node_translation.col(i) = w;
      r.node_rotation.col(i)    = theta;
    }
    return r;
  }
} // namespace pdamp::fem
