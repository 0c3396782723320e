#include "apps/output/modes_output.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <vector>

namespace pdamp
{
  namespace
  {
    std::vector<double> to_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

    /// Eigen is column-major; results files store matrices row-major (nodes x modes).
    std::vector<double> rows_of(const Eigen::MatrixXd& m)
    {
      std::vector<double> out;
      out.reserve(static_cast<std::size_t>(m.size()));
      for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (Eigen::Index j = 0; j < m.cols(); ++j)
          out.push_back(m(i, j));
      return out;
    }

    std::string file_name(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

    std::vector<std::string> class_labels(const fem::SolidModesReport& s)
    {
      std::vector<std::string> labels;
      for (const auto& c : s.classes)
        labels.push_back(c.label());
      return labels;
    }

    std::vector<double> numbers(const std::vector<unsigned int>& v) { return {v.begin(), v.end()}; }

    /// Modal masses at the cavity, 1/phi_z^2. Lateral and torsion modes of the solid leave the
    /// cavity centre's z at rest (symmetry): phi_z is rounding there and the mass unbounded, so
    /// it is reported as infinite (JSON null, "-" in the table), never as 1/rounding^2.
    std::vector<double> cavity_modal_masses(const fem::ModalData& modes)
    {
      std::vector<double> mm      = to_std(modes.modal_masses());
      const double        phi_max = modes.attachment.row(2).cwiseAbs().maxCoeff();
      for (std::size_t i = 0; i < mm.size(); ++i)
        if (std::abs(modes.attachment(2, static_cast<Eigen::Index>(i))) < 1e-8 * phi_max)
          mm[i] = std::numeric_limits<double>::infinity();
      return mm;
    }

    void print_solid(const fem::SolidModesReport& s)
    {
      const Eigen::VectorXd     f  = s.modes.frequencies_hz();
      const std::vector<double> mm = cavity_modal_masses(s.modes);
      const Eigen::VectorXd     me = s.modes.effective_masses();
      std::cout << "modes of " << option_keyword(s.model) << ": Q" << s.mesh.degree << " " << s.mesh.source << " mesh, refinement "
                << s.mesh.refinement << ", " << s.mesh.n_cells << " cells, " << s.mesh.n_unknowns
                << " unknowns; SLEPc " << s.solve_seconds << " s (" << s.mass << " mass)\n"
                << "  stable explicit step " << s.stable_step << " s";
      if (fem::traits(s.model).modal)
        std::cout << " (2/omega_K; the full mesh's: " << s.explicit_stable_step << " s)";
      std::cout << "\n  mode   frequency [Hz]   class                 modal mass [kg]   effective mass z [kg]\n";
      bool any_without_z = false;
      for (std::size_t i = 0; i < mm.size(); ++i)
      {
        const auto j = static_cast<Eigen::Index>(i);
        char       mass[32];
        if (std::isinf(mm[i]))
          std::snprintf(mass, sizeof mass, "%15s", "-");
        else
          std::snprintf(mass, sizeof mass, "%15.6e", mm[i]);
        any_without_z = any_without_z || std::isinf(mm[i]);
        std::printf("  %4u   %14.6f   %-20s  %s   %21.6e\n", s.mode_numbers[i], f[j], s.classes[i].label().c_str(),
                    mass, me[j]);
      }
      if (any_without_z)
        std::cout << "  -: no z motion at the cavity centre (modal mass unbounded)\n";
    }

    void write_beam_shapes(ResultsFile& results, const fem::ModesReport& report)
    {
      results.write("nodes/x", to_std(report.node_coordinates), "m");
      const auto n_nodes = static_cast<std::size_t>(report.node_translation.rows());
      const auto n_modes = static_cast<std::size_t>(report.node_translation.cols());
      // Mass-normalised shapes: phi^T M phi = 1, so deflection per sqrt(kg).
      results.write("modes/shape_translation_z", rows_of(report.node_translation), n_nodes, n_modes,
                    "m/(kg^0.5 m)");
      // One sign for "rotation y" in every file: the right-hand rotation about +y, which is minus
      // the slope dw/dx (a slope turning x towards +z turns about -y), as UFF's ry (uff_export.cc).
      results.write("modes/shape_rotation_y", rows_of(-report.node_rotation), n_nodes, n_modes, "rad/(kg^0.5 m)");
      results.set_attribute("modes", "shape_rotation_y",
                            "right-hand rotation about +y = -dw/dx (minus the beam's slope), as UFF ry");
    }

    void write_solid(ResultsFile& results, const fem::SolidModesReport& s, const std::string& shapes)
    {
      std::vector<int> order, position;
      std::string      labels;
      for (std::size_t i = 0; i < s.classes.size(); ++i)
      {
        order.push_back(static_cast<int>(s.classes[i].order));
        position.push_back(static_cast<int>(s.mode_numbers[i]));
        labels += (i > 0 ? ";" : "") + s.classes[i].label();
      }
      results.write_integers("modes/mode_numbers", position, "1");
      results.write_integers("modes/class_order", order, "1");
      results.set_attribute("modes", "classes", labels);
      results.set_attribute("modes", "mass", s.mass);
      results.set_attribute("modes", "shapes_xdmf", file_name(shapes) + ".xdmf");
      results.write_scalar("modes/explicit_stable_step", s.explicit_stable_step, "s");
      results.write_scalar("modes/solve_time", s.solve_seconds, "s");
      results.write_scalar("modes/drive_scale", s.drive_scale, "1");
      results.write_integers("mesh/cells", {static_cast<int>(s.mesh.n_cells)}, "1");
      results.write_integers("mesh/unknowns", {static_cast<int>(s.mesh.n_unknowns)}, "1");
      results.write_integers("mesh/degree", {static_cast<int>(s.mesh.degree)}, "1");
      results.write_integers("mesh/refinement", {static_cast<int>(s.mesh.refinement)}, "1");
      results.set_attribute("mesh", "source", s.mesh.source);
    }
  } // namespace

