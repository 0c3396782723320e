// HDF5 + XDMF output of the mode shapes: the files exist, the XDMF is well-formed XML whose
// data items point at datasets that exist in the HDF5 file with the sizes it states.
#include "fem/solid/solid_factory.h"
#include "solid_test_support.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace pdamp::fem;

TEST(SolidOutput, ModeShapesAsHdf5AndXdmf)
{
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "pdamp_solid_output_test";
  fs::create_directories(dir);
  const std::string base = (dir / "modes").string();
  const SolidModesReport r =
    write_solid_modes(base, test::solid_scene("solid-modal", 4), test::solid_options(0));
  ASSERT_TRUE(fs::exists(base + ".h5"));
  ASSERT_TRUE(fs::exists(base + ".xdmf"));

  // Well-formed XML, and the HDF5 paths its DataItems name (python3's standard library; the
  // check is skipped where no python3 exists).
  const std::string items = (dir / "items.txt").string();
  if (std::system("command -v python3 > /dev/null 2>&1") == 0)
  {
    const std::string cmd =
      "python3 -c \"import sys, xml.etree.ElementTree as E; t = E.parse(sys.argv[1]); "
      "print('\\n'.join(d.text.strip() + ' ' + d.get('Dimensions') for d in t.iter('DataItem')))\" " +
      base + ".xdmf > " + items;
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "XDMF does not parse";
    std::ifstream in(items);
    std::string   line;
    unsigned int  n_items = 0;
    while (std::getline(in, line))
    {
      std::istringstream ls(line);
      std::string        ref;
      ls >> ref;
      const auto colon = ref.find(":/");
      ASSERT_NE(colon, std::string::npos) << line;
      EXPECT_EQ(ref.substr(0, colon), "modes.h5");
      dealii::HDF5::File   f(base + ".h5", dealii::HDF5::File::FileAccessMode::open);
      dealii::HDF5::DataSet set = f.open_dataset(ref.substr(colon + 2));
      std::ostringstream   dims;
      const auto           d = set.get_dimensions();
      for (std::size_t i = 0; i < d.size(); ++i)
        dims << (i ? " " : "") << d[i];
      std::string stated, word;
      while (ls >> word)
        stated += (stated.empty() ? "" : " ") + word;
      EXPECT_EQ(dims.str(), stated) << ref;
      ++n_items;
    }
    EXPECT_EQ(n_items, 2u + 4u); // nodes, cells, four modes
  }

  // Datasets of the modes and the frequencies, read back with deal.II's HDF5 wrapper.
  dealii::HDF5::File f(base + ".h5", dealii::HDF5::File::FileAccessMode::open);
  for (const char* name : {"nodes", "cells", "mode_01", "mode_02", "mode_03", "mode_04"})
    EXPECT_NO_THROW(f.open_dataset(name)) << name;
  const auto hz = f.open_dataset("frequencies_hz").read<std::vector<double>>();
  ASSERT_EQ(hz.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(hz[i], r.modes.frequencies_hz()[static_cast<Eigen::Index>(i)], 1e-12 * hz[i]);
  EXPECT_EQ(f.get_attribute<std::string>("mode_01_class"), "vertical bending 1");
  const auto mode = f.open_dataset("mode_01").get_dimensions();
  ASSERT_EQ(mode.size(), 2u);
  EXPECT_EQ(mode[1], 3u);
  EXPECT_EQ(mode[0], f.open_dataset("nodes").get_dimensions()[0]);
}
