// `pdamp modes` and `pdamp run` with the deal.II solid (`structure/model = solid | solid-modal`):
// the program's wiring (the solid's physics is tested in tests/fem/solid) checked against the
// Euler-Bernoulli beam and the drive calibration. Coarse meshes keep it fast: refinement 0
// (51 Q2 cells, 2121 unknowns, ~1.5 s a run) except where the 1 % check needs the default mesh.
#include "run_pdamp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>

using namespace pdamp::testing;

namespace
{

  /// The first string of the JSON list under `key`.
  std::string json_first_string(const std::string& json, const std::string& key)
  {
    std::smatch m;
    if (!std::regex_search(json, m, std::regex("\"" + key + "\":\\[\"([^\"]*)\"")))
      return {};
    return m[1];
  }

  const std::string coarse = " --set solid/refinement=0";
} // namespace

// f1 of the solid's vertical bending within 1 % of EB (the required tolerance, relative) on the
// default mesh (refinement 1, Q2; ~5 s): measured +0.94 %, the solid being stiffer because the
// clamp holds the Poisson contraction of the 8.6:1 wide section that beam theory leaves free
// (tests/fem/solid: with nu = 0 the two agree to 1e-4). Refinement 0 adds 0.19 % of mesh
// error (+1.13 %), which is why this one check does not use the coarse mesh.
TEST(SolidModesCommand, FirstVerticalBendingWithinOnePercentOfEulerBernoulli)
{
  const auto eb = run_pdamp("modes --json --set structure/model=eb");
  ASSERT_EQ(eb.exit_code, 0) << eb.err;
  const auto solid = run_pdamp("modes --json --set structure/model=solid-modal");
  ASSERT_EQ(solid.exit_code, 0) << solid.err;
  EXPECT_NE(solid.out.find("\"model\":\"solid-modal\""), std::string::npos) << solid.out;
  EXPECT_EQ(json_first_string(solid.out, "classes"), "vertical bending 1") << solid.out;
  // K = 4: vertical bending 1, 2, lateral bending 1, torsion 1; the last two leave the cavity
  // centre's z at rest, so their modal mass there is unbounded (null, never 1/rounding^2).
  EXPECT_TRUE(std::regex_search(solid.out, std::regex("\"modal_masses_kg\":\\[[-+0-9.e]+,[-+0-9.e]+,null,null\\]")))
    << solid.out;
  for (const char* key : {"frequencies_hz", "modal_masses_kg", "effective_masses_kg", "stable_step_s"})
    EXPECT_NE(solid.out.find(std::string("\"") + key + "\":"), std::string::npos) << key;
  const double f_eb = json_number(eb.out, "frequencies_hz");
  const double f_s  = json_number(solid.out, "frequencies_hz");
  EXPECT_NEAR(f_eb, 38.0559, 1e-4); // the empty-cavity beam (docs/reference/commands.md, "Cases"), 6 digits
  EXPECT_NEAR(f_s / f_eb, 1.0, 0.01);
  EXPECT_GT(f_s, f_eb); // stiffer, never softer: the clamp only adds restraint
}

// -o FILE.h5 writes the results file and the mode shapes on the mesh beside it
// (FILE_shapes.h5 + FILE_shapes.xdmf); h5py opens both and the XDMF is well-formed and points at
// datasets that exist with the stated sizes (check_modes_files.py). The text output names the
// classes; lateral and torsion modes show no modal mass at the cavity (no z motion there: "-"
// in the table, infinite in the file).
TEST(SolidModesCommand, WritesModesAndShapesForParaView)
{
  const std::string dir = scratch_dir("solid_modes_h5");
  const auto r = run_pdamp("modes --set structure/model=solid-modal" + coarse + " -o '" + dir + "/modes.h5'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("vertical bending 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lateral bending 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("torsion 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("51 cells, 2121 unknowns"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-: no z motion at the cavity centre"), std::string::npos) << r.out;

  const std::string check = "/usr/bin/python3 '" PDAMP_SOURCE_DIR "/tests/apps/check_modes_files.py' '" + dir +
                            "/modes.h5' 4 > '" + dir + "/check.txt' 2>&1";
  const int status = std::system(check.c_str());
  EXPECT_EQ(status, 0) << read_file(dir + "/check.txt")
                       << "(needs /usr/bin/python3 with h5py: scripts/install_deps.sh installs python3-h5py)";
  EXPECT_EQ(read_file(dir + "/check.txt"), "ok\n");
}

