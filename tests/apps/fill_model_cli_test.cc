// `particles/model`: the rigid fill against the simulated one, `auto`'s choice per point, its
// record in the JSON and the sweep file, and the state a continuation hands between the two.
#include "run_pdamp.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace pdamp::testing;

namespace
{
  const std::string sphere = PDAMP_SOURCE_DIR "/apps/cases/olson2003/one_sphere_200mV.prm";
  // PointFill codes (coupling/point_regime.h), as the arrays of the JSON and the file carry them.
  constexpr double dem_code = 1.0, rigid_code = 2.0;
  // PointStart codes (coupling/point_start.h).
  constexpr double steady_code = 0.0, rest_code = 1.0, continued_code = 3.0;
  // PointRegime code of a bouncing fill.
  constexpr double bouncing_code = 2.0;
} // namespace

// Far below lift-off (34 Hz at 200mV: 0.02 g) the single sphere rests on the floor and the
// simulated point is the rigid fill's: the rigid fill is carried as the resting sphere loads the
// structure (on lumped m_eq + m; on solid-modal the empty solid's modes with the body added
// through the attachment), so they differ by the contact's compliance ((f / f_c)^2, 4e-7 at a
// 60 kHz contact), the box inertia the rigid body has and the sphere lacks (second order in the
// cavity's rotation, ~2 % of its translation: < 1e-4) and the DEM point's own error (its standard
// error, checked below 1e-4). 5e-4 bounds them with room (measured 1e-4 on lumped, 7e-5 on
// solid-modal); the rigid point costs a fraction of the simulated one.
TEST(FillModel, ARigidFillIsTheSimulatedFillAtRest)
{
  for (const std::string model : {"lumped", "solid-modal --set structure/modes=5 --set solid/refinement=0"})
  {
    const std::string point =
      "run " + sphere + " --set drive/frequency=34 --json --quiet --set structure/model=" + model;
    const auto dem   = run_pdamp(point + " --set particles/model=dem");
    const auto rigid = run_pdamp(point + " --set particles/model=rigid");
    ASSERT_EQ(dem.exit_code, 0) << dem.err;
    ASSERT_EQ(rigid.exit_code, 0) << rigid.err;
    const double a_dem = json_number(dem.out, "tip_amplitude_m"), a_rigid = json_number(rigid.out, "tip_amplitude_m");
    EXPECT_LT(json_number(dem.out, "tip_amplitude_stderr_m"), 1e-4 * a_dem) << model;
    EXPECT_NEAR(a_dem / a_rigid, 1.0, 5e-4) << model;
    EXPECT_NE(dem.out.find("\"fill_model\":\"dem\""), std::string::npos) << dem.out;
    EXPECT_NE(rigid.out.find("\"fill_model\":\"rigid\""), std::string::npos) << rigid.out;
    EXPECT_NE(rigid.out.find("\"regime\":\"ride-along\""), std::string::npos) << rigid.out;
    EXPECT_LT(json_number(rigid.out, "rigid_gamma"), 0.05) << model;
  }
}

// `auto` on an increasing sweep through 34 Hz (0.02 g with the fill rigid) and the loaded
// resonance (37.54 Hz, about 1.1 g): rigid, then simulated; the simulated point takes the state
// the rigid one hands over, its steady state with the settled sphere carried on the floor (start `steady`).
// Coming down, the sphere that bounced at the resonance is still simulated at 34 Hz (a bouncing
// fill keeps bouncing below 1 g on the way down), continuing its state. Each point records its
// model and the predicted Gamma, in the JSON and in the sweep file with the codes' key.
TEST(FillModel, AutoTakesTheRigidFillBelowItsThresholdAndRecordsIt)
{
  const std::string dir   = scratch_dir("fill_model_auto");
  const std::string sweep = "sweep " + sphere +
                            " --set structure/model=lumped --set particles/model=auto --set sweep/refine_rounds=0"
                            " --set time/min=0.5 --set time/max=1 --json --quiet";
  const auto up = run_pdamp(sweep + " --set sweep/mode=up --set sweep/frequencies=34,37.54 -o " + dir + "/up.h5");
  ASSERT_EQ(up.exit_code, 0) << up.err;
  EXPECT_EQ(json_array(up.out, "fill_model"), (std::vector<double>{rigid_code, dem_code})) << up.out;
  EXPECT_EQ(json_array(up.out, "start"), (std::vector<double>{steady_code, steady_code})) << up.out;
  const std::vector<double> gamma = json_array(up.out, "rigid_gamma");
  ASSERT_EQ(gamma.size(), 2u);
  EXPECT_LT(gamma[0], 0.5);
  EXPECT_GT(gamma[1], 1.0);

  dealii::HDF5::File file(dir + "/up.h5", dealii::HDF5::File::FileAccessMode::open);
  auto               g = file.open_group("sweep");
  EXPECT_EQ(g.get_attribute<std::string>("fill_model_codes"), "0 none, 1 dem, 2 rigid");
  EXPECT_EQ(g.open_dataset("fill_model").read<std::vector<int>>(), (std::vector<int>{2, 1}));
  EXPECT_EQ(g.open_dataset("rigid_gamma").get_attribute<std::string>("units"), "1");

  const auto down = run_pdamp(sweep + " --set sweep/mode=down --set sweep/frequencies=34,37.54");
  ASSERT_EQ(down.exit_code, 0) << down.err;
  EXPECT_EQ(json_array(down.out, "fill_model"), (std::vector<double>{dem_code, dem_code})) << down.out;
  EXPECT_EQ(json_array(down.out, "frequency_hz"), (std::vector<double>{37.54, 34.0})) << down.out; // as run
  EXPECT_EQ(json_array(down.out, "regime")[0], bouncing_code) << down.out;
  EXPECT_EQ(json_array(down.out, "start")[1], continued_code) << down.out;
}

