// `pdamp impact`: one sphere against a wall or an identical sphere (dem/impact.h); with
// --dt-list the same impact at each step of a list, for convergence studies in one process
// (scripts/speed_accuracy.py: a process start costs ~0.5 s, an impact milliseconds).
#include "apps/commands/commands.h"
#include "apps/session/run_context.h"
#include "core/number_list.h"
#include "core/scene_defaults.h"
#include "dem/impact.h"
#include "dem/step_accuracy.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <limits>
#include <string>
#include <iostream>
#include <memory>

namespace pdamp
{
  namespace
  {
    /// The impact at step dt, an impact that does not end as a RunFailure (exit 1).
    dem::ImpactResult impact_at(const coupling::CaseParameters& p, const double dt)
    {
      try
      {
        return dem::run_impact(p.impact, p.material, p.particles.diameter, dt);
      }
      catch (const std::runtime_error& e)
      {
        throw RunFailure(std::string("impact: ") + e.what());
      }
    }

    /// The results of a step list, one value per step; a step whose impact failed (a run-time
    /// guard stopped it) has NaN values (null in JSON) and its message in `failure`.
    struct ImpactSeries
    {
      std::vector<double> dt, restitution, contact_time, max_force, max_overlap, tangential_restitution,
        rebound_spin, steps, wall_time;
      std::vector<std::string> failure;
      double collision_time = std::numeric_limits<double>::quiet_NaN(); ///< NaN (null) until a step succeeds

      void add_failure(const double step, const std::string& why, const double seconds)
      {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        dt.push_back(step);
        for (auto* v : {&restitution, &contact_time, &max_force, &max_overlap, &tangential_restitution, &rebound_spin,
                        &steps})
          v->push_back(nan);
        wall_time.push_back(seconds);
        failure.push_back(why);
      }

      void add(const double step, const dem::ImpactResult& r, const double seconds)
      {
        dt.push_back(step);
        restitution.push_back(r.restitution);
        contact_time.push_back(r.contact_time_s);
        max_force.push_back(r.max_force_n);
        max_overlap.push_back(r.max_overlap_m);
        tangential_restitution.push_back(r.tangential_restitution);
        rebound_spin.push_back(r.rebound_spin_rad_s);
        steps.push_back(static_cast<double>(r.steps));
        wall_time.push_back(seconds);
        failure.emplace_back();
        collision_time = r.collision_time_s;
      }
    };

    void run_step_list(RunContext& run, const std::string& dt_list)
    {
      const coupling::CaseParameters& p = run.parameters();
      ImpactSeries          s;
      std::vector<double> steps;
      try
      {
        steps = parse_number_list(dt_list, "--dt-list");
        for (const double dt : steps)
          if (!(dt < 1.0))
            reject_parameter("--dt-list", dt_list, "steps must be below 1 s");
      }
      catch (const std::invalid_argument& e)
      {
        throw UsageError(e.what());
      }
      // A step list is a convergence and stability experiment: a step whose impact a guard stops
      // (dem/contact_guard.h) is a result of it, recorded, and the list goes on; the command then
      // exits 1 with the first failure's message, after writing everything.
      std::size_t n_failed = 0;
      std::string first_failure;
      for (const double dt : steps)
      {
        const auto start   = std::chrono::steady_clock::now();
        auto       seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
        try
        {
          const dem::ImpactResult r = dem::run_impact(p.impact, p.material, p.particles.diameter, dt);
          s.add(dt, r, seconds());
        }
        catch (const std::runtime_error& e)
        {
          s.add_failure(dt, e.what(), seconds());
          if (n_failed++ == 0)
            first_failure = std::string("impact at time/dt = ") + std::to_string(dt) + " s: " + e.what();
        }
      }
      std::vector<double> predicted;
      for (const double dt : s.dt)
        predicted.push_back(dem::predicted_impact_error(p.material, s.collision_time / dt));
      JsonObject summary;
      summary.add("dt_s", s.dt)
        .add("restitution", s.restitution)
        .add("contact_time_s", s.contact_time)
        .add("max_force_n", s.max_force)
        .add("max_overlap_m", s.max_overlap)
        .add("tangential_restitution", s.tangential_restitution)
        .add("rebound_spin_rad_s", s.rebound_spin)
        .add("steps", s.steps)
        .add("wall_time_s", s.wall_time)
        .add("failure", s.failure)
        .add("predicted_error", predicted)
        .add("hertz_collision_time_s", s.collision_time)
        // What a run of this impact's speed would refuse (below 3 steps per contact) and what
        // time/dt = auto would take for time/accuracy (coupling/step_choice.h).
        .add("refused_above_dt_s", s.collision_time / dem::min_steps_per_contact)
        .add("auto_dt_s", s.collision_time / dem::steps_for_accuracy(p.material, p.time.accuracy));
      run.print_summary(summary);
      if (!run.json() && !run.quiet())
        for (std::size_t k = 0; k < s.dt.size(); ++k)
          std::cout << "dt " << s.dt[k] << " s: restitution " << s.restitution[k] << ", contact "
                    << s.contact_time[k] * 1e6 << " us (" << s.contact_time[k] / s.dt[k] << " steps), max force "
                    << s.max_force[k] << " N\n";
      if (ResultsFile* results = run.results(); results != nullptr)
      {
        results->write("dt_list/dt", s.dt, "s");
        results->write("dt_list/restitution", s.restitution, "1");
        results->write("dt_list/contact_time", s.contact_time, "s");
        results->write("dt_list/max_force", s.max_force, "N");
        results->write("dt_list/max_overlap", s.max_overlap, "m");
        results->write("dt_list/tangential_restitution", s.tangential_restitution, "1");
        results->write("dt_list/rebound_spin", s.rebound_spin, "rad/s");
        results->write("dt_list/steps", s.steps, "1");
        results->write("dt_list/wall_time", s.wall_time, "s");
        results->write_scalar("summary/hertz_collision_time", s.collision_time, "s");
      }
      if (n_failed > 0)
      {
        run.close_results(); // what it holds is complete: closed before the exception, not in it
        throw RunFailure(first_failure + (n_failed > 1 ? " (and " + std::to_string(n_failed - 1) + " more steps)" : ""));
      }
    }
  } // namespace

