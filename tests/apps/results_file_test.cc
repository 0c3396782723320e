// Results files carry how they were made (root attributes) and units on every dataset.
#include "apps/output/results_file.h"

#include "run_pdamp.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>

using namespace pdamp;
using namespace pdamp::testing;
namespace HDF5 = dealii::HDF5;

TEST(ResultsFile, RootAttributesDescribeTheRun)
{
  const std::string dir  = scratch_dir("results_root");
  const std::string path = dir + "/params.h5";
  const auto        r    = run_pdamp("params --set beam/elements=12 --seed 5 -o '" + path + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  HDF5::File file(path, HDF5::File::FileAccessMode::open);
  EXPECT_EQ(file.get_attribute<std::string>("program"), "pdamp");
  EXPECT_EQ(file.get_attribute<std::string>("version"), PDAMP_VERSION);
  EXPECT_TRUE(std::regex_match(file.get_attribute<std::string>("git_commit"), std::regex("[0-9a-f]{40}|unknown")));
  (void)file.get_attribute<bool>("git_dirty"); // present; either value is legitimate
  EXPECT_FALSE(file.get_attribute<std::string>("build_type").empty());
  // The compiler and the CPU features the kernels ran with (apps/session/platform_info.h): the
  // multi-versioned kernels take their AVX2 clone exactly when the CPU has AVX2.
  EXPECT_TRUE(std::regex_match(file.get_attribute<std::string>("compiler"), std::regex("(GCC|Clang) \\d+\\.\\d+\\.\\d+")))
    << file.get_attribute<std::string>("compiler");
  const std::string cpu   = file.get_attribute<std::string>("cpu_features");
  const std::string clone = file.get_attribute<std::string>("kernel_clone");
  EXPECT_FALSE(cpu.empty());
  EXPECT_TRUE(clone == "avx2" || clone == "default" || clone == "none") << clone;
  if (clone != "none")
  {
    EXPECT_EQ(clone == "avx2", cpu.find(" avx2") != std::string::npos) << cpu << " / " << clone;
  }
  EXPECT_EQ(file.get_attribute<std::string>("command"), "params");
  EXPECT_NE(file.get_attribute<std::string>("command_line").find("--set beam/elements=12 --seed 5"),
            std::string::npos);
  const auto parameters = file.get_attribute<std::string>("parameters");
  EXPECT_TRUE(std::regex_search(parameters, std::regex("set elements += 12\n"))) << parameters;
  EXPECT_NE(parameters.find("subsection shake"), std::string::npos) << "the full set, every section";
  EXPECT_EQ(file.get_attribute<unsigned int>("seed"), 5u);
  EXPECT_TRUE(std::regex_match(file.get_attribute<std::string>("created_utc"),
                               std::regex("\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\dZ")));
}

TEST(ResultsFile, EveryDatasetHasUnits)
{
  const std::string dir  = scratch_dir("results_units");
  const std::string path = dir + "/data.h5";
  {
    RunRecord record;
    record.command = "test";
    ResultsFile results(path, record);
    results.write("series/time", {0.0, 0.5, 1.0}, "s");
    results.write("series/deep/force", {1.0, 2.0, 3.0, 4.0, 5.0, 6.0}, 3, 2, "N");
    results.write_integers("ids", {3, 1, 2}, "1");
    results.write_scalar("summary/power", 0.25, "W");
    EXPECT_THROW(results.write("no_units", {1.0}, ""), std::logic_error);
    EXPECT_THROW(results.write("bad_shape", {1.0, 2.0}, 3, 1, "m"), std::logic_error);
  }
  HDF5::File file(path, HDF5::File::FileAccessMode::open);
  auto time = file.open_group("series").open_dataset("time");
  EXPECT_EQ(time.get_attribute<std::string>("units"), "s");
  EXPECT_EQ(time.read<std::vector<double>>(), (std::vector<double>{0.0, 0.5, 1.0}));
  auto force = file.open_group("series").open_group("deep").open_dataset("force");
  EXPECT_EQ(force.get_attribute<std::string>("units"), "N");
  EXPECT_EQ(force.get_dimensions(), (std::vector<hsize_t>{3, 2}));
  EXPECT_EQ(file.open_dataset("ids").get_attribute<std::string>("units"), "1");
  EXPECT_EQ(file.open_group("summary").open_dataset("power").get_attribute<std::string>("units"), "W");
}