// The threshold is on the acceleration a start can reach: at 37.45 Hz the rigid fill's cavity
// is predicted at 0.72 g, below particles/rigid_below (0.9) from the steady start, which begins
// at that level, but not from rest, whose transient beats up to twice it; so `auto` carries the
// fill rigid from the one start and simulates it from the other, at the same frequency.
TEST(FillModel, AutoJudgesTheAccelerationEachStartCanReach)
{
  const auto r = run_pdamp("sweep " + sphere +
                           " --set structure/model=lumped --set particles/model=auto --set sweep/mode=fresh"
                           " --set sweep/starts=steady,rest --set sweep/refine_rounds=0 --set sweep/frequencies=37.45"
                           " --set time/min=0.5 --set time/max=0.5 --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> gamma = json_array(r.out, "rigid_gamma");
  ASSERT_EQ(gamma.size(), 2u);
  EXPECT_GT(gamma[0], 0.5); // between half the threshold and the threshold: where the starts differ
  EXPECT_LT(gamma[0], 0.9);
  EXPECT_EQ(json_array(r.out, "start"), (std::vector<double>{steady_code, rest_code})) << r.out;
  EXPECT_EQ(json_array(r.out, "fill_model"), (std::vector<double>{rigid_code, dem_code})) << r.out;
}

// A continuation after a simulated fill that rode along starts from that frequency's steady
// state, so what it can reach is its own steady level plus the free response of the two
// frequencies' difference (coupling/start_reach.h), not the start from rest's twice the level.
// At 400mV the single sphere starts from rest at 37.9 Hz (0.47 g: it can reach 0.94 g, above
// particles/rigid_below = 0.9, so it is simulated), rides along and stops converged; the next
// point, 37.91 Hz (0.46 g), reaches 0.46 g + the small step between the two and is carried
// rigid, where twice its level would have simulated it. Stopped unconverged (time/max = 0.5 s)
// the first point hands over no steady state, and the second is judged as from rest.
TEST(FillModel, AContinuationAfterARidingFillIsJudgedByTheStepBetweenTheFrequencies)
{
  const std::string sweep = "sweep " PDAMP_SOURCE_DIR "/apps/cases/olson2003/one_sphere_400mV.prm"
                            " --set structure/model=lumped --set particles/model=auto --set sweep/mode=up"
                            " --set time/start=rest --set sweep/refine_rounds=0 --set sweep/frequencies=37.9,37.91"
                            " --json --quiet";
  const auto converged = run_pdamp(sweep);
  ASSERT_EQ(converged.exit_code, 0) << converged.err;
  const std::vector<double> gamma = json_array(converged.out, "rigid_gamma");
  ASSERT_EQ(gamma.size(), 2u);
  EXPECT_GT(2.0 * gamma[1], 0.9); // twice the level would simulate the second point
  EXPECT_EQ(json_array(converged.out, "converged"), (std::vector<double>{1.0, 1.0})) << converged.out;
  EXPECT_EQ(json_array(converged.out, "regime")[0], 1.0) << converged.out; // ride_along
  EXPECT_EQ(json_array(converged.out, "fill_model"), (std::vector<double>{dem_code, rigid_code})) << converged.out;

  const auto cut = run_pdamp(sweep + " --set time/min=0.5 --set time/max=0.5");
  ASSERT_EQ(cut.exit_code, 0) << cut.err;
  EXPECT_EQ(json_array(cut.out, "converged")[0], 0.0) << cut.out;
  EXPECT_EQ(json_array(cut.out, "fill_model"), (std::vector<double>{dem_code, dem_code})) << cut.out;
}

// Bad entries are refused before any work, naming the entry.
TEST(FillModel, BadEntriesAreRefused)
{
  for (const std::string set : {"particles/model=gas", "particles/rigid_below=1.5", "particles/rigid_below=-0.1"})
  {
    const auto r = run_pdamp("run " + sphere + " --set " + set);
    EXPECT_EQ(r.exit_code, 2) << set;
    EXPECT_NE(r.err.find(set.substr(0, set.find('='))), std::string::npos) << r.err;
  }
}
