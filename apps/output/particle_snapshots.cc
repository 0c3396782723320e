#include "apps/output/particle_snapshots.h"
#include "apps/output/xdmf_files.h"

#include <fstream>

namespace pdamp
{
  ParticleSnapshots::ParticleSnapshots(const double interval, const std::size_t max_kept)
    : interval_(interval)
    , max_kept_(max_kept)
  {
  }

  namespace
  {
    /// The box's 12 edges over its corners (corner c has bit 0: +x, bit 1: +y, bit 2: +z).
    constexpr int box_edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                      {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  } // namespace

  void ParticleSnapshots::offer(const double time, const dem::Particles& particles, const dem::BoxCavity& cavity)
  {
    // The 1e-6 relative slack keeps a regular sampling grid from skipping a snapshot to rounding.
    if (!(interval_ > 0.0) || (!time_.empty() && time - time_.back() < interval_ * (1.0 - 1e-6)))
      return;
    take(time, particles, cavity);
  }

  void ParticleSnapshots::take(const double time, const dem::Particles& particles, const dem::BoxCavity& cavity)
  {
    if (max_kept_ > 0 && time_.size() == max_kept_)
    {
      time_.erase(time_.begin());
      position_.erase(position_.begin());
      velocity_.erase(velocity_.begin());
      corners_.erase(corners_.begin());
    }
    std::vector<double> corners(24);
    for (int c = 0; c < 8; ++c)
    {
      const Eigen::Vector3d h = cavity.half_size();
      const Eigen::Vector3d local((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(), (c & 4) ? h.z() : -h.z());
      const Eigen::Vector3d x = cavity.motion().position_world + cavity.motion().rotation_world * local;
      for (int d = 0; d < 3; ++d)
        corners[3 * static_cast<std::size_t>(c) + static_cast<std::size_t>(d)] = x[d];
    }
    corners_.push_back(std::move(corners));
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
    std::vector<int> vertices(n);
    for (std::size_t i = 0; i < n; ++i)
      vertices[i] = static_cast<int>(i);
    results.write_integers("snapshots/vertices", vertices, "1");
    for (std::size_t k = 0; k < time_.size(); ++k)
    {
      results.write("snapshots/position_" + std::to_string(k), position_[k], n, 3, "m");
      results.write("snapshots/velocity_" + std::to_string(k), velocity_[k], n, 3, "m/s");
      results.write("snapshots/cavity_corners_" + std::to_string(k), corners_[k], 8, 3, "m");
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
    xdmf << in << " <Topology TopologyType=\"Polyvertex\" NodesPerElement=\"1\" NumberOfElements=\"" << n << "\">"
         << "<DataItem Format=\"HDF\" NumberType=\"Int\" Precision=\"4\" Dimensions=\"" << n << "\">" << base
         << ":/snapshots/vertices</DataItem></Topology>\n"
         << in << " <Geometry GeometryType=\"XYZ\">" << item << n << " 3\">" << base << ":/snapshots/position_" << k
         << "</DataItem></Geometry>\n"
         << in << " <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">" << item << n << "\">"
         << base << ":/snapshots/radius</DataItem></Attribute>\n"
         << in << " <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">" << item << n << " 3\">"
         << base << ":/snapshots/velocity_" << k << "</DataItem></Attribute>\n"
         << in << "</Grid>\n";
  }

  void ParticleSnapshots::write_xdmf_cavity(std::ostream& xdmf, const std::size_t k, const std::string& base,
                                            const std::string& in, const bool with_time) const
  {
    xdmf << in << "<Grid Name=\"cavity\" GridType=\"Uniform\">\n";
    if (with_time)
      xdmf << in << " <Time Value=\"" << time_[k] << "\"/>\n";
    xdmf << in << " <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"12\">"
         << "<DataItem Format=\"XML\" NumberType=\"Int\" Dimensions=\"12 2\">";
    for (int e = 0; e < 12; ++e)
      xdmf << (e == 0 ? "" : " ") << box_edges[e][0] << ' ' << box_edges[e][1];
    xdmf << "</DataItem></Topology>\n"
         << in << " <Geometry GeometryType=\"XYZ\"><DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" "
         << "Dimensions=\"8 3\">" << base << ":/snapshots/cavity_corners_" << k << "</DataItem></Geometry>\n"
         << in << "</Grid>\n";
  }

  void ParticleSnapshots::write(ResultsFile& results) const
  {
    if (time_.empty())
      return;
    write_datasets(results);

    const std::string& h5   = results.path();
    const auto         dot  = h5.rfind('.');
    const auto         base = h5.substr(h5.rfind('/') + 1);
    // XDMF 3 (apps/output/xdmf_files.h): FILE.xdmf with the particles (vertex cells) and the cavity
    // (its edges) at each time, and FILE_particles.xdmf, FILE_cavity.xdmf with one each.
    std::vector<std::pair<std::string, XdmfGridWriter>> objects;
    objects.emplace_back("particles", [&](std::ostream& xdmf, const std::size_t k, const std::string& in, const bool t) {
      write_xdmf_grid(xdmf, k, base, "particles", in, t);
    });
    objects.emplace_back("cavity", [&](std::ostream& xdmf, const std::size_t k, const std::string& in, const bool t) {
      write_xdmf_cavity(xdmf, k, base, in, t);
    });
    write_xdmf_files(dot == std::string::npos ? h5 : h5.substr(0, dot), time_, objects);
  }
} // namespace pdamp