// solid-modal driven at its own resonance with the 200mV level. The level is calibrated on
// the lumped/EB model: 0.2 mm = F / (2 zeta k_eq) with k_eq = omega_1^2 m_eq, and the solid's
// drive is scaled to the same first-mode modal force, so its resonant amplitude is
// 0.2 mm x k_eq(lumped) / k_eq(solid), with k_eq(solid) from its own f1 and modal mass
// (`modes`). Measured: the solid (refinement 0) is 1.8 % stiffer (f1 +1.13 %, m_eq -0.44 %),
// amplitude 0.1964 mm; relative 1e-3 against that prediction, the steady-state tolerance of
// the lumped run (tests/apps/structure_cli_test.cc) with the same 20 s (9.6 decay times); the
// other modes add their quasi-static response in quadrature with the resonant one, ~1e-8.
// Against 0.2 mm itself: below it, within 2.5 % (the stiffening plus margin for the mesh).
TEST(SolidRunCommand, ModalResonanceGivesCalibratedAmplitude)
{
  const auto lumped = run_pdamp("modes --json");
  ASSERT_EQ(lumped.exit_code, 0) << lumped.err;
  const auto solid = run_pdamp("modes --json --set structure/model=solid-modal" + coarse);
  ASSERT_EQ(solid.exit_code, 0) << solid.err;
  const double f_l = json_number(lumped.out, "frequencies_hz"), m_l = json_number(lumped.out, "modal_masses_kg");
  const double f_s = json_number(solid.out, "frequencies_hz"), m_s = json_number(solid.out, "modal_masses_kg");
  const double stiffness_ratio = (f_l * f_l * m_l) / (f_s * f_s * m_s); // k_eq(lumped) / k_eq(solid)

  const double zeta   = 0.002;                                 // beam/damping_ratio default
  const double f_peak = f_s * std::sqrt(1.0 - 2.0 * zeta * zeta); // displacement resonance
  char         set[64];
  std::snprintf(set, sizeof set, " --set drive/frequency=%.12g", f_peak);
  const auto r = run_pdamp("run --json --set structure/model=solid-modal --set particles/count=0" + coarse +
                           set + " --set time/min=20 --set time/max=25");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"converged\":true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"model\":\"solid-modal\""), std::string::npos) << r.out;
  const double amplitude = json_number(r.out, "tip_amplitude_m");
  EXPECT_NEAR(amplitude / (0.2e-3 * stiffness_ratio), 1.0, 1e-3);
  EXPECT_LT(amplitude, 0.2e-3);
  EXPECT_GT(amplitude, 0.975 * 0.2e-3);
}

// The full explicit solid's stable step is 0.29 us at refinement 0 (2/omega_max, power
// iteration): a 1 us step is refused before any stepping, exit 2, naming time/dt.
TEST(SolidRunCommand, FullSolidStepAboveStableStepRefused)
{
  const auto r = run_pdamp("run --set structure/model=solid --set particles/count=0" + coarse +
                           " --set time/dt=1e-6 --set time/min=0 --set time/max=0.01");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("pdamp: error: time/dt = 1e-06", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}

// structure/mode_selection = vertical-bending keeps the lowest K vertical-bending modes,
// skipping lateral bending 1 and torsion 1 (modes 3 and 4 of the spectrum, so the third kept
// one is mode 5); a misspelt selection is refused naming the entry.
TEST(SolidModesCommand, VerticalBendingSelection)
{
  const auto r = run_pdamp("modes --json --set structure/model=solid-modal --set structure/modes=3"
                           " --set structure/mode_selection=vertical-bending" + coarse);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"classes\":[\"vertical bending 1\",\"vertical bending 2\",\"vertical bending 3\"]"),
            std::string::npos)
    << r.out;
  EXPECT_NE(r.out.find("\"mode_numbers\":[1,2,5]"), std::string::npos) << r.out;

  const auto bad = run_pdamp("modes --set structure/model=solid-modal --set structure/mode_selection=vertical" + coarse);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("pdamp: error:"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("mode_selection"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("vertical"), std::string::npos) << bad.err;
}

