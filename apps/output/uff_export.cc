#include "apps/output/uff_export.h"

#include "core/constants.h"
#include "apps/session/run_context.h"
#include "apps/output/uff.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <ctime>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace pdamp
{
  namespace
  {
    /// ID line 3 by the I-DEAS convention: the date and time written (UTC).
    std::string date_line()
    {
      const std::time_t now = std::time(nullptr);
      std::tm           utc{};
      gmtime_r(&now, &utc);
      char buffer[64];
      std::strftime(buffer, sizeof buffer, "%d-%b-%y %H:%M:%S UTC", &utc);
      return buffer;
    }

    std::string folder_of(const std::string& path)
    {
      const auto slash = path.rfind('/');
      return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    }

    /// Write the text whole, or throw UsageError naming --uff and the path.
    void write_text(const std::string& path, const std::string& text)
    {
      std::ofstream out(path, std::ios::binary);
      out << text;
      out.close();
      if (!out)
        throw UsageError("--uff " + path + ": cannot write the file");
    }

    uff::Node cavity_node(const Eigen::Vector3d& x) { return {uff_cavity_node, {x.x(), x.y(), x.z()}}; }

    std::string model_line(const std::string& model) { return "structure/model = " + model + ", SI units"; }
  } // namespace

  void add_uff_option(CLI::App& command, std::string& path)
  {
    command
      .add_option("--uff", path,
                  "Also write the results as a Universal File Format (ASCII) file: nodes (2411), modes (55), "
                  "FRFs and time series (58)")
      ->type_name("FILE.uff")
      ->check(CLI::Validator(
        [](std::string& p) -> std::string {
          if (p.empty() || p.back() == '/')
            return "'" + p + "' is not a file name";
          const std::string folder = folder_of(p);
          if (access(folder.c_str(), W_OK | X_OK) != 0)
            return "'" + p + "': folder '" + folder + "' does not exist or is not writable";
          return "";
        },
        "FILE.uff"));
  }

  void write_modes_uff(const std::string& path, const fem::ModesReport& r)
  {
    std::ostringstream out;
    uff::write_units_si(out);
    const bool         lumped  = fem::traits(r.model).stable_step == fem::StableStepRule::single_mode; // no beam nodes
    const Eigen::Index n_beam  = lumped ? 0 : r.node_coordinates.size();
    std::vector<uff::Node> nodes;
    for (Eigen::Index i = 0; i < n_beam; ++i)
      nodes.push_back({static_cast<int>(i + 1), {r.node_coordinates[i], 0.0, 0.0}});
    nodes.push_back(cavity_node(r.modes.attachment_rest_world));
    uff::write_nodes(out, nodes);

    const std::string date = date_line();
    for (unsigned int m = 0; m < r.modes.n_modes(); ++m)
    {
      // Scale to unit cavity z, unless the cavity sits on a node line of this mode.
      const double phi_c   = r.modes.attachment(2, m);
      double       largest = r.modes.attachment.col(m).cwiseAbs().maxCoeff();
      if (n_beam > 0)
        largest = std::max(largest, r.node_translation.col(m).cwiseAbs().maxCoeff());
      const bool   unit_tip = std::abs(phi_c) > 1e-9 * largest;
      const double scale    = unit_tip ? 1.0 / phi_c : 1.0;

      uff::NormalMode mode;
      mode.id           = {"pdamp modes: mode " + std::to_string(m + 1) + " of " + option_keyword(r.model),
                           unit_tip ? "shape scaled to unit cavity z displacement; modal mass [kg]"
                                    : "shape mass-normalised (cavity z vanishes); modal mass 1 kg",
                           date, model_line(option_keyword(r.model)),
                           "nodes 1..: beam axis from the root, 1001: cavity centre; ry = -dw/dx (about +y)"};
      mode.mode_number  = static_cast<int>(m + 1);
      mode.frequency_hz = r.modes.omega[m] / two_pi;
      mode.modal_mass   = unit_tip ? 1.0 / (phi_c * phi_c) : 1.0;
      mode.viscous_damping_ratio = r.modes.damping_ratio[m];
      mode.values_per_node       = 6;
      for (Eigen::Index i = 0; i < n_beam; ++i)
      {
        mode.nodes.push_back(static_cast<int>(i + 1));
        const double w = r.node_translation(i, m) * scale, theta = r.node_rotation(i, m) * scale;
        // Rotation about +y of a slope dw/dx > 0 (x turning towards +z) is negative.
        for (const double v : {0.0, 0.0, w, 0.0, -theta, 0.0})
          mode.values.push_back(v);
      }
      mode.nodes.push_back(uff_cavity_node);
      for (int c = 0; c < 6; ++c)
        mode.values.push_back(r.modes.attachment(c, m) * scale);
      uff::write_normal_mode(out, mode);
    }
    write_text(path, out.str());
  }

  void write_frf_uff(const std::string& path, const std::vector<FrfCurve>& curves, const std::string& source,
                     const double tip_force, const Eigen::Vector3d& cavity_rest, const std::string& model)
  {
    if (path.empty() || curves.empty())
      return;
    std::ostringstream out;
    uff::write_units_si(out);
    uff::write_nodes(out, {cavity_node(cavity_rest)});
    const std::string date = date_line();
    int               id   = 0;
    for (const FrfCurve& c : curves)
    {
      uff::Function f;
      f.id = {"pdamp " + source + ": tip receptance H = amplitude/F exp(i phase), " + c.name,
              "F = tip-equivalent drive amplitude " + JsonObject::number(tip_force) + " N", date, model_line(model),
              "response and reference: node 1001 (cavity inside centre) +Z"};
      f.function_type       = 4;
      f.function_id         = ++id;
      f.response_entity     = "CAVITY";
      f.response_node       = uff_cavity_node;
      f.response_direction  = 3;
      f.reference_entity    = "CAVITY";
      f.reference_node      = uff_cavity_node;
      f.reference_direction = 3;
      f.abscissa            = uff::frequency_axis();
      f.ordinate            = uff::displacement_axis();
      f.denominator         = uff::force_axis();
      f.z_axis              = uff::no_axis();
      for (std::size_t k = 0; k < c.frequency.size(); ++k)
      {
        const std::complex<double> h = std::polar(c.amplitude[k] / tip_force, c.phase[k]);
        f.x.push_back(c.frequency[k]);
        f.real.push_back(h.real());
        f.imag.push_back(h.imag());
      }
      uff::write_function(out, f);
    }
    write_text(path, out.str());
  }

  void write_sweep_uff(const std::string& path, const SweepResults& results, const double tip_force,
                       const Eigen::Vector3d& cavity_rest, const std::string& model)
  {
    std::vector<FrfCurve> curves;
    for (const int direction : {0, 1, -1})
    {
      std::vector<std::size_t> points;
      for (std::size_t k = 0; k < results.plan().size(); ++k)
        if (results.plan()[k].direction == direction && results.result(k))
          points.push_back(k);
      if (points.empty())
        continue;
      std::stable_sort(points.begin(), points.end(), [&](const std::size_t a, const std::size_t b) {
        return results.plan()[a].frequency < results.plan()[b].frequency;
      });
      FrfCurve c;
      c.name = std::string(direction == 0 ? "fresh" : (direction > 0 ? "up" : "down")) + " sweep";
      for (const std::size_t k : points)
      {
        const coupling::PointResult& r = *results.result(k);
        c.frequency.push_back(r.frequency_hz);
        c.amplitude.push_back(r.tip_amplitude_m);
        c.phase.push_back(r.tip_phase_rad);
      }
      curves.push_back(std::move(c));
    }
    write_frf_uff(path, curves, "sweep", tip_force, cavity_rest, model);
  }

  void write_run_uff(const std::string& path, const RunSeries& series, const Eigen::Vector3d& tip_rest,
                     const std::string& model, const double frequency)
  {
    std::ostringstream out;
    uff::write_units_si(out);
    uff::write_nodes(out, {cavity_node(tip_rest)});
    const std::string date = date_line();
    struct Signal
    {
      const char*                name;
      const std::vector<double>* values;
      uff::Axis                  axis;
    };
    const Signal signals[] = {{"tip displacement", &series.tip_displacement(), uff::displacement_axis()},
                              {"tip acceleration", &series.tip_acceleration(), uff::acceleration_axis()},
                              {"drive force (tip-equivalent)", &series.drive_force(), uff::force_axis()}};
    int id = 0;
    for (const Signal& s : signals)
    {
      uff::Function f;
      f.id = {std::string("pdamp run: ") + s.name + " at " + JsonObject::number(frequency) + " Hz drive",
              "t = 0 at the drive's start; sample interval " + JsonObject::number(series.sample_interval()) + " s",
              date, model_line(model), "node 1001: cavity inside centre, +Z"};
      f.function_type      = 1;
      f.function_id        = ++id;
      f.response_entity    = "CAVITY";
      f.response_node      = uff_cavity_node;
      f.response_direction = 3;
      f.abscissa           = uff::time_axis();
      f.ordinate           = s.axis;
      f.denominator        = uff::no_axis();
      f.z_axis             = uff::no_axis();
      f.abscissa_min       = series.time().front();
      f.abscissa_increment = series.sample_interval();
      f.real               = *s.values;
      uff::write_function(out, f);
    }
    write_text(path, out.str());
  }
} // namespace pdamp
