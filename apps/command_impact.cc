// `pdamp impact`: one sphere against a wall or an identical sphere (dem/impact.h).
#include "apps/commands.h"
#include "apps/run_context.h"
#include "dem/impact.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace pdamp
{
  void register_impact_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("impact", "One sphere against a wall or an identical sphere");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    command->callback([options, command_line] {
      RunContext            run(*options, "impact", command_line);
      const CaseParameters& p = run.parameters();
      ResultsFile*          results = run.results();

      dem::ImpactResult r;
      try
      {
        r = dem::run_impact(p.impact, p.material, p.particles.diameter, p.time.dt);
      }
      catch (const std::runtime_error& e)
      {
        throw RunFailure(std::string("impact: ") + e.what());
      }

      JsonObject summary;
      summary.add("restitution", r.restitution)
        .add("contact_time_s", r.contact_time_s)
        .add("max_force_n", r.max_force_n)
        .add("max_overlap_m", r.max_overlap_m)
        .add("tangential_restitution", r.tangential_restitution)
        .add("rebound_spin_rad_s", r.rebound_spin_rad_s)
        .add("hertz_collision_time_s", r.collision_time_s)
        .add("steps", static_cast<unsigned long long>(r.steps));
      run.print_summary(summary);
      if (!run.json() && !run.quiet())
        std::cout << "impact (" << p.material.contact_law << ", " << option_keyword(p.impact.target) << ", "
                  << p.impact.speed
                  << " m/s, " << p.impact.angle_deg << " deg): restitution " << r.restitution << ", contact "
                  << r.contact_time_s * 1e6 << " us (" << r.contact_time_s / p.time.dt << " steps), max force "
                  << r.max_force_n << " N, max overlap " << r.max_overlap_m * 1e6 << " um\n";
      if (results != nullptr)
      {
        results->write_scalar("summary/restitution", r.restitution, "1");
        results->write_scalar("summary/contact_time", r.contact_time_s, "s");
        results->write_scalar("summary/max_force", r.max_force_n, "N");
        results->write_scalar("summary/max_overlap", r.max_overlap_m, "m");
        results->write_scalar("summary/tangential_restitution", r.tangential_restitution, "1");
        results->write_scalar("summary/rebound_spin", r.rebound_spin_rad_s, "rad/s");
        results->write_scalar("summary/hertz_collision_time", r.collision_time_s, "s");
        results->write_scalar("summary/steps", static_cast<double>(r.steps), "1");
      }
    });
  }
} // namespace pdamp