// structure/modes = auto for solid-modal: the fewest of the solid's first 40 modes whose
// truncation error is within structure/modes_tolerance (1e-3), as for eb-modal. With the
// vertical-bending selection the solid's modes are the beam's to ~1 % (above), and it keeps
// what eb-modal keeps on the same frequencies; with every class it keeps at least as many (the
// lateral and torsion modes in between add nothing to the cavity's vertical receptance). A run
// records its K; a tolerance the reference cannot show (1e-12: all 40) is refused, exit 2.
TEST(SolidModesCommand, AutoKeepsTheFewestModesWithinTheTolerance)
{
  const std::string band = " --set 'sweep/frequencies=34, 38, 42'";
  const auto eb = run_pdamp("modes --json --set structure/model=eb-modal --set structure/modes=auto" + band);
  ASSERT_EQ(eb.exit_code, 0) << eb.err;
  const auto vertical = run_pdamp("modes --json --set structure/model=solid-modal --set structure/modes=auto"
                                  " --set structure/mode_selection=vertical-bending" + band + coarse);
  ASSERT_EQ(vertical.exit_code, 0) << vertical.err;
  // `modes` reports the K it keeps, one frequency each.
  const auto kept = [](const std::string& json) { return json_array(json, "frequencies_hz").size(); };
  EXPECT_EQ(kept(vertical.out), kept(eb.out)) << vertical.out << eb.out;
  EXPECT_LE(json_number(vertical.out, "predicted_truncation_error"), 1e-3) << vertical.out;
  const auto first = run_pdamp("modes --json --set structure/model=solid-modal --set structure/modes=auto" + band + coarse);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_GE(kept(first.out), kept(vertical.out)) << first.out;
  EXPECT_LE(json_number(first.out, "predicted_truncation_error"), 1e-3) << first.out;

  const auto r = run_pdamp("run --json --quiet --set structure/model=solid-modal --set structure/modes=auto "
                           "--set particles/count=0 --set drive/frequency=38 --set time/min=0.2 --set time/max=0.2" +
                           coarse);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GE(json_number(r.out, "modes"), 1.0) << r.out;
  EXPECT_LE(json_number(r.out, "predicted_truncation_error"), 1e-3) << r.out;

  const auto tight = run_pdamp("modes --set structure/model=solid-modal --set structure/modes=auto "
                               "--set structure/modes_tolerance=1e-12 --set sweep/frequencies=38" + coarse);
  EXPECT_EQ(tight.exit_code, 2) << tight.err;
  EXPECT_EQ(tight.err.rfind("pdamp: error: structure/modes = auto", 0), 0u) << tight.err;
  EXPECT_EQ(tight.err.find('\n'), tight.err.size() - 1) << "one line: " << tight.err;
}

// The full solid's step limit measured (`modes --measure-stability`, ~8 s on refinement 0)
// against its computed 2/omega_max: omega_max is found by power iteration, never below SLEPc's
// and at most 2e-3 above (fem/solid/solid_explicit_structure.h), so the computed step is
// conservative by at most 2e-3: the measured one is 1 to 1.002 times it (measured 1.0003).
TEST(SolidModesCommand, MeasuredStableStepOfTheFullSolidIsAtLeastTheComputedOne)
{
  const auto r = run_pdamp("modes --json --measure-stability --set structure/model=solid" + coarse);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double ratio = json_number(r.out, "measured_unstable_step_s") / json_number(r.out, "stable_step_s");
  EXPECT_GE(ratio, 1.0) << r.out;
  EXPECT_LE(json_number(r.out, "stable_step_ratio"), 1.002) << r.out;
}
