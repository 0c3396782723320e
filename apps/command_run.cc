// `pdamp run`: the structure driven harmonically at drive/frequency until steady state
// (fem/steady_state.h). Particles join in the coupling issue; this runs the structure alone.
#include "apps/commands.h"
#include "apps/run_context.h"
#include "apps/structure_case.h"
#include "fem/drive_calibration.h"
#include "fem/steady_state.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <memory>

namespace pdamp
{
  void register_run_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("run", "Drive the structure at drive/frequency until steady state");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    command->callback([options, command_line] {
      RunContext            run(*options, "run", command_line);
      const CaseParameters& p = run.parameters();

      fem::SteadyOptions steady;
      steady.window_cycles = p.steady.window_cycles;
      steady.tolerance     = p.steady.tolerance;
      steady.min_time      = p.time.min;
      steady.max_time      = p.time.max;

      fem::SteadyResult r;
      double            force = 0.0;
      const auto        start = std::chrono::steady_clock::now();
      try
      {
        force = fem::level_tip_force(p.drive.level, p.drive.force, fem::calibrated_tip_force(p.beam, p.cavity));
        auto structure = fem::make_structure(structure_case(p));
        r = fem::run_steady_harmonic(*structure, fem::HarmonicDrive{force, p.drive.frequency}, p.time.dt, steady);
      }
      catch (const std::invalid_argument& e)
      {
        throw UsageError(e.what()); // a step above the stable step, an inconsistent case
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

      JsonObject summary;
      summary.add("model", p.structure.model)
        .add("frequency_hz", p.drive.frequency)
        .add("tip_force_n", force)
        .add("tip_amplitude_m", r.tip_amplitude)
        .add("tip_phase_rad", r.tip_phase)
        .add("tip_amplitude_accel_m", r.tip_amplitude_from_rms)
        .add("converged", r.converged)
        .add("simulated_time_s", r.simulated_time)
        .add("steps", static_cast<unsigned long long>(r.steps))
        .add("wall_time_s", wall)
        .add("energy_residual", r.energy_residual_relative)
        .add("energy_residual_j", r.energy_residual);
      run.print_summary(summary);
      if (!run.json() && !run.quiet())
        std::cout << p.structure.model << " at " << p.drive.frequency << " Hz, tip force " << force
                  << " N: tip amplitude " << r.tip_amplitude << " m, phase " << r.tip_phase << " rad, "
                  << (r.converged ? "steady" : "NOT steady") << " after " << r.simulated_time << " s ("
                  << r.steps << " steps, " << wall << " s wall), energy residual " << r.energy_residual_relative
                  << " of the drive work\n";
      if (ResultsFile* results = run.results())
      {
        results->write_scalar("summary/frequency", p.drive.frequency, "Hz");
        results->write_scalar("summary/tip_force", force, "N");
        results->write_scalar("summary/tip_amplitude", r.tip_amplitude, "m");
        results->write_scalar("summary/tip_phase", r.tip_phase, "rad");
        results->write_scalar("summary/tip_amplitude_accel", r.tip_amplitude_from_rms, "m");
        results->write_scalar("summary/simulated_time", r.simulated_time, "s");
        results->write_scalar("summary/energy_residual", r.energy_residual, "J");
      }
      if (!r.converged && !run.quiet())
        std::cerr << "pdamp: warning: not steady within time/max = " << p.time.max << " s (last change "
                  << r.last_change << ")\n";
    });
  }
} // namespace pdamp