  void register_impact_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("impact", "One sphere against a wall or an identical sphere");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    auto dt_list = std::make_shared<std::string>();
    command->add_option("--dt-list", *dt_list,
                        "Run the impact at each of these steps instead of time/dt (e.g. '1e-8, 1e-7, 5e-7' [s]); "
                        "JSON and -o then hold one value per step");
    command->callback([options, command_line, dt_list] {
      RunContext run(*options, "impact", command_line);
      if (!dt_list->empty())
      {
        run_step_list(run, *dt_list);
        return;
      }
      const coupling::CaseParameters& p  = run.parameters();
      double                dt = p.time.dt;
      if (p.time.dt_auto)
      {
        // The impact's own speed is the fastest: its Hertz estimate (from a first impact at the
        // scene's default step) over the steps time/accuracy asks for.
        const double t_c = impact_at(p, scene_defaults::time_step).collision_time_s;
        dt               = t_c / dem::steps_for_accuracy(p.material, p.time.accuracy);
      }
      ResultsFile*            results = run.results();
      const dem::ImpactResult r       = impact_at(p, dt);
      // Any step runs here (this is the experiment that measures the step's error), but a
      // coarse one is said to be coarse: at 30 m/s and 2 us the "restitution" is 34.
      const double predicted = dem::predicted_impact_error(p.material, r.collision_time_s / dt);
      if (predicted > p.time.accuracy && !run.quiet())
        std::cerr << "pdamp: warning: time/dt = " << dt << " s resolves this contact (elastic Hertz "
                  << r.collision_time_s << " s) in " << r.collision_time_s / dt
                  << " steps: predicted error of the energy lost up to " << 100.0 * predicted << " %\n";

      JsonObject summary;
      summary.add("restitution", r.restitution)
        .add("contact_time_s", r.contact_time_s)
        .add("max_force_n", r.max_force_n)
        .add("max_overlap_m", r.max_overlap_m)
        .add("tangential_restitution", r.tangential_restitution)
        .add("rebound_spin_rad_s", r.rebound_spin_rad_s)
        .add("hertz_collision_time_s", r.collision_time_s)
        .add("steps", static_cast<unsigned long long>(r.steps))
        .add("dt_s", dt)
        .add("dt_auto", p.time.dt_auto)
        .add("predicted_dt_error", predicted);
      run.print_summary(summary);
      if (!run.json() && !run.quiet())
        std::cout << "impact (" << p.material.contact_law << ", " << option_keyword(p.impact.target) << ", "
                  << p.impact.speed
                  << " m/s, " << p.impact.angle_deg << " deg): restitution " << r.restitution << ", contact "
                  << r.contact_time_s * 1e6 << " us (" << r.contact_time_s / dt << " steps), max force "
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
