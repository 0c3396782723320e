// `pdamp bench`: speed in the regimes damper runs spend their time in (docs/benchmarks/README.md).
// Shaken-cavity scenes on the peers' box, law and start files (apps/cases/peers/data.fill*):
//   gas   - settle 0.02 s, then 5 g at 40 Hz: a granular gas, few contacts at a time;
//   dense - settle 0.1 s, then A = 1e-9 m: a resting bed, ~2-3 enduring contacts per sphere;
//   ride  - settle 0.1 s, then 0.8 g at 40 Hz: the bed rides along (below 1 g nothing lifts off);
// pdamp with hertz-mindlin (the peers' law) and olson, and LAMMPS (bench/in.lammps) on the same
// scene and start file in the same invocation; plus `coupled`: the lumped beam with the 64 and
// 512 fills at the 400mV resonance (37.5 Hz), against the same DEM steps replayed alone.
#include "apps/commands/commands.h"
#include "apps/setup/structure_builder.h"
#include "coupling/damped_structure.h"
#include "apps/session/lammps_peer.h"
#include "apps/setup/parameter_file.h"
#include "apps/session/run_context.h"
#include "core/constants.h"
#include "dem/initial_fill.h"
#include "dem/shake.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace pdamp
{
  namespace
  {
    /// One shaken-cavity scene: z = A (1 - cos wt) at 40 Hz after settling at rest. All scenes
    /// use LAMMPS' `wiggle` form (the peer has no other wall motion), also for `ride`.
    struct Scene
    {
      const char* name;
      double      settle_s;   ///< settling at rest [s]
      double      amplitude;  ///< A [m]
      double      duration_s; ///< default shaking (timed) time [s]
    };

    constexpr double shake_frequency = 40.0; // [Hz]

    /// A for a peak acceleration of `g_level` g at 40 Hz [m].
    double amplitude_for(const double g_level)
    {
      const double w = 2.0 * pi * shake_frequency;
      return g_level * gravity / (w * w);
    }

    std::vector<Scene> all_scenes()
    {
      // The gas keeps the literal of the peers' decks (5 g), so its powers compare with theirs.
      return {{"gas", 0.02, 7.765318840e-4, 0.1},
              {"dense", 0.1, 1e-9, 0.05},
              {"ride", 0.1, amplitude_for(0.8), 0.05}};
    }

    /// The peers' box (9.45 x 6.68 x 9.45 mm, corner at the file origin) and law (E = 206.8 GPa,
    /// Tsuji e = 0.8, Mindlin, mu = 0.3, the pair coefficients on the walls).
    dem::ShakeSetup peers_scene(const Scene& scene, const std::string& law, const double dt, const double duration)
    {
      dem::ShakeSetup setup;
      setup.shake.form                      = dem::ShakeForm::one_minus_cos;
      setup.shake.amplitude                 = scene.amplitude;
      setup.shake.frequency                 = shake_frequency;
      setup.shake.duration                  = duration;
      setup.shake.window                    = duration;
      setup.stepper.material                = dem::MaterialParameters{};
      setup.stepper.material.contact_law    = law;
      setup.stepper.material.wall_stiffness = dem::WallStiffness::pair;
      setup.stepper.inside_size             = Eigen::Vector3d(9.45e-3, 6.68e-3, 9.45e-3);
      setup.stepper.dt                      = dt;
      setup.settle_s                        = scene.settle_s;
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
      std::string               start_dir = PDAMP_SOURCE_DIR "/apps/cases/peers";
      std::string               case_dir  = PDAMP_SOURCE_DIR "/apps/cases/olson2003";
      std::string               deck      = PDAMP_SOURCE_DIR "/bench/in.lammps";
      std::vector<std::string>  scenes{"all"};
      std::vector<unsigned int> fills{1, 64, 512};
      double                    duration         = 0.0; // 0: each scene's default
      double                    coupled_duration = 0.1;
      unsigned int              repeat           = 3;
      bool                      no_lammps        = false;
    };

    bool wanted(const BenchOptions& b, const std::string& scene)
    {
      return std::find(b.scenes.begin(), b.scenes.end(), scene) != b.scenes.end() ||
             std::find(b.scenes.begin(), b.scenes.end(), "all") != b.scenes.end();
    }

    /// The fastest of `repeat` runs of each code, alternating, for one scene and fill.
    JsonObject bench_scene(const Scene& scene, const unsigned int n, const BenchOptions& b, const double dt,
                           const bool lmp, const bool print)
    {
      const std::string     start    = b.start_dir + "/data.fill" + std::to_string(n);
      const dem::LammpsData data     = read_fill(start);
      const double          duration = b.duration > 0.0 ? b.duration : scene.duration_s;
      const auto            hm       = peers_scene(scene, "hertz-mindlin", dt, duration);
      const auto            ol       = peers_scene(scene, "olson", dt, duration);
      const auto            centre   = 0.5 * hm.stepper.inside_size;
      LammpsScene           peer{b.deck, start, data.atoms.front().diameter, dt, scene.settle_s, duration};
      peer.amplitude = scene.amplitude;
      peer.frequency = shake_frequency;
      // On a shared machine a run is only ever slowed by other load, so the minimum is the least
      // disturbed figure of each code, taken under the same conditions. The runs are
      // deterministic: powers and contact counts are the same in every repeat.
      dem::ShakeResult r_hm{}, r_ol{};
      double           us_hm = INFINITY, us_ol = INFINITY, us_lmp = INFINITY;
      for (unsigned int k = 0; k < b.repeat; ++k)
      {
        r_hm  = dem::run_shake(hm, dem::particles_from_lammps(data, centre, false));
        us_hm = std::min(us_hm, r_hm.us_per_step);
        if (lmp)
          us_lmp = std::min(us_lmp, lammps_us_per_step(peer));
        r_ol  = dem::run_shake(ol, dem::particles_from_lammps(data, centre, false));
        us_ol = std::min(us_ol, r_ol.us_per_step);
      }
      // The power comparison checks that both codes run the same scene; it means something in the
      // gas only (a resting or riding bed takes almost nothing from the walls).
      const bool   power_check = lmp && std::string(scene.name) == "gas";
      const double p_lmp       = power_check ? lammps_input_power(peer) : NAN;
      const auto   per_contact = [](const double us, const double contacts) {
        return contacts > 0.0 ? 1e3 * us / contacts : NAN;
      };

      JsonObject fill;
      fill.add("us_per_step", us_hm)
        .add("contacts_per_step", r_hm.mean_contacts)
        .add("ns_per_contact", per_contact(us_hm, r_hm.mean_contacts))
        .add("power_w", r_hm.input_power_w);
      if (lmp)
        fill.add("lammps_us_per_step", us_lmp).add("ratio_vs_lammps", us_lmp / us_hm);
      if (power_check)
        fill.add("lammps_power_w", p_lmp);
      fill.add("olson_us_per_step", us_ol)
        .add("olson_contacts_per_step", r_ol.mean_contacts)
        .add("olson_ns_per_contact", per_contact(us_ol, r_ol.mean_contacts))
        .add("olson_power_w", r_ol.input_power_w);
      if (print)
      {
        char ratio[16] = "-", lmp_us[16] = "-", power[32] = "";
        if (lmp)
        {
          std::snprintf(ratio, sizeof ratio, "%.2f", us_lmp / us_hm);
          std::snprintf(lmp_us, sizeof lmp_us, "%.3f", us_lmp);
        }
        if (power_check)
          std::snprintf(power, sizeof power, "  P %+.2f%% vs LAMMPS",
                        100.0 * (r_hm.input_power_w / p_lmp - 1.0));
        std::printf("%-6s %4u  %13.3f  %14s  %6s  %8.1f  %10.1f  %13.3f  %10.1f%s\n", scene.name, n, us_hm, lmp_us,
                    ratio, r_hm.mean_contacts, per_contact(us_hm, r_hm.mean_contacts), us_ol,
                    per_contact(us_ol, r_ol.mean_contacts), power);
        std::fflush(stdout);
      }
      return fill;
    }

    /// A case of the validation set on the lumped beam at f for a fixed drive time, at the
    /// bench's step (its time/dt: `--set time/dt=...` reaches the coupled scene too).
    std::unique_ptr<ParameterFile> coupled_case(const BenchOptions& b, const unsigned int n, const double duration,
                                                const double dt)
    {
      auto               file = std::make_unique<ParameterFile>();
      std::ostringstream step;
      step.precision(17);
      step << "time/dt=" << dt;
      file->parse_file(b.case_dir + "/spheres" + std::to_string(n) + "_400mV.prm");
      // The fill simulated at every point: the bench times DEM work (auto would carry a riding
      // fill rigid, docs/rigid-fill).
      for (const std::string& s : {std::string("structure/model=lumped"), std::string("drive/frequency=37.5"),
                                   std::string("particles/model=dem"),
                                   "time/min=" + std::to_string(duration), "time/max=" + std::to_string(duration),
                                   step.str()})
        file->set(s);
      file->validate();
      return file;
    }

    /**
     * The coupled point against its own DEM steps alone: a first (untimed) run records the cavity
     * motion the structure hands the DEM at every step and keeps the fill as it was after the
     * first; the timed runs alternate between the coupled point (fresh each time: the same
     * trajectory) and a replay of the recorded motions on a copy of that fill. The replay is the
     * same DEM work bit for bit (checked: its ledger must equal the coupled run's), so the
     * difference is what coupling costs: the structure, the drive, the cavity kinematics, the
     * steady-state statistics.
     */
    JsonObject bench_coupled(const unsigned int n, const BenchOptions& b, const double dt, const bool print)
    {
      const auto      file = coupled_case(b, n, b.coupled_duration, dt);
      coupling::DampedStructure damped(file->values(), {37.5}, case_structure_factory(file->values()),
                                       case_reference_modes(file->values()));
      std::vector<CavityMotion>        motions;
      std::unique_ptr<dem::DemStepper> first;
      const auto                       record = [&](double, const fem::Structure&) {
        if (!first)
          first = damped.fill()->clone();
        else
          motions.push_back(damped.fill()->cavity().motion());
      };
      const auto   recorded  = damped.run(37.5, file->values().time.start, {}, record);
      const double dissipated = damped.fill()->ledger().dissipated();

      double us_coupled = INFINITY, us_dem = INFINITY;
      bool   same       = true;
      for (unsigned int k = 0; k < b.repeat; ++k)
      {
        const auto r = damped.run(37.5, file->values().time.start);
        us_coupled   = std::min(us_coupled, 1e6 * r.wall_time_s / static_cast<double>(r.steps));
        same         = same && r.steps == recorded.steps;
        auto       replay = first->clone();
        const auto t0     = std::chrono::steady_clock::now();
        for (const CavityMotion& m : motions)
          replay->step(m);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        us_dem         = std::min(us_dem, 1e6 * s / static_cast<double>(motions.size()));
        same           = same && replay->ledger().dissipated() == dissipated;
      }
      if (!same)
        throw RunFailure("bench: the replayed DEM steps differ from the coupled run's (fill " + std::to_string(n) +
                         "): the overhead would compare different work");
      JsonObject fill;
      fill.add("us_per_step", us_coupled)
        .add("dem_only_us_per_step", us_dem)
        .add("overhead", us_coupled / us_dem - 1.0)
        .add("steps", static_cast<unsigned long long>(recorded.steps))
        .add("settle_time_s", damped.settling().time_s);
      if (print)
      {
        std::printf("coupled %4u  %13.3f  %16.3f  %+7.1f%%\n", n, us_coupled, us_dem,
                    100.0 * (us_coupled / us_dem - 1.0));
        std::fflush(stdout);
      }
      return fill;
    }
  } // namespace

  void register_bench_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("bench", "Speed of the shaken gas, the dense and riding bed (against LAMMPS) "
                                                "and the coupled damper");
    auto  options = std::make_shared<CommonOptions>();
    auto  bench   = std::make_shared<BenchOptions>();
    add_common_options(*command, *options);
    command->add_option("--scene", bench->scenes, "gas, dense, ride, coupled or all (default)")
      ->check(CLI::IsMember({"gas", "dense", "ride", "coupled", "all"}));
    command->add_option("--start-dir", bench->start_dir, "Directory with data.fill1, data.fill64, data.fill512");
    command->add_option("--case-dir", bench->case_dir, "Directory with spheres64_400mV.prm, spheres512_400mV.prm");
    command->add_option("--deck", bench->deck, "The LAMMPS deck");
    command->add_option("--fills", bench->fills, "Fills to run (dense, ride and coupled skip 1)")
      ->check(CLI::IsMember({1u, 64u, 512u}));
    command->add_option("--duration", bench->duration,
                        "Timed shaking time after settling [s] (default: gas 0.1, dense and ride 0.05)")
      ->check(CLI::PositiveNumber);
    command->add_option("--coupled-duration", bench->coupled_duration, "Drive time of the coupled runs [s]")
      ->check(CLI::PositiveNumber);
    command->add_option("--repeat", bench->repeat, "Timing runs of each code; the fastest counts")
      ->check(CLI::Range(1u, 100u));
    command->add_flag("--no-lammps", bench->no_lammps, "Do not run the LAMMPS peer");
    command->callback([options, bench, command_line] {
      RunContext   run(*options, "bench", command_line);
      const double dt    = run.parameters().time.dt;
      const bool   lmp   = !bench->no_lammps && lammps_available();
      const bool   print = !run.json();
      JsonObject   scenes;
      if (print)
        std::cout << "scene  fill  pdamp us/step  LAMMPS us/step   ratio  contacts  ns/contact  olson us/step  "
                     "olson ns/c\n";
      for (const Scene& scene : all_scenes())
      {
        if (!wanted(*bench, scene.name))
          continue;
        JsonObject fills;
        for (const unsigned int n : bench->fills)
          if (n > 1 || std::string(scene.name) == "gas")
            fills.add(std::to_string(n), bench_scene(scene, n, *bench, dt, lmp, print));
        JsonObject s;
        s.add("fills", fills)
          .add("settle_s", scene.settle_s)
          .add("amplitude_m", scene.amplitude)
          .add("frequency_hz", shake_frequency)
          .add("duration_s", bench->duration > 0.0 ? bench->duration : scene.duration_s);
        scenes.add(scene.name, s);
      }
      JsonObject summary;
      summary.add("scenes", scenes);
      if (wanted(*bench, "coupled"))
      {
        if (print)
          std::cout << "coupled fill  pdamp us/step  DEM-only us/step  overhead   (lumped, 400mV, 37.5 Hz)\n";
        JsonObject fills;
        for (const unsigned int n : bench->fills)
          if (n > 1)
            try
            {
              fills.add(std::to_string(n), bench_coupled(n, *bench, dt, print));
            }
            catch (const UsageError& e)
            {
              // A step the case refuses (the 512 fill at 0.5 us: its fastest possible contact
              // gets 2.96 steps) is a result of the bench, not its end: the other fills run.
              JsonObject refused;
              refused.add("refused", std::string(e.what()));
              fills.add(std::to_string(n), refused);
              if (print)
                std::cout << "coupled " << std::setw(4) << n << "  refused: " << e.what() << "\n";
            }
        JsonObject c;
        c.add("fills", fills).add("duration_s", bench->coupled_duration).add("frequency_hz", 37.5);
        summary.add("coupled", c);
      }
      if (!lmp && print)
        std::cout << "(LAMMPS not run: " << (bench->no_lammps ? "--no-lammps" : "`lmp` not found; apt-get install lammps")
                  << ")\n";
      summary.add("dt_s", dt).add("lammps", lmp).add("repeats", static_cast<unsigned long long>(bench->repeat));
      run.print_summary(summary);
    });
  }
} // namespace pdamp
