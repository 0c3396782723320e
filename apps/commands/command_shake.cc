// `pdamp shake`: the fill settles in the cavity at rest, then the cavity follows z(t)
// (dem/shake.h). Time series and particle snapshots go to the results file.
#include "apps/output/case_resolution.h"
#include "apps/session/checkpointing.h"
#include "apps/commands/commands.h"
#include "apps/output/particle_snapshots.h"
#include "apps/session/progress.h"
#include "apps/session/run_context.h"
#include "coupling/shaken_cavity.h"
#include "core/constants.h"
#include "dem/shake.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <limits>
#include <memory>

namespace pdamp
{
  namespace
  {
    /// The time series, kept as columns for the results file.
    struct Series
    {
      std::vector<double> time, z, vz, fx, fy, fz, work_walls, dissipated_normal, dissipated_pp, dissipated_pw,
        kinetic, residual;
      std::vector<int> n_contacts;

      void add(const dem::ShakeSample& s)
      {
        time.push_back(s.time_s);
        z.push_back(s.cavity_z_m);
        vz.push_back(s.cavity_vz_m_s);
        fx.push_back(s.wall_force_n.x());
        fy.push_back(s.wall_force_n.y());
        fz.push_back(s.wall_force_n.z());
        work_walls.push_back(s.ledger.work_walls);
        dissipated_normal.push_back(s.ledger.dissipated_normal);
        dissipated_pp.push_back(s.ledger.dissipated_friction_pp);
        dissipated_pw.push_back(s.ledger.dissipated_friction_pw);
        kinetic.push_back(s.ledger.kinetic_translational + s.ledger.kinetic_rotational);
        residual.push_back(s.ledger.residual());
        n_contacts.push_back(static_cast<int>(s.n_contacts));
      }

      /** @brief Save or restore the samples so far (core/state_archive.h). */
      void checkpoint(StateArchive& a)
      {
        a(time, z, vz, fx, fy, fz, work_walls, dissipated_normal, dissipated_pp, dissipated_pw, kinetic, residual,
          n_contacts);
      }

      void write(ResultsFile& f) const
      {
        f.write("series/time", time, "s");
        f.write("series/cavity_z", z, "m");
        f.write("series/cavity_vz", vz, "m/s");
        f.write("series/wall_force_x", fx, "N");
        f.write("series/wall_force_y", fy, "N");
        f.write("series/wall_force_z", fz, "N");
        f.write("series/work_walls", work_walls, "J");
        f.write("series/dissipated_normal", dissipated_normal, "J");
        f.write("series/dissipated_friction_pp", dissipated_pp, "J");
        f.write("series/dissipated_friction_pw", dissipated_pw, "J");
        f.write("series/kinetic", kinetic, "J");
        f.write("series/energy_residual", residual, "J");
        f.write_integers("series/n_contacts", n_contacts, "1");
      }
    };
  } // namespace

  void register_shake_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("shake", "The fill in the cavity on a prescribed vertical motion z(t)");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    auto checkpoint_options = std::make_shared<CheckpointOptions>();
    add_checkpoint_options(*command, *checkpoint_options);
    command->callback([options, command_line, checkpoint_options] {
      RunContext            run(*options, "shake", command_line);
      const coupling::CaseParameters& p = run.parameters();

      // Inputs first (the fill, its start file, the step), then the results file.
      coupling::ShakenCavity    cavity    = coupling::assemble_shaken_cavity(p);
      dem::ShakeSetup&          setup     = cavity.setup;
      const coupling::StepChoice& step    = cavity.step;
      if (!run.quiet())
        coupling::warn_if_coarse(step, p);
      Checkpointer checkpointer(*checkpoint_options, run);
      ResultsFile* results       = run.results();
      setup.sample_interval_s    = results != nullptr ? p.shake.sample_interval : 0.0;

      Series            series;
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

      JsonObject by_mechanism;
      by_mechanism.add("normal", r.power_by_mechanism_w.normal_w)
        .add("friction_particle_particle", r.power_by_mechanism_w.friction_pp_w)
        .add("friction_particle_wall", r.power_by_mechanism_w.friction_pw_w);
      JsonObject summary;
      summary.add("power_w", r.power_w)
        .add("power_by_mechanism_w", by_mechanism)
        .add("input_power_w", r.input_power_w)
        .add("wall_force_rms_n", r.wall_force_rms_n)
        .add("energy_residual_j", r.energy_residual_j)
        .add("n_particles", static_cast<unsigned long long>(r.n_particles))
        .add("steps", static_cast<unsigned long long>(r.steps))
        .add("neighbour_rebuilds", static_cast<unsigned long long>(r.n_rebuilds))
        .add("under_resolved_contacts", static_cast<unsigned long long>(r.n_fast_closings))
        .add("largest_wall_closing_speed_m_s", r.largest_closing.wall)
        .add("largest_pair_closing_speed_m_s", r.largest_closing.pair)
        .add("us_per_step", r.us_per_step);
      add_step_choice(summary, step);
      run.print_summary(summary);
      if (!run.json() && !run.quiet())
        std::cout << "shake " << r.n_particles << " spheres (" << p.material.contact_law << "), "
                  << p.shake.frequency << " Hz: dissipated " << r.power_w * 1e3 << " mW (normal "
                  << r.power_by_mechanism_w.normal_w * 1e3 << ", friction p-p "
                  << r.power_by_mechanism_w.friction_pp_w * 1e3 << ", p-w "
                  << r.power_by_mechanism_w.friction_pw_w * 1e3 << "), wall force rms " << r.wall_force_rms_n
                  << " N, residual " << r.energy_residual_j << " J, " << r.steps << " steps at " << r.us_per_step
                  << " us/step\n";
      if (results != nullptr)
      {
        write_series();
        results->write_scalar("summary/power", r.power_w, "W");
        results->write_scalar("summary/power_normal", r.power_by_mechanism_w.normal_w, "W");
        results->write_scalar("summary/power_friction_pp", r.power_by_mechanism_w.friction_pp_w, "W");
        results->write_scalar("summary/power_friction_pw", r.power_by_mechanism_w.friction_pw_w, "W");
        results->write_scalar("summary/input_power", r.input_power_w, "W");
        results->write_scalar("summary/wall_force_rms", r.wall_force_rms_n, "N");
        results->write_scalar("summary/energy_residual", r.energy_residual_j, "J");
        results->write_scalar("summary/wall_time_per_step", 1e-6 * r.us_per_step, "s"); // SI, as every dataset
      }
      checkpointer.finished();
    });
  }
} // namespace pdamp
