// `pdamp bench`: the shaken-cavity benchmark (README.md, "Shaken-cavity benchmark"). For the 1, 64 and 512 fills from
// the start files apps/cases/peers/data.fill*: pdamp with hertz-mindlin (the peers' law) and with
// olson, and, when `lmp` is installed, LAMMPS on the same scene (bench/in.lammps) in the same
// invocation: us/step of both, their ratio, and the power the walls put into the bed over the
// first 0.1 s of shaking.
#include "apps/commands.h"
#include "apps/lammps_peer.h"
#include "apps/run_context.h"
#include "dem/initial_fill.h"
#include "dem/shake.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

namespace pdamp
{
  namespace
  {
    /// The peers' scene: their box (9.45 x 6.68 x 9.45 mm, corner at the file origin), their law
    /// (E = 206.8 GPa, Tsuji e = 0.8, Mindlin, mu = 0.3, the pair coefficients on the walls),
    /// settle 0.02 s at rest, then z = A (1 - cos wt), 5 g at 40 Hz, for 0.1 s.
    dem::ShakeSetup peers_scene(const std::string& law, const double dt, const double duration)
    {
      dem::ShakeSetup setup;
      setup.shake.form                      = dem::ShakeForm::one_minus_cos;
      setup.shake.amplitude                 = 7.765318840e-4;
      setup.shake.frequency                 = 40.0;
      setup.shake.duration                  = duration;
      setup.shake.window                    = duration;
      setup.stepper.material                = dem::MaterialParameters{};
      setup.stepper.material.contact_law    = law;
      setup.stepper.material.wall_stiffness = dem::WallStiffness::pair;
      setup.stepper.inside_size             = Eigen::Vector3d(9.45e-3, 6.68e-3, 9.45e-3);
      setup.stepper.dt                      = dt;
      setup.settle_s                        = 0.02;
      return setup;
    }

    dem::LammpsData read_fill(const std::string& path)
    {
      std::ifstream in(path);
      if (!in)
        throw UsageError("bench: cannot read start file '" + path + "' (see --start-dir)");
      return dem::read_lammps_data(in);
    }

    struct BenchOptions
    {
      std::string start_dir = PDAMP_SOURCE_DIR "/apps/cases/peers";
      std::string deck      = PDAMP_SOURCE_DIR "/bench/in.lammps";
      std::vector<unsigned int> fills{1, 64, 512};
      double      duration  = 0.1;
      unsigned int repeat   = 3;
      bool        no_lammps = false;
    };
  } // namespace

  void register_bench_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("bench", "Shaken-cavity benchmark against LAMMPS (1, 64, 512 spheres)");
    auto  options = std::make_shared<CommonOptions>();
    auto  bench   = std::make_shared<BenchOptions>();
    add_common_options(*command, *options);
    command->add_option("--start-dir", bench->start_dir, "Directory with data.fill1, data.fill64, data.fill512");
    command->add_option("--deck", bench->deck, "The LAMMPS deck");
    command->add_option("--fills", bench->fills, "Fills to run")->check(CLI::IsMember({1u, 64u, 512u}));
    command->add_option("--duration", bench->duration, "Shaking time after the 0.02 s settling [s]")
      ->check(CLI::PositiveNumber);
    command->add_option("--repeat", bench->repeat, "Timing runs of each code per fill; the fastest counts")
      ->check(CLI::Range(1u, 100u));
    command->add_flag("--no-lammps", bench->no_lammps, "Do not run the LAMMPS peer");
    command->callback([options, bench, command_line] {
      RunContext   run(*options, "bench", command_line);
      const double dt  = run.parameters().time.dt;
      const bool   lmp = !bench->no_lammps && lammps_available();
      JsonObject   fills;
      if (!run.json())
        std::cout << "fill  pdamp us/step  LAMMPS us/step  ratio  pdamp P [W]   LAMMPS P [W]  P diff  olson us/step\n";
      for (const unsigned int n : bench->fills)
      {
        const std::string     start  = bench->start_dir + "/data.fill" + std::to_string(n);
        const dem::LammpsData data   = read_fill(start);
        const auto            hm     = peers_scene("hertz-mindlin", dt, bench->duration);
        const auto            ol     = peers_scene("olson", dt, bench->duration);
        const auto            centre = 0.5 * hm.stepper.inside_size;
        const LammpsScene     scene{bench->deck, start, data.atoms.front().diameter, dt, 0.02, bench->duration};
        // Timing runs alternate between pdamp and LAMMPS and each keeps its fastest: on a shared
        // machine a run is only ever slowed by other load, so the minimum is the least disturbed
        // figure of each, taken under the same conditions. The runs are deterministic: the power
        // is the same in every repeat.
        dem::ShakeResult r_hm{}, r_ol{};
        double           us_hm = INFINITY, us_ol = INFINITY, us_lmp = INFINITY;
        for (unsigned int k = 0; k < bench->repeat; ++k)
        {
          r_hm  = dem::run_shake(hm, dem::particles_from_lammps(data, centre, false));
          us_hm = std::min(us_hm, r_hm.us_per_step);
          if (lmp)
            us_lmp = std::min(us_lmp, lammps_us_per_step(scene));
          r_ol  = dem::run_shake(ol, dem::particles_from_lammps(data, centre, false));
          us_ol = std::min(us_ol, r_ol.us_per_step);
        }
        const double p_lmp = lmp ? lammps_input_power(scene) : NAN;

        JsonObject fill;
        fill.add("us_per_step", us_hm).add("power_w", r_hm.input_power_w);
        if (lmp)
          fill.add("lammps_us_per_step", us_lmp).add("ratio_vs_lammps", us_lmp / us_hm).add("lammps_power_w", p_lmp);
        fill.add("olson_us_per_step", us_ol).add("olson_power_w", r_ol.input_power_w);
        fills.add(std::to_string(n), fill);
        if (!run.json())
        {
          if (lmp)
            std::printf("%4u  %13.3f  %14.3f  %5.2f  %12.5e  %12.5e  %+5.2f%%  %13.3f\n", n, us_hm, us_lmp,
                        us_lmp / us_hm, r_hm.input_power_w, p_lmp, 100.0 * (r_hm.input_power_w / p_lmp - 1.0), us_ol);
          else
            std::printf("%4u  %13.3f  %14s  %5s  %12.5e  %12s  %6s  %13.3f\n", n, us_hm, "-", "-",
                        r_hm.input_power_w, "-", "-", us_ol);
          std::fflush(stdout);
        }
      }
      if (!lmp && !run.json())
        std::cout << "(LAMMPS not run: " << (bench->no_lammps ? "--no-lammps" : "`lmp` not found; apt-get install lammps")
                  << ")\n";
      JsonObject summary;
      summary.add("fills", fills).add("dt_s", dt).add("lammps", lmp).add("repeats", static_cast<unsigned long long>(bench->repeat));
      run.print_summary(summary);
    });
  }
} // namespace pdamp
