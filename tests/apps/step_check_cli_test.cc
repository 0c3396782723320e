// `pdamp sweep --check-step` (coupling/step_check.h): the points it checks, the runs it makes
// (each fill is particles/seed + fill at the sweep's step or half of it, the curve's own point
// the first fill's full-step run), the paired difference in the JSON and the sweep file.
#include "run_pdamp.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace pdamp::testing;

namespace
{
  const std::string sphere = PDAMP_SOURCE_DIR "/apps/cases/olson2003/one_sphere_200mV.prm";
  // Short points (1.5 s: enough cycles for a finite standard error): the check's bookkeeping is
  // what is tested, not a converged answer.
  const std::string settings = " --set structure/model=lumped --set particles/model=dem --set sweep/refine_rounds=0"
                               " --set sweep/starts=steady --set time/min=1.5 --set time/max=1.5";
  // The check's runs stopping as the points do (sweep/check_time = 0).
  const std::string as_points = " --set sweep/check_time=0";
} // namespace

// A fresh curve at 34 Hz (the sphere rests: 0.02 g) and 37.54 Hz (it bounces): the peak is the
// bouncing point, the flank the resting one. At rest the step changes what the contact's
// stiffness does to a 34 Hz response and the central-difference phase error ((w dt)^2 / 24,
// 6e-10): below 1e-5 of the amplitude, where the resting sphere's runs agree with each other.
// The half-step fill 0 of the peak is `pdamp run` at dt / 2 bit for bit, the full-step fill 1
// `pdamp run` with particles/seed = 2, and the full-step fill 0 the curve's point (the check's
// runs stop as the points do here).
TEST(StepCheck, ASweepChecksItsPeakAndFlankAtHalfTheStep)
{
  const std::string dir = scratch_dir("step_check");
  const auto        sweep = run_pdamp("sweep " + sphere + settings + as_points +
                                      " --set sweep/frequencies=34,37.54 --check-step --json --quiet -o " + dir +
                                      "/sweep.h5");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  EXPECT_EQ(json_array(sweep.out, "step_check_frequency_hz"), (std::vector<double>{37.54, 34.0})) << sweep.out;
  EXPECT_EQ(json_array(sweep.out, "step_check_peak"), (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(json_number(sweep.out, "step_check_dt_half_s"), 0.5 * json_number(sweep.out, "step_check_dt_s"));
  const std::vector<double> relative = json_array(sweep.out, "step_check_relative_difference");
  const std::vector<double> error    = json_array(sweep.out, "step_check_difference_stderr_m");
  ASSERT_EQ(relative.size(), 2u);
  EXPECT_LT(std::abs(relative[1]), 1e-5) << "resting sphere";
  EXPECT_TRUE(std::isfinite(relative[0]) && error[0] > 0.0) << "bouncing sphere";

  dealii::HDF5::File file(dir + "/sweep.h5", dealii::HDF5::File::FileAccessMode::open);
  auto               g = file.open_group("sweep");
  auto               c = g.open_group("step_check");
  EXPECT_EQ(c.get_attribute<std::string>("fills"), "3");
  EXPECT_EQ(c.open_dataset("tip_amplitude_half").get_attribute<std::string>("units"), "m");
  EXPECT_EQ(c.open_dataset("difference_spread_stderr").get_attribute<std::string>("units"), "m");
  // Points x fills, row by row.
  EXPECT_EQ(c.open_dataset("tip_amplitude_full").get_dimensions(), (std::vector<hsize_t>{2, 3}));
  const auto full   = c.open_dataset("tip_amplitude_full").read<std::vector<double>>();
  const auto half   = c.open_dataset("tip_amplitude_half").read<std::vector<double>>();
  const auto points = c.open_dataset("point").read<std::vector<int>>();
  const auto swept  = g.open_dataset("tip_amplitude").read<std::vector<double>>();
  ASSERT_EQ(full.size(), 6u);
  EXPECT_EQ(full[0], swept.at(static_cast<std::size_t>(points[0])));

  const std::string point = "run " + sphere + settings + " --set drive/frequency=37.54 --json --quiet";
  const auto        at_half = run_pdamp(point + " --set time/dt=2.5e-7");
  const auto        seed2   = run_pdamp(point + " --set particles/seed=2");
  ASSERT_EQ(at_half.exit_code, 0) << at_half.err;
  ASSERT_EQ(seed2.exit_code, 0) << seed2.err;
  EXPECT_EQ(half[0], json_number(at_half.out, "tip_amplitude_m"));
  EXPECT_EQ(full[1], json_number(seed2.out, "tip_amplitude_m"));
}

// With sweep/check_time every run of the check runs one fixed length, at least what the
// amplitude's estimate needs at the lowest checked frequency: asked 2 s, the 34 Hz flank needs
// (4/3 x 100 + 1) / 34 = 3.95 s. The first fill's full-step run is then a run of its own, not
// the curve's 1.5 s point: `pdamp run` for 3.95 s, bit for bit, as is the half-step one.
TEST(StepCheck, FixedLengthRunsAreRunsOfTheirOwn)
{
  const std::string dir   = scratch_dir("step_check_fixed");
  const auto        sweep = run_pdamp("sweep " + sphere + settings +
                                      " --set sweep/check_time=2 --set sweep/frequencies=34,37.54 --check-step"
                                      " --json --quiet -o " + dir + "/sweep.h5");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  const double length = json_number(sweep.out, "step_check_run_length_s");
  EXPECT_NEAR(length, (400.0 / 3.0 + 1.0) / 34.0, 1e-12);

  dealii::HDF5::File file(dir + "/sweep.h5", dealii::HDF5::File::FileAccessMode::open);
  auto               g      = file.open_group("sweep");
  auto               c      = g.open_group("step_check");
  const auto         full   = c.open_dataset("tip_amplitude_full").read<std::vector<double>>();
  const auto         half   = c.open_dataset("tip_amplitude_half").read<std::vector<double>>();
  const auto         points = c.open_dataset("point").read<std::vector<int>>();
  const auto         swept  = g.open_dataset("tip_amplitude").read<std::vector<double>>();
  ASSERT_EQ(full.size(), 6u);
  EXPECT_NE(full[0], swept.at(static_cast<std::size_t>(points[0])));

  char run_length[64];
  std::snprintf(run_length, sizeof run_length, "%.17g", length);
  const std::string point = "run " + sphere + settings + " --set drive/frequency=37.54 --json --quiet --set time/min=" +
                            run_length + " --set time/max=" + run_length;
  const auto full0 = run_pdamp(point);
  const auto half0 = run_pdamp(point + " --set time/dt=2.5e-7");
  ASSERT_EQ(full0.exit_code, 0) << full0.err;
  ASSERT_EQ(half0.exit_code, 0) << half0.err;
  EXPECT_EQ(full[0], json_number(full0.out, "tip_amplitude_m"));
  EXPECT_EQ(half[0], json_number(half0.out, "tip_amplitude_m"));

  const auto refused = run_pdamp("sweep " + sphere + " --set sweep/check_time=-1 --check-step");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("check_time"), std::string::npos) << refused.err;
}
