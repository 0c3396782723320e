// `pdamp predict CASE.prm --fill-map MAP.h5`: the case's structure over sweep/frequencies with its
// fill replaced by the characterised fill of MAP.h5 (`pdamp characterize`): every steady response
// by harmonic balance (coupling/harmonic_balance.h), its band from the map's standard errors, and
// the branches an increasing and a decreasing sweep follow (coupling/fill_prediction.h). No DEM
// step is taken: a curve costs the structure's receptances and a scalar root search per frequency.
#include "apps/commands/commands.h"
#include "apps/output/predicted_sweep.h"
#include "apps/output/results_file.h"
#include "apps/output/uff_export.h"
#include "apps/session/run_context.h"
#include "apps/setup/structure_builder.h"
#include "coupling/case_fill.h"
#include "coupling/case_structure.h"
#include "coupling/fill_prediction.h"
#include "fem/drive_calibration.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace pdamp
{
  namespace
  {
    struct PredictOptions
    {
      std::string fill_map;
      std::string start           = "settled";
      double      frequency_reach = 0.05;
    };

    /// The map's cells, as `pdamp characterize` wrote them (its ensemble per cell).
    coupling::FillMap read_fill_map(const PredictOptions& o, const double case_fill_mass)
    {
      const auto d = read_datasets(o.fill_map, "characterize",
                                   {"gamma", "frequency", "thrown", "apparent_mass_re", "apparent_mass_im",
                                    "apparent_mass_re_stderr", "apparent_mass_im_stderr", "fill_mass"},
                                   "--fill-map");
      const std::size_t n = d.at("gamma").size();
      for (const auto& [name, values] : d)
        if (values.size() != n)
          throw UsageError("--fill-map = " + o.fill_map + ": characterize/" + name + " has " +
                           std::to_string(values.size()) + " cells, characterize/gamma " + std::to_string(n));
      if (n == 0)
        throw UsageError("--fill-map = " + o.fill_map + ": no cell");
      // A map of another fill would put the wrong mass at the cavity. 1e-9: the same spheres
      // give the same mass to rounding.
      const double map_mass = d.at("fill_mass").front();
      if (!(std::abs(map_mass - case_fill_mass) <= 1e-9 * case_fill_mass))
        throw UsageError("--fill-map = " + o.fill_map + ": a fill of " + std::to_string(map_mass) +
                         " kg, the case's is " + std::to_string(case_fill_mass) + " kg");
      std::vector<coupling::FillMapCell> cells;
      for (std::size_t k = 0; k < n; ++k)
        cells.push_back({d.at("gamma")[k], d.at("frequency")[k], d.at("thrown")[k] > 0.5, d.at("apparent_mass_re")[k],
                         d.at("apparent_mass_im")[k], d.at("apparent_mass_re_stderr")[k],
                         d.at("apparent_mass_im_stderr")[k]});
      try
      {
        return coupling::FillMap(std::move(cells), case_fill_mass, o.start == "thrown", o.frequency_reach);
      }
      catch (const std::invalid_argument& e)
      {
        throw UsageError("--fill-map = " + o.fill_map + ": " + e.what());
      }
    }

    /// The structure's receptances at the cavity over the frequencies, and where the cavity is.
    struct StructureAtCavity
    {
      std::vector<coupling::CavityReceptance> receptance;
      Eigen::Vector3d                         cavity_rest; ///< the cavity's inside centre at rest [m]
    };
    StructureAtCavity receptances(const coupling::CaseParameters& p, const std::vector<double>& frequencies)
    {
      try
      {
        fem::StructureInputs c = coupling::structure_inputs(p);
        (void)coupling::resolve_modes(c, frequencies, coupling::fill_load(p), case_reference_modes(p));
        const std::unique_ptr<fem::Structure> s = make_case_structure(p, c);
        const double                          j = coupling::rigid_fill_inertia_per_mass(p);
        StructureAtCavity                     out{{}, s->attachment_motion().position_world};
        for (const double f : frequencies)
          out.receptance.push_back(coupling::CavityReceptance::of(s->attachment_receptance(f), f, j));
        return out;
      }
      catch (const std::invalid_argument& e)
      {
        throw UsageError(e.what());
      }
    }

    /// One sweep's response per frequency: amplitude, band, Gamma, phase (NaN where none is stable).
    struct BranchColumns
    {
      std::vector<double> amplitude, low, high, gamma, phase;
    };
    BranchColumns columns(const std::vector<coupling::PredictedPoint>& points, const coupling::PredictedBranch& b)
    {
      BranchColumns c;
      const double  nan = std::nan("");
      for (std::size_t k = 0; k < points.size(); ++k)
      {
        const int r = b.response[k];
        if (r < 0)
        {
          for (auto* v : {&c.amplitude, &c.low, &c.high, &c.gamma, &c.phase})
            v->push_back(nan);
          continue;
        }
        const coupling::PredictedResponse& x = points[k].responses[static_cast<std::size_t>(r)];
        c.amplitude.push_back(x.solution.amplitude_m);
        c.low.push_back(x.amplitude_low_m);
        c.high.push_back(x.amplitude_high_m);
        c.gamma.push_back(x.solution.gamma);
        c.phase.push_back(std::arg(x.solution.cavity_m));
      }
      return c;
    }

    /// A branch's columns where it has a stable response, as a sweep's curve.
    PredictedCurve as_curve(const std::vector<double>& frequency, const BranchColumns& c, const int direction)
    {
      PredictedCurve out;
      out.direction = direction;
      for (std::size_t k = 0; k < frequency.size(); ++k)
        if (!std::isnan(c.amplitude[k]))
        {
          out.frequency.push_back(frequency[k]);
          out.amplitude.push_back(c.amplitude[k]);
          out.low.push_back(c.low[k]);
          out.high.push_back(c.high[k]);
          out.gamma.push_back(c.gamma[k]);
          out.phase.push_back(c.phase[k]);
        }
      return out;
    }
  } // namespace

  void register_predict_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("predict", "Frequency response of the structure with a characterised fill "
                                                  "(harmonic balance, no DEM)");
    auto options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    auto o = std::make_shared<PredictOptions>();
    command->add_option("--fill-map", o->fill_map, "MAP.h5 of `pdamp characterize` with the case's fill")->required();
    command->add_option("--start", o->start, "the map's start to read: settled or thrown")
      ->check(CLI::IsMember({"settled", "thrown"}));
    command->add_option("--frequency-reach", o->frequency_reach,
                        "how far outside its frequencies the map is used, a fraction (its nearest frequency's "
                        "values); beyond it the prediction is refused");
    auto uff = std::make_shared<std::string>();
    add_uff_option(*command, *uff);
    command->callback([options, o, uff, command_line] {
      RunContext                      run(*options, "predict", command_line);
      const coupling::CaseParameters& p = run.parameters();
      if (p.particles.count == 0 || p.particles.model == dem::FillModel::rigid)
        throw UsageError("particles/count = " + std::to_string(p.particles.count) +
                         (p.particles.model == dem::FillModel::rigid ? " with particles/model = rigid" : "") +
                         ": predict replaces a simulated fill by its map");
      const coupling::FillMap map         = read_fill_map(*o, coupling::fill_mass(p));
      const std::vector<double> frequency = p.sweep.frequency_list();
      double                    force     = 0.0;
      try
      {
        force = fem::level_tip_force(p.drive.level, p.drive.force, fem::calibrated_tip_force(p.beam, p.cavity));
      }
      catch (const std::invalid_argument& e)
      {
        throw UsageError(e.what());
      }
      const StructureAtCavity structure = receptances(p, frequency);

      const auto                           started = std::chrono::steady_clock::now();
      std::vector<coupling::PredictedPoint> points;
      try
      {
        points = coupling::predict_points(structure.receptance, force, map);
      }
      catch (const std::out_of_range& e)
      {
        throw UsageError(std::string("--fill-map = ") + o->fill_map + ": " + e.what());
      }
      const BranchColumns up   = columns(points, coupling::follow_branch(points, true));
      const BranchColumns down = columns(points, coupling::follow_branch(points, false));
      const std::pair<const char*, const BranchColumns&> branches[] = {{"up", up}, {"down", down}};
      const double        seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

      // Every response, flattened (frequency, amplitude, band, Gamma, stable).
      std::vector<double> all_f, all_a, all_low, all_high, all_g, all_stable, n_responses;
      for (const coupling::PredictedPoint& pt : points)
      {
        n_responses.push_back(static_cast<double>(pt.responses.size()));
        for (const coupling::PredictedResponse& r : pt.responses)
        {
          all_f.push_back(pt.frequency_hz);
          all_a.push_back(r.solution.amplitude_m);
          all_low.push_back(r.amplitude_low_m);
          all_high.push_back(r.amplitude_high_m);
          all_g.push_back(r.solution.gamma);
          all_stable.push_back(r.solution.stable ? 1.0 : 0.0);
        }
      }
      const std::string              model  = option_keyword(p.structure.model);
      const std::vector<PredictedCurve> curves = {as_curve(frequency, up, 1), as_curve(frequency, down, -1)};
      if (ResultsFile* results = run.results())
      {
        write_predicted_sweep(*results, curves, force, model);
        results->write("predict/frequency", frequency, "Hz");
        results->write("predict/responses_per_frequency", n_responses, "1");
        for (const auto& [name, c] : branches)
        {
          const std::string g = std::string("predict/") + name + "/";
          results->write(g + "tip_amplitude", c.amplitude, "m");
          results->write(g + "tip_amplitude_low", c.low, "m");
          results->write(g + "tip_amplitude_high", c.high, "m");
          results->write(g + "gamma", c.gamma, "1");
          results->write(g + "tip_phase", c.phase, "rad");
        }
        results->write("predict/responses/frequency", all_f, "Hz");
        results->write("predict/responses/tip_amplitude", all_a, "m");
        results->write("predict/responses/tip_amplitude_low", all_low, "m");
        results->write("predict/responses/tip_amplitude_high", all_high, "m");
        results->write("predict/responses/gamma", all_g, "1");
        results->write("predict/responses/stable", all_stable, "1");
        results->write_scalar("predict/tip_force", force, "N");
        results->write_scalar("predict/wall_time", seconds, "s");
        results->set_attribute("predict", "fill_map", o->fill_map);
        results->set_attribute("predict", "start", o->start);
      }
      std::vector<FrfCurve> frf;
      for (const PredictedCurve& c : curves)
        if (!c.frequency.empty())
          frf.push_back({c.direction > 0 ? "up sweep" : "down sweep", c.frequency, c.amplitude, c.phase});
      write_frf_uff(*uff, frf, "predict", force, structure.cavity_rest, model);
      JsonObject summary;
      summary.add("frequency", frequency);
      for (const auto& [name, c] : branches)
        summary.add(std::string(name) + "_tip_amplitude", c.amplitude)
          .add(std::string(name) + "_tip_amplitude_low", c.low)
          .add(std::string(name) + "_tip_amplitude_high", c.high)
          .add(std::string(name) + "_gamma", c.gamma);
      summary.add("responses_per_frequency", n_responses)
        .add("responses_tip_amplitude", all_a)
        .add("responses_stable", all_stable)
        .add("tip_force", force)
        .add("wall_time", seconds);
      run.print_summary(summary);
      if (!run.json() && !run.quiet())
      {
        std::printf("%10s %13s %13s %9s %13s %9s %9s\n", "f [Hz]", "up tip [m]", "band +-", "Gamma", "down tip [m]",
                    "Gamma", "responses");
        for (std::size_t k = 0; k < frequency.size(); ++k)
          std::printf("%10.4f %13.6e %13.3e %9.3f %13.6e %9.3f %9d\n", frequency[k], up.amplitude[k],
                      0.5 * (up.high[k] - up.low[k]), up.gamma[k], down.amplitude[k], down.gamma[k],
                      static_cast<int>(n_responses[k]));
        std::printf("predicted %zu frequencies in %.3g s (tip force %.6g N, map %s, %s start)\n", frequency.size(),
                    seconds, force, o->fill_map.c_str(), o->start.c_str());
      }
    });
  }
} // namespace pdamp
