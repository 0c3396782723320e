// `pdamp modes`: modal analysis of the structure model (fem/structure_factory.h).
#include "apps/commands.h"
#include "apps/run_context.h"
#include "apps/structure_case.h"
#include "apps/uff_export.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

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
  } // namespace

  void register_modes_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("modes", "Modal analysis of the structure with the cavity (structure/model)");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    auto uff = std::make_shared<std::string>();
    add_uff_option(*command, *uff);
    command->callback([options, command_line, uff] {
      RunContext        run(*options, "modes", command_line);
      fem::ModesReport  report;
      try
      {
        report = fem::describe_modes(structure_case(run.parameters()));
      }
      catch (const std::invalid_argument& e)
      {
        throw UsageError(e.what());
      }
      const auto f  = to_std(report.modes.frequencies_hz());
      const auto mm = to_std(report.modes.modal_masses());
      const auto me = to_std(report.modes.effective_masses());

      JsonObject summary;
      summary.add("model", report.model)
        .add("frequencies_hz", f)
        .add("modal_masses_kg", mm)
        .add("effective_masses_kg", me)
        .add("stable_step_s", report.stable_step);
      run.print_summary(summary);
      if (!run.json() && !run.quiet())
      {
        std::cout << "modes of " << report.model << " (stable explicit step " << report.stable_step << " s)\n"
                  << "  mode   frequency [Hz]   modal mass [kg]   effective mass z [kg]\n";
        for (std::size_t i = 0; i < f.size(); ++i)
          std::printf("  %4zu   %14.6f   %15.6e   %21.6e\n", i + 1, f[i], mm[i], me[i]);
      }
      if (ResultsFile* results = run.results())
      {
        results->write("modes/frequencies", f, "Hz");
        results->write("modes/modal_masses", mm, "kg");
        results->write("modes/effective_masses", me, "kg");
        results->write_scalar("modes/stable_step", report.stable_step, "s");
        results->write("nodes/x", to_std(report.node_coordinates), "m");
        const auto n_nodes = static_cast<std::size_t>(report.node_translation.rows());
        const auto n_modes = static_cast<std::size_t>(report.node_translation.cols());
        // Mass-normalised shapes: phi^T M phi = 1, so deflection per sqrt(kg).
        results->write("modes/shape_translation_z", rows_of(report.node_translation), n_nodes, n_modes,
                       "m/(kg^0.5 m)");
        results->write("modes/shape_rotation_y", rows_of(report.node_rotation), n_nodes, n_modes,
                       "rad/(kg^0.5 m)");
        results->set_attribute("modes", "model", report.model);
      }
      if (!uff->empty())
        write_modes_uff(*uff, report);
    });
  }
} // namespace pdamp
