#pragma once
/**
 * @file xdmf_files.h
 * @brief The XDMF files of a time series of objects (beam, particles, cavity) for ParaView:
 * `STEM.xdmf` holds every object, at each time a spatial collection of their grids (ParaView's
 * Xdmf3ReaderT makes each a block named by its grid); `STEM_NAME.xdmf` holds one object alone,
 * a temporal collection of its grids, for Xdmf3ReaderS, which reads all grids of a file as the
 * pieces of one partitioned dataset without names (measured with pvbatch 5.11: docs/reference/export.md).
 */
#include <fstream>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace pdamp
{
  /** @brief Writes object's `Uniform` grid at time index k (with its `<Time>` when asked). */
  using XdmfGridWriter = std::function<void(std::ostream& xdmf, std::size_t k, const std::string& indent, bool with_time)>;

  /** @brief `STEM.xdmf` and one `STEM_NAME.xdmf` per object (see the file comment). */
  inline void write_xdmf_files(const std::string& stem, const std::vector<double>& times,
                               const std::vector<std::pair<std::string, XdmfGridWriter>>& objects)
  {
    const auto open = [](const std::string& path) {
      auto out = std::make_unique<std::ofstream>(path);
      out->precision(12);
      *out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n";
      return out;
    };
    const auto close = [](std::ofstream& out) { out << " </Domain>\n</Xdmf>\n"; };
    auto all = open(stem + ".xdmf");
    *all << "  <Grid Name=\"all\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < times.size(); ++k)
    {
      *all << "   <Grid Name=\"t" << k << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
           << "    <Time Value=\"" << times[k] << "\"/>\n";
      for (const auto& object : objects)
        object.second(*all, k, "    ", false);
      *all << "   </Grid>\n";
    }
    *all << "  </Grid>\n";
    close(*all);
    for (const auto& [name, grid] : objects)
    {
      auto one = open(stem + "_" + name + ".xdmf");
      *one << "  <Grid Name=\"" << name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
      for (std::size_t k = 0; k < times.size(); ++k)
        grid(*one, k, "   ", true);
      *one << "  </Grid>\n";
      close(*one);
    }
  }
} // namespace pdamp