  std::string shapes_stem(const std::string& results_path)
  {
    const std::string ext = ".h5";
    const bool        h5  = results_path.size() > ext.size() &&
                    results_path.compare(results_path.size() - ext.size(), ext.size(), ext) == 0;
    return (h5 ? results_path.substr(0, results_path.size() - ext.size()) : results_path) + "_shapes";
  }

  JsonObject modes_summary(const ModesOutcome& m)
  {
    const CaseModes& report = m.report;
    JsonObject       summary;
    summary.add("model", option_keyword(report.model()))
      .add("frequencies_hz", to_std(report.modes().frequencies_hz()))
      .add("modal_masses_kg", cavity_modal_masses(report.modes()))
      .add("effective_masses_kg", to_std(report.modes().effective_masses()))
      .add("stable_step_s", report.stable_step())
      .add("predicted_truncation_error", m.chosen.truncation_error); // null for a fixed K
    if (report.solid)
    {
      const fem::SolidModesReport& s = *report.solid;
      summary.add("classes", class_labels(s))
        .add("mode_numbers", numbers(s.mode_numbers))
        .add("mass", s.mass)
        .add("cells", static_cast<unsigned long long>(s.mesh.n_cells))
        .add("unknowns", static_cast<unsigned long long>(s.mesh.n_unknowns))
        .add("assembly_time_s", s.mesh.assembly_seconds)
        .add("solve_time_s", s.solve_seconds)
        .add("explicit_stable_step_s", s.explicit_stable_step)
        .add("power_iterations", static_cast<unsigned long long>(s.power_iterations));
    }
    if (const auto& probe = m.probe)
      summary.add("measured_stable_step_s", probe->measured_s)
        .add("measured_unstable_step_s", probe->unstable_s)
        .add("stable_step_ratio", probe->measured_s / probe->computed_s)
        .add("stability_trials", static_cast<unsigned long long>(probe->trials));
    return summary;
  }

  void print_modes(const ModesOutcome& m)
  {
    const CaseModes& report = m.report;
    if (const auto& probe = m.probe)
      std::cout << "measured stable step " << probe->measured_s << " s (unstable at " << probe->unstable_s
                << " s; " << probe->measured_s / probe->computed_s << " x the computed " << probe->computed_s
                << " s, " << probe->trials << " trials)\n";
    if (report.solid)
    {
      print_solid(*report.solid);
      return;
    }
    const auto f  = to_std(report.modes().frequencies_hz());
    const auto mm = cavity_modal_masses(report.modes());
    const auto me = to_std(report.modes().effective_masses());
    std::cout << "modes of " << option_keyword(report.model()) << " (stable explicit step " << report.stable_step()
              << " s)\n"
              << "  mode   frequency [Hz]   modal mass [kg]   effective mass z [kg]\n";
    for (std::size_t i = 0; i < f.size(); ++i)
      std::printf("  %4zu   %14.6f   %15.6e   %21.6e\n", i + 1, f[i], mm[i], me[i]);
  }

  void write_modes(ResultsFile& results, const ModesOutcome& m, const RunRecord& record)
  {
    const CaseModes& report = m.report;
    results.write("modes/frequencies", to_std(report.modes().frequencies_hz()), "Hz");
    results.write("modes/modal_masses", cavity_modal_masses(report.modes()), "kg");
    results.write("modes/effective_masses", to_std(report.modes().effective_masses()), "kg");
    results.write_scalar("modes/stable_step", report.stable_step(), "s");
    if (m.probe)
    {
      results.write_scalar("modes/measured_stable_step", m.probe->measured_s, "s");
      results.write_scalar("modes/measured_unstable_step", m.probe->unstable_s, "s");
    }
    results.set_attribute("modes", "model", option_keyword(report.model()));
    if (report.solid)
    {
      write_solid(results, *report.solid, m.shapes);
      stamp_provenance(m.shapes + ".h5", record); // the shapes' file says where it came from too
    }
    else
      write_beam_shapes(results, *report.beam);
  }
} // namespace pdamp
