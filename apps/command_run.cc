// `pdamp run`: the structure with the damper at its tip, driven at drive/frequency until steady
// state (coupling/frequency_point.h). Without particles (particles/count = 0, or
// particles/rigid) it is the structure alone.
#include "apps/commands.h"
#include "apps/coupled_case.h"
#include "apps/point_summary.h"
#include "apps/progress.h"
#include "apps/run_context.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace pdamp
{
  void register_run_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("run", "Drive the structure and damper at drive/frequency until steady state");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    command->callback([options, command_line] {
      RunContext            run(*options, "run", command_line);
      const CaseParameters& p = run.parameters();
      ResultsFile*          results = run.results();
      CoupledCase           coupled(p);
      Progress              progress("run " + p.structure.model + " at " + JsonObject::number(p.drive.frequency) +
                                       " Hz",
                                     run.quiet() || run.json());
      const auto r = coupled.run(p.drive.frequency, [&](const double f) { progress.update(f); });
      progress.finish();

      JsonObject summary = point_summary(r);
      summary.add("model", p.structure.model).add("tip_force_n", coupled.tip_force());
      run.print_summary(summary);
      if (!run.json() && !run.quiet())
        std::cout << p.structure.model << (coupled.has_particles() ? " + damper" : "") << " at " << r.frequency_hz
                  << " Hz, tip force " << coupled.tip_force() << " N: tip amplitude " << r.tip_amplitude_m
                  << " m, phase " << r.tip_phase_rad << " rad, " << (r.converged ? "steady" : "NOT steady")
                  << " after " << r.simulated_time_s << " s (" << r.steps << " steps, " << r.wall_time_s
                  << " s wall), energy residual " << r.total.residual() << " J of " << r.total.drive_work
                  << " J put in\n";
      if (results != nullptr)
        write_point(*results, "summary", r);
      if (!r.converged && !run.quiet())
        std::cerr << "pdamp: warning: not steady within time/max = " << p.time.max << " s\n";
    });
  }
} // namespace pdamp
