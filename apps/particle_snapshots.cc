#include "apps/particle_snapshots.h"

#include <fstream>

namespace pdamp
{
  ParticleSnapshots::ParticleSnapshots(const double interval, const std::size_t max_kept)
    : interval_(interval)
    , max_kept_(max_kept)
  {
  }

  void ParticleSnapshots::offer(const double time, const dem::Particles& particles)
  {
    // The 1e-6 relative slack keeps a regular sampling grid from skipping a snapshot to rounding.
    if (!(interval_ > 0.0) || (!time_.empty() && time - time_.back() < interval_ * (1.0 - 1e-6)))
      return;
    take(time, particles);
  }

  void ParticleSnapshots::take(const double time, const dem::Particles& particles)
  {
    if (max_kept_ > 0 && time_.size() == max_kept_)
    {
      time_.erase(time_.begin());
      position_.erase(position_.begin());
      velocity_.erase(velocity_.begin());
    }
    const std::uint32_t n = particles.size();
    std::vector<double> x(3 * std::size_t{n}), v(3 * std::size_t{n});
    if (radius_.empty())
      radius_.assign(n, 0.0);
    for (std::uint32_t i = 0; i < n; ++i)
    {
      const std::size_t row = particles.id[i];
      for (int c = 0; c < 3; ++c)
      {
        x[3 * row + c] = particles.position_world[i][c];
        v[3 * row + c] = particles.velocity_world[i][c];
      }
      radius_[row] = particles.radius[i];
    }
    time_.push_back(time);
    position_.push_back(std::move(x));
    velocity_.push_back(std::move(v));
  }

  void ParticleSnapshots::write_datasets(ResultsFile& results) const
  {
    if (time_.empty())
      return;
    const std::size_t n = radius_.size();
    results.write("snapshots/time", time_, "s");
    results.write("snapshots/radius", radius_, "m");
    for (std::size_t k = 0; k < time_.size(); ++k)
    {
      results.write("snapshots/position_" + std::to_string(k), position_[k], n, 3, "m");
      results.write("snapshots/velocity_" + std::to_string(k), velocity_[k], n, 3, "m/s");
    }
  }

  void ParticleSnapshots::write_xdmf_grid(std::ostream& xdmf, const std::size_t k, const std::string& base,
                                          const std::string& grid_name, const std::string& in,
                                          const bool with_time) const
  {
    const std::size_t n    = radius_.size();
    const std::string item = "<DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"";
    xdmf << in << "<Grid Name=\"" << grid_name << "\" GridType=\"Uniform\">\n";
    if (with_time)
      xdmf << in << " <Time Value=\"" << time_[k] << "\"/>\n";
    xdmf << in << " <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
         << in << " <Geometry GeometryType=\"XYZ\">" << item << n << " 3\">" << base << ":/snapshots/position_" << k
         << "</DataItem></Geometry>\n"
         << in << " <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">" << item << n << "\">"
         << base << ":/snapshots/radius</DataItem></Attribute>\n"
         << in << " <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">" << item << n << " 3\">"
         << base << ":/snapshots/velocity_" << k << "</DataItem></Attribute>\n"
         << in << "</Grid>\n";
  }

  void ParticleSnapshots::write(ResultsFile& results) const
  {
    if (time_.empty())
      return;
    write_datasets(results);

    // XDMF 3 text: one Polyvertex grid per snapshot, data read from the HDF5 file beside it.
    const std::string& h5   = results.path();
    const auto         dot  = h5.rfind('.');
    const auto         base = h5.substr(h5.rfind('/') + 1);
    std::ofstream      xdmf((dot == std::string::npos ? h5 : h5.substr(0, dot)) + ".xdmf");
    xdmf << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
         << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < time_.size(); ++k)
      write_xdmf_grid(xdmf, k, base, "t" + std::to_string(k), "   ", true);
    xdmf << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
} // namespace pdamp
