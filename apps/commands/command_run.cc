// `pdamp run`: the structure with the damper at its tip, driven at drive/frequency until steady
// state (coupling/frequency_point.h). Without simulated particles (particles/count = 0, or a
// rigid fill) it is the structure alone.
#include "apps/commands/commands.h"
#include "apps/output/point_summary.h"
#include "apps/output/run_output.h"
#include "apps/output/run_series.h"
#include "apps/output/uff_export.h"
#include "apps/session/checkpointing.h"
#include "apps/session/progress.h"
#include "apps/session/run_context.h"
#include "apps/setup/structure_builder.h"
#include "coupling/damped_structure.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <limits>
#include <memory>
#include <optional>

namespace pdamp
{
  void register_run_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("run", "Drive the structure and damper at drive/frequency until steady state");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    auto uff    = std::make_shared<std::string>();
    auto export_options = std::make_shared<RunSeriesOptions>();
    add_uff_option(*command, *uff);
    command
      ->add_option("--samples-per-cycle", export_options->samples_per_cycle,
                   "Time series of -o and --uff: samples per drive cycle (about; every m-th structure step)")
      ->check(CLI::Range(4u, 100000u))
      ->capture_default_str();
    command
      ->add_option("--snapshot-cycles", export_options->snapshot_cycles,
                   "Snapshots of -o (beam, particles; XDMF): the last this many drive cycles, 20 per cycle; 0: none")
      ->check(CLI::Range(0u, 1000u))
      ->capture_default_str();
    auto checkpoint_options = std::make_shared<CheckpointOptions>();
    add_checkpoint_options(*command, *checkpoint_options);
    command->callback([options, command_line, uff, export_options, checkpoint_options] {
      RunContext                      run(*options, "run", command_line);
      const coupling::CaseParameters& p = run.parameters();
      // The case is checked in full (structure, fill, step, restart file) before the results
      // file exists.
      coupling::DampedStructure coupled(p, {p.drive.frequency}, case_structure_factory(p), case_reference_modes(p));
      if (!run.quiet())
        coupling::warn_if_coarse(coupled.step_choice(), p);
      Checkpointer checkpointer(*checkpoint_options, run);
      ResultsFile* results = run.results();
      Progress              progress("run " + std::string(option_keyword(p.structure.model)) + " at " + JsonObject::number(p.drive.frequency) +
                                       " Hz",
                                     run.quiet() || run.json());
      const Eigen::Vector3d    tip_rest = coupled.structure().attachment_motion().position_world;
      std::optional<RunSeries> series;
      if (results != nullptr || !uff->empty())
        series.emplace(p.drive.frequency, coupled.tip_force(), *export_options, coupled.structure());
      const auto on_step = [&](const double t, const fem::Structure& s) {
        series->on_step(t, s, coupled.fill());
      };
      const auto write_series = [&] {
        if (results != nullptr)
          series->write(*results);
        if (!uff->empty())
          write_run_uff(*uff, *series, tip_rest, option_keyword(p.structure.model), p.drive.frequency);
      };
      // The archive: the series first (whether there are any must agree), then the point's state.
      const auto save_series = [&](StateArchive& a) {
        a.expect_equal(series.has_value(), "time series (-o or --uff given)");
        if (series)
          series->checkpoint(a);
      };
      coupling::PointCheckpoint checkpoint;
      checkpoint.restore      = checkpointer.restore(save_series);
      checkpoint.at_cycle_end = checkpointer.at_safe_point(save_series, [&] {
        if (series) // a signal: the series so far are kept, as after a failure
          write_series();
      });
      coupling::PointResult r;
      try
      {
        r = coupled.run(p.drive.frequency, p.time.start, [&](const double f) { progress.update(f); },
                        series ? std::function<void(double, const fem::Structure&)>(on_step)
                               : std::function<void(double, const fem::Structure&)>(),
                        checkpoint);
      }
      catch (const RunFailure&)
      {
        if (series) // the series so far are kept
          write_series();
        throw;
      }
      progress.finish();
      coupling::warn_if_under_resolved(r.fast_closings, coupled.step_choice().dt, run.quiet());
      if (series)
        write_series();

      run.print_summary(run_summary(r, coupled));
      if (!run.json() && !run.quiet())
        print_run(r, coupled);
      if (results != nullptr)
        write_point(*results, "summary", r);
      if (!r.converged && !run.quiet())
        std::cerr << "pdamp: warning: not steady within time/max = " << p.time.max << " s\n";
      checkpointer.finished();
    });
  }
} // namespace pdamp
