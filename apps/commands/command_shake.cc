// `pdamp shake`: the fill settles in the cavity at rest, then the cavity follows z(t)
// (dem/shake.h). Time series and particle snapshots go to the results file.
#include "apps/commands/commands.h"
#include "apps/output/particle_snapshots.h"
#include "apps/output/shake_output.h"
#include "apps/session/checkpointing.h"
#include "apps/session/progress.h"
#include "apps/session/run_context.h"
#include "coupling/shaken_cavity.h"
#include "dem/shake.h"

#include <CLI/CLI.hpp>

#include <memory>

namespace pdamp
{
  void register_shake_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("shake", "The fill in the cavity on a prescribed vertical motion z(t)");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    auto checkpoint_options = std::make_shared<CheckpointOptions>();
    add_checkpoint_options(*command, *checkpoint_options);
    command->callback([options, command_line, checkpoint_options] {
      RunContext                      run(*options, "shake", command_line);
      const coupling::CaseParameters& p = run.parameters();

      // Inputs first (the fill, its start file, the step), then the results file.
      coupling::ShakenCavity      cavity = coupling::assemble_shaken_cavity(p);
      dem::ShakeSetup&            setup  = cavity.setup;
      const coupling::StepChoice& step   = cavity.step;
      if (!run.quiet())
        coupling::warn_if_coarse(step, p);
      Checkpointer checkpointer(*checkpoint_options, run);
      ResultsFile* results       = run.results();
      setup.sample_interval_s    = results != nullptr ? p.shake.sample_interval : 0.0;

      ShakeSeries       series;
      ParticleSnapshots snapshots(p.shake.snapshot_interval);
      const auto        write_series = [&] {
        if (results != nullptr)
        {
          series.write(*results);
          snapshots.write(*results);
        }
      };
      // The archive: the samples first, then the shake's state (dem/shake.h).
      const auto save_samples = [&](StateArchive& a) {
        a.expect_equal(results != nullptr, "samples (-o given)");
        series.checkpoint(a);
        snapshots.checkpoint(a);
      };
      setup.restore       = checkpointer.restore(save_samples);
      setup.at_checkpoint = checkpointer.at_safe_point(save_samples, write_series);
      setup.on_sample = [&](const dem::ShakeSample& s) {
        series.add(s);
        if (s.particles != nullptr)
          snapshots.offer(s.time_s, *s.particles, *s.cavity);
      };
      Progress progress("shake " + std::to_string(p.particles.count) + " spheres", run.quiet() || run.json());
      setup.on_progress = [&](const double fraction) { progress.update(fraction); };

      dem::ShakeResult r;
      try
      {
        r = dem::run_shake(setup, std::move(cavity.fill));
      }
      catch (const Interrupted&)
      {
        throw; // the samples and the checkpoint are written
      }
      catch (const RunFailure&)
      {
        write_series(); // a checkpoint that cannot be written: the samples so far are kept
        throw;
      }
      catch (const std::invalid_argument& e)
      {
        throw UsageError(e.what()); // a restart file for another case
      }
      catch (const std::exception& e)
      {
        write_series(); // whatever was sampled before the failure is kept
        throw RunFailure(std::string("shake: ") + e.what());
      }
      progress.finish();
      coupling::warn_if_under_resolved(r.n_fast_closings, step.dt, run.quiet());

      run.print_summary(shake_summary(r, step));
      if (!run.json() && !run.quiet())
        print_shake(r, p);
      if (results != nullptr)
      {
        write_series();
        write_shake_summary(*results, r);
      }
      checkpointer.finished();
    });
  }
} // namespace pdamp
