// `pdamp modes` and `pdamp run` on the shipped beam cases: the program's wiring of the structure
// models (their physics is tested in tests/fem) checked against closed forms.
#include "core/constants.h"
#include "run_pdamp.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <string>

using namespace pdamp::testing;
using pdamp::two_pi;

namespace
{

  const std::string cases = PDAMP_SOURCE_DIR "/apps/cases/beam/";
} // namespace

TEST(ModesCommand, BareBeamMatchesBeamTheory)
{
  // 40 elements: the FE error of f1 is then ~1e-8 relative, far below the 1e-4 asked for.
  const auto r = run_pdamp("modes '" + cases + "bare_beam.prm' --json --set beam/elements=40");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double E = 68.9e9, rho = 2700.0, L = 0.3048, b = 0.0381, h = 4.45e-3;
  const double EI = E * b * h * h * h / 12.0, rhoA = rho * b * h;
  const double f1 = 1.87510 * 1.87510 / (two_pi * L * L) * std::sqrt(EI / rhoA);
  EXPECT_NEAR(json_number(r.out, "frequencies_hz"), f1, 1e-4 * f1); // relative 1e-4: beta_1 L has 6 digits
  EXPECT_NE(r.out.find("\"model\":\"eb\""), std::string::npos);
}

TEST(ModesCommand, WritesShapesWithUnits)
{
  const std::string dir = scratch_dir("modes_h5");
  const auto        r   = run_pdamp("modes '" + cases + "empty_cavity.prm' -o '" + dir + "/modes.h5'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  dealii::HDF5::File file(dir + "/modes.h5", dealii::HDF5::File::FileAccessMode::open);
  auto               modes = file.open_group("modes");
  EXPECT_EQ(modes.open_dataset("frequencies").get_attribute<std::string>("units"), "Hz");
  EXPECT_EQ(modes.open_dataset("frequencies").get_dimensions(), (std::vector<hsize_t>{4}));
  // 20 elements: 21 nodes (root included) x 4 modes.
  EXPECT_EQ(modes.open_dataset("shape_translation_z").get_dimensions(), (std::vector<hsize_t>{21, 4}));
  EXPECT_EQ(file.open_group("nodes").open_dataset("x").get_attribute<std::string>("units"), "m");
}

TEST(RunCommand, LumpedResonanceGivesCalibratedAmplitude)
{
  // The 200mV level is defined as 0.2 mm undamped resonant tip amplitude of this model.
  const auto modes = run_pdamp("modes --json");
  ASSERT_EQ(modes.exit_code, 0) << modes.err;
  const double f1   = json_number(modes.out, "frequencies_hz");
  const double zeta = 0.002;
  const double f_peak = f1 * std::sqrt(1.0 - 2.0 * zeta * zeta); // displacement resonance
  char         set[64];
  std::snprintf(set, sizeof set, "--set drive/frequency=%.12g", f_peak);
  // At resonance the start transient dies as exp(-zeta omega_1 t), time constant 2.1 s: 20 s
  // (9.6 time constants) leaves e^-9.6 = 7e-5 of it, well inside the 1e-3 asked for.
  const auto r = run_pdamp("run --json --set particles/count=0 " + std::string(set) + " --set time/min=20 --set time/max=25");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(json_number(r.out, "tip_amplitude_m"), 0.2e-3, 1e-3 * 0.2e-3); // relative 1e-3
  EXPECT_NE(r.out.find("\"converged\":true"), std::string::npos);
}

TEST(RunCommand, StepAboveStableStepRefused)
{
  const auto r = run_pdamp("run '" + cases + "empty_cavity.prm' --set time/dt=2e-6 --set time/min=0 --set time/max=0.01");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pdamp: error: time/dt = 2e-06"), std::string::npos) << r.err;
}

// `modes --measure-stability`: the step limit measured by bisection (fem/stability_probe.h)
// brackets the computed 2/omega_max to 1e-4 (the bisection's resolution) and is stored in JSON.
TEST(ModesCommand, MeasuredStableStepMatchesTheComputedOne)
{
  for (const std::string model : {"eb", "eb-modal"})
  {
    const auto r = run_pdamp("modes '" + cases + "bare_beam.prm' --json --measure-stability --set structure/modes=4 "
                             "--set structure/model=" + model);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NEAR(json_number(r.out, "stable_step_ratio"), 1.0, 1e-4) << model << ": " << r.out;
    EXPECT_LE(json_number(r.out, "measured_stable_step_s"), json_number(r.out, "stable_step_s")) << r.out;
    EXPECT_GE(json_number(r.out, "measured_unstable_step_s"), json_number(r.out, "stable_step_s")) << r.out;
  }
}

// cavity/rotation = none: the cavity translates with the structure and does not turn, and the
// fill's moment is not applied. The lumped model never turns, so there it changes nothing, bit
// for bit; on eb-modal, whose cavity turns with the tip's slope, the 64 fill's tip amplitude
// moves, and the work the walls do on the fill still equals what the structure's force does:
// both sides leave out the rotation together, so the coupling mismatch stays where one DEM step
// per structure step puts it, ~2e-9 of the dissipated energy (docs/speed-accuracy/README.md;
// here 1.5e-9 without the rotation, 5e-9 with it), below 1e-7.
TEST(RunCommand, ACavityThatDoesNotTurnChangesNothingOnLumpedAndKeepsTheWorkExact)
{
  const std::string point = "run " PDAMP_SOURCE_DIR "/apps/cases/olson2003/spheres64_200mV.prm "
                            "--set drive/frequency=37.55 --set time/min=0.1 --set time/max=0.1 "
                            "--set time/settle_max=0.05 --json --quiet";
  std::map<std::string, std::string> out;
  for (const std::string model : {"lumped", "eb-modal"})
    for (const std::string rotation : {"follow", "none"})
    {
      const auto r = run_pdamp(point + " --set structure/model=" + model + " --set cavity/rotation=" + rotation);
      ASSERT_EQ(r.exit_code, 0) << model << " " << rotation << ": " << r.err;
      out[model + rotation] = r.out;
    }
  EXPECT_EQ(json_number(out["lumpednone"], "tip_amplitude_m"), json_number(out["lumpedfollow"], "tip_amplitude_m"));
  EXPECT_EQ(json_number(out["lumpednone"], "dissipated_j"), json_number(out["lumpedfollow"], "dissipated_j"));
  EXPECT_NE(json_number(out["eb-modalnone"], "tip_amplitude_m"), json_number(out["eb-modalfollow"], "tip_amplitude_m"));
  for (const std::string key : {"eb-modalnone", "eb-modalfollow"})
    EXPECT_LT(std::abs(json_number(out[key], "coupling_mismatch_j")), 1e-7 * json_number(out[key], "dissipated_j"))
      << key << ": " << out[key];
  const auto bad = run_pdamp("run --set cavity/rotation=sideways");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("cavity/rotation"), std::string::npos) << bad.err;
}
