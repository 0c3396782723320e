#include "apps/output/run_series.h"
#include "apps/output/xdmf_files.h"

#include "core/constants.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace pdamp
{
  RunSeries::RunSeries(const double frequency, const double force_amplitude, const RunSeriesOptions& options,
                       const fem::Structure& structure)
    : frequency_(frequency)
    , force_amplitude_(force_amplitude)
    , options_(options)
    , max_snapshots_(std::size_t{options.snapshots_per_cycle} * options.snapshot_cycles)
    , particles_(0.0, max_snapshots_)
  {
    Eigen::VectorXd x, w;
    structure.node_deflections(x, w);
    beam_x_.assign(x.data(), x.data() + x.size());
    sample(structure.time(), structure);
  }

  void RunSeries::sample(const double t, const fem::Structure& s)
  {
    time_.push_back(t);
    tip_z_.push_back(s.tip_displacement());
    tip_a_.push_back(s.tip_acceleration());
    force_.push_back(force_amplitude_ * std::sin(two_pi * frequency_ * t));
  }

  void RunSeries::snapshot(const double t, const fem::Structure& s, const dem::DemStepper* fill)
  {
    if (max_snapshots_ == 0)
      return;
    if (snapshot_time_.size() == max_snapshots_)
    {
      snapshot_time_.erase(snapshot_time_.begin());
      beam_w_.erase(beam_w_.begin());
    }
    Eigen::VectorXd x, w;
    s.node_deflections(x, w);
    snapshot_time_.push_back(t);
    beam_w_.emplace_back(w.data(), w.data() + w.size());
    if (fill != nullptr) // the particles are copied out (full-step velocities) only here
      particles_.take(t, fill->particles(), fill->cavity());
  }

  void RunSeries::on_step(const double t, const fem::Structure& s, const dem::DemStepper* fill)
  {
    if (n_steps_++ == 0)
    {
      // The structure's step is fixed for the run: sample every m-th step, evenly spaced.
      const double dt = t;
      const auto   every = [&](const unsigned int per_cycle) {
        return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(1.0 / (frequency_ * per_cycle * dt))));
      };
      every_           = every(std::max(1u, options_.samples_per_cycle));
      snapshot_every_  = every(std::max(1u, options_.snapshots_per_cycle));
      sample_interval_ = static_cast<double>(every_) * dt;
    }
    if (n_steps_ % every_ == 0)
      sample(t, s);
    if (n_steps_ % snapshot_every_ == 0)
      snapshot(t, s, fill);
  }

  void RunSeries::write(ResultsFile& f) const
  {
    f.write("series/time", time_, "s");
    f.write("series/tip_displacement", tip_z_, "m");
    f.write("series/tip_acceleration", tip_a_, "m/s^2");
    f.write("series/drive_force", force_, "N");
    f.write_scalar("series/sample_interval", sample_interval_, "s");
    f.set_attribute("series", "description",
                    "every m-th structure step from the drive's start (t = 0, settling excluded), about " +
                      std::to_string(options_.samples_per_cycle) +
                      " per drive cycle; tip = cavity inside centre, z; drive_force = tip-equivalent drive "
                      "F sin(2 pi f t)");
    if (snapshot_time_.empty())
      return;

    const std::size_t n_nodes = beam_x_.size();
    if (n_nodes > 0) // a model without beam nodes (fem::Structure::node_deflections) has no beam/
    {
      f.write("beam/time", snapshot_time_, "s");
      f.write("beam/x", beam_x_, "m");
    }
    for (std::size_t k = 0; k < snapshot_time_.size() && n_nodes > 0; ++k)
    {
      std::vector<double> xyz(3 * n_nodes);
      for (std::size_t i = 0; i < n_nodes; ++i)
      {
        xyz[3 * i]     = beam_x_[i];
        xyz[3 * i + 2] = beam_w_[k][i];
      }
      f.write("beam/position_" + std::to_string(k), xyz, n_nodes, 3, "m");
      f.write("beam/deflection_" + std::to_string(k), beam_w_[k], "m");
    }
    particles_.write_datasets(f);

    // XDMF 3 (apps/output/xdmf_files.h): R.xdmf with beam, particles and cavity at each time, and
    // R_beam.xdmf, R_particles.xdmf, R_cavity.xdmf with one each.
    const std::string& h5    = f.path();
    const auto         dot   = h5.rfind('.');
    const auto         slash = h5.rfind('/');
    const std::string  base  = h5.substr(slash == std::string::npos ? 0 : slash + 1);
    const std::string  stem  = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? h5 : h5.substr(0, dot);
    const std::string  item  = "<DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"";
    std::vector<std::pair<std::string, XdmfGridWriter>> objects;
    if (n_nodes > 1)
      objects.emplace_back("beam", [&](std::ostream& xdmf, const std::size_t k, const std::string& in, const bool with_time) {
        xdmf << in << "<Grid Name=\"beam\" GridType=\"Uniform\">\n";
        if (with_time)
          xdmf << in << " <Time Value=\"" << snapshot_time_[k] << "\"/>\n";
        xdmf << in << " <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << n_nodes - 1
             << "\"><DataItem Format=\"XML\" NumberType=\"Int\" Dimensions=\"" << n_nodes - 1 << " 2\">";
        for (std::size_t i = 0; i + 1 < n_nodes; ++i)
          xdmf << (i == 0 ? "" : " ") << i << ' ' << i + 1;
        xdmf << "</DataItem></Topology>\n"
             << in << " <Geometry GeometryType=\"XYZ\">" << item << n_nodes << " 3\">" << base << ":/beam/position_" << k
             << "</DataItem></Geometry>\n"
             << in << " <Attribute Name=\"deflection\" AttributeType=\"Scalar\" Center=\"Node\">" << item << n_nodes
             << "\">" << base << ":/beam/deflection_" << k << "</DataItem></Attribute>\n"
             << in << "</Grid>\n";
      });
    if (particles_.size() == snapshot_time_.size() && particles_.size() > 0)
    {
      objects.emplace_back("particles", [&](std::ostream& xdmf, const std::size_t k, const std::string& in, const bool t) {
        particles_.write_xdmf_grid(xdmf, k, base, "particles", in, t);
      });
      objects.emplace_back("cavity", [&](std::ostream& xdmf, const std::size_t k, const std::string& in, const bool t) {
        particles_.write_xdmf_cavity(xdmf, k, base, in, t);
      });
    }
    write_xdmf_files(stem, snapshot_time_, objects);
  }
} // namespace pdamp
