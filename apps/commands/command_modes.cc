// `pdamp modes`: modal analysis of the structure model (apps/setup/structure_builder.h): the Eigen models
// with their shapes at the beam nodes, the solid with each mode's class and its shapes on the mesh.
#include "apps/setup/structure_builder.h"
#include "apps/commands/commands.h"
#include "apps/session/run_context.h"
#include "apps/setup/structure_builder.h"
#include "apps/output/uff_export.h"
#include "fem/central_difference_structure.h"
#include "fem/stability_probe.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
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

    /// FILE.h5 -> FILE_shapes (the stem of the mode-shape files of a solid).
    std::string shapes_stem(const std::string& results_path)
    {
      const std::string ext = ".h5";
      const bool        h5  = results_path.size() > ext.size() &&
                      results_path.compare(results_path.size() - ext.size(), ext.size(), ext) == 0;
      return (h5 ? results_path.substr(0, results_path.size() - ext.size()) : results_path) + "_shapes";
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
    /** @brief The case's structure as it is stepped, its explicit step limit measured. */
    fem::StableStepMeasurement measure_case_stable_step(const coupling::CaseParameters& p, const fem::StructureInputs& c)
    {
      const std::unique_ptr<fem::Structure> s  = make_case_structure(p, c);
      auto* const                           cd = dynamic_cast<fem::CentralDifferenceStructure*>(s.get());
      if (cd == nullptr)
        throw UsageError(std::string("--measure-stability: structure/model = ") + option_keyword(p.structure.model) +
                         " is not stepped by central differences");
      return fem::measure_stable_step(*cd);
    }
  } // namespace

  void register_modes_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("modes", "Modal analysis of the structure with the cavity (structure/model)");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    auto uff = std::make_shared<std::string>();
    add_uff_option(*command, *uff);
    auto measure = std::make_shared<bool>(false);
    command->add_flag("--measure-stability", *measure,
                      "also measure the largest stable explicit step by bisection on free vibration from a random "
                      "state (fem/stability_probe.h), against the computed one");
    command->callback([options, command_line, uff, measure] {
      RunContext run(*options, "modes", command_line);
      // -o FILE.h5 of a solid also writes the mode shapes on the mesh beside it (FILE_shapes.h5
      // + FILE_shapes.xdmf): deal.II's DataOut writes its own file.
      const bool        solid  = is_solid_model(run.parameters().structure.model);
      const std::string shapes = !run.output_path().empty() && solid ? shapes_stem(run.output_path()) : std::string();
      CaseModes report;
      fem::ModeChoice chosen;
      std::optional<fem::StableStepMeasurement> probe;
      // UFF mode shapes are written at the beam's nodes; the solid's shapes go to XDMF (-o).
      if (!uff->empty() && solid)
        throw UsageError("--uff = " + *uff + ": mode shapes in UFF are written for the beam models (lumped, eb, "
                         "eb-modal); for " + option_keyword(run.parameters().structure.model) + " use -o (HDF5 + XDMF)");
      try
      {
        // structure/modes = auto: the K that serves every frequency of sweep/frequencies, the
        // band the modes are for (each point of a fresh sweep may keep fewer), with the case's fill.
        fem::StructureInputs c = coupling::structure_inputs(run.parameters());
        chosen = coupling::resolve_modes(c, run.parameters().sweep.frequency_list(), coupling::fill_load(run.parameters()));
        report = describe_case_modes(run.parameters(), c, shapes);
        if (*measure)
          probe = measure_case_stable_step(run.parameters(), c);
      }
      catch (const std::invalid_argument& e)
      {
        throw UsageError(e.what());
      }
      // The results file only once the structure is built: a missing or unreadable mesh leaves none.
      ResultsFile* results = run.results();
      const auto f  = to_std(report.modes().frequencies_hz());
      const auto mm = cavity_modal_masses(report.modes());
      const auto me = to_std(report.modes().effective_masses());

      JsonObject summary;
      summary.add("model", option_keyword(report.model()))
        .add("frequencies_hz", f)
        .add("modal_masses_kg", mm)
        .add("effective_masses_kg", me)
        .add("stable_step_s", report.stable_step())
        .add("predicted_truncation_error", chosen.truncation_error); // null for a fixed K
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
      if (probe)
        summary.add("measured_stable_step_s", probe->measured_s)
          .add("measured_unstable_step_s", probe->unstable_s)
          .add("stable_step_ratio", probe->measured_s / probe->computed_s)
          .add("stability_trials", static_cast<unsigned long long>(probe->trials));
      run.print_summary(summary);
      if (probe && !run.json() && !run.quiet())
        std::cout << "measured stable step " << probe->measured_s << " s (unstable at " << probe->unstable_s
                  << " s; " << probe->measured_s / probe->computed_s << " x the computed " << probe->computed_s
                  << " s, " << probe->trials << " trials)\n";
      if (!run.json() && !run.quiet())
      {
        if (report.solid)
          print_solid(*report.solid);
        else
        {
          std::cout << "modes of " << option_keyword(report.model()) << " (stable explicit step " << report.stable_step()
                    << " s)\n"
                    << "  mode   frequency [Hz]   modal mass [kg]   effective mass z [kg]\n";
          for (std::size_t i = 0; i < f.size(); ++i)
            std::printf("  %4zu   %14.6f   %15.6e   %21.6e\n", i + 1, f[i], mm[i], me[i]);
        }
      }
      if (results != nullptr)
      {
        results->write("modes/frequencies", f, "Hz");
        results->write("modes/modal_masses", mm, "kg");
        results->write("modes/effective_masses", me, "kg");
        results->write_scalar("modes/stable_step", report.stable_step(), "s");
        if (probe)
        {
          results->write_scalar("modes/measured_stable_step", probe->measured_s, "s");
          results->write_scalar("modes/measured_unstable_step", probe->unstable_s, "s");
        }
        results->set_attribute("modes", "model", option_keyword(report.model()));
        if (report.solid)
        {
          write_solid(*results, *report.solid, shapes);
          stamp_provenance(shapes + ".h5", run.record()); // the shapes' file says where it came from too
        }
        else
          write_beam_shapes(*results, *report.beam);
      }
      if (!uff->empty())
        write_modes_uff(*uff, *report.beam);
    });
  }
} // namespace pdamp
