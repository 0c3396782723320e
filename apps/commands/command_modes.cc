// `pdamp modes`: modal analysis of the structure model (apps/setup/structure_builder.h): the Eigen models
// with their shapes at the beam nodes, the solid with each mode's class and its shapes on the mesh.
#include "apps/commands/commands.h"
#include "apps/output/modes_output.h"
#include "apps/output/uff_export.h"
#include "apps/session/run_context.h"
#include "apps/setup/structure_builder.h"
#include "fem/central_difference_structure.h"
#include "fem/stability_probe.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace pdamp
{
  namespace
  {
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
      const bool   solid = is_solid_model(run.parameters().structure.model);
      ModesOutcome outcome;
      outcome.shapes = !run.output_path().empty() && solid ? shapes_stem(run.output_path()) : std::string();
      // UFF mode shapes are written at the beam's nodes; the solid's shapes go to XDMF (-o).
      if (!uff->empty() && solid)
        throw UsageError("--uff = " + *uff + ": mode shapes in UFF are written for the beam models (lumped, eb, "
                         "eb-modal); for " + option_keyword(run.parameters().structure.model) + " use -o (HDF5 + XDMF)");
      try
      {
        // structure/modes = auto: the K that serves every frequency of sweep/frequencies, the
        // band the modes are for (each point of a fresh sweep may keep fewer), with the case's fill.
        fem::StructureInputs c = coupling::structure_inputs(run.parameters());
        outcome.chosen = coupling::resolve_modes(c, run.parameters().sweep.frequency_list(),
                                                 coupling::fill_load(run.parameters()),
                                                 case_reference_modes(run.parameters()));
        outcome.report = describe_case_modes(run.parameters(), c, outcome.shapes);
        if (*measure)
          outcome.probe = measure_case_stable_step(run.parameters(), c);
      }
      catch (const std::invalid_argument& e)
      {
        throw UsageError(e.what());
      }
      // The results file only once the structure is built: a missing or unreadable mesh leaves none.
      ResultsFile* results = run.results();
      run.print_summary(modes_summary(outcome));
      if (!run.json() && !run.quiet())
        print_modes(outcome);
      if (results != nullptr)
        write_modes(*results, outcome, run.record());
      if (!uff->empty())
        write_modes_uff(*uff, *outcome.report.beam);
    });
  }
} // namespace pdamp
