// `pdamp impact`, `pdamp shake` and `pdamp bench` as a user runs them: summaries, results files
// with units, XDMF beside the HDF5, start files, bad input. The physics is tested in tests/dem.
#include "run_pdamp.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <algorithm>

using namespace pdamp::testing;

namespace
{
  const std::string peers = PDAMP_SOURCE_DIR "/apps/cases/peers/";

  bool has_keys(const std::string& json, std::initializer_list<const char*> keys)
  {
    for (const char* key : keys)
      if (json.find(std::string("\"") + key + "\":") == std::string::npos)
        return false;
    return true;
  }

  /// The first number under `key` after the first occurrence of `prefix` (NaN if absent).
  double json_number_after(const std::string& json, const std::string& prefix, const std::string& key)
  {
    const auto at = json.find(prefix);
    return at == std::string::npos ? NAN : json_number(json.substr(at), key);
  }
} // namespace

TEST(ImpactCommand, JsonHasTheIssueKeys)
{
  const auto r = run_pdamp("impact --json --set impact/angle_deg=30");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has_keys(r.out, {"restitution", "contact_time_s", "max_force_n", "max_overlap_m",
                               "tangential_restitution", "rebound_spin_rad_s", "steps"}))
    << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one JSON line, nothing else";
}

TEST(ShakeCommand, WritesSeriesSnapshotsAndXdmf)
{
  const std::string dir = scratch_dir("shake_h5");
  const auto        r   = run_pdamp("shake --json -o '" + dir + "/shake.h5' --set time/settle=0.01 "
                                    "--set shake/duration=0.01 --set shake/window=0.01 --set shake/snapshot_interval=2e-3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has_keys(r.out, {"power_w", "power_by_mechanism_w", "wall_force_rms_n", "energy_residual_j",
                               "n_particles", "steps", "us_per_step"}))
    << r.out;

  dealii::HDF5::File file(dir + "/shake.h5", dealii::HDF5::File::FileAccessMode::open);
  auto               series = file.open_group("series");
  EXPECT_EQ(series.open_dataset("time").get_attribute<std::string>("units"), "s");
  EXPECT_EQ(series.open_dataset("wall_force_z").get_attribute<std::string>("units"), "N");
  EXPECT_EQ(series.open_dataset("dissipated_normal").get_attribute<std::string>("units"), "J");
  auto snapshots = file.open_group("snapshots");
  // Snapshots from the start of settling (-0.01 s) to the end (0.01 s), every 2 ms: 11.
  EXPECT_EQ(snapshots.open_dataset("time").get_dimensions(), (std::vector<hsize_t>{11}));
  EXPECT_EQ(snapshots.open_dataset("position_0").get_dimensions(), (std::vector<hsize_t>{64, 3}));

  const std::string xdmf = read_file(dir + "/shake.xdmf");
  EXPECT_NE(xdmf.find("<Xdmf Version=\"3.0\">"), std::string::npos);
  EXPECT_NE(xdmf.find("shake.h5:/snapshots/position_10"), std::string::npos);
  // Against the HDF5 file (tests/apps/check_xdmf.py; the test holds the file open, so without
  // HDF5 file locking): 64 vertex cells, the cavity's 12 edges.
  const auto py = run_shell("HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 " PDAMP_SOURCE_DIR "/tests/apps/check_xdmf.py '" + dir + "/shake.xdmf'");
  ASSERT_EQ(py.exit_code, 0) << py.out << py.err;
  EXPECT_EQ(py.out, "particles: 11 grids, 64 points, 64 cells\ncavity: 11 grids, 8 points, 12 cells\n");
  const auto one = run_shell("HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 " PDAMP_SOURCE_DIR
                             "/tests/apps/check_xdmf.py '" + dir + "/shake_particles.xdmf'");
  EXPECT_EQ(one.out, "particles: 11 grids, 64 points, 64 cells\n") << one.err;
  // The cavity is drawn where it is: its corners' z midpoint at the last snapshot (t = 0.01 s) is
  // the cavity's z of the series at that time (to rounding, 1e-15 m).
  const auto corners = snapshots.open_dataset("cavity_corners_10").read<std::vector<double>>();
  const auto t       = snapshots.open_dataset("time").read<std::vector<double>>();
  const auto ts      = series.open_dataset("time").read<std::vector<double>>();
  const auto zs      = series.open_dataset("cavity_z").read<std::vector<double>>();
  const auto at      = std::find(ts.begin(), ts.end(), t.back());
  ASSERT_EQ(corners.size(), 24u);
  ASSERT_NE(at, ts.end()) << "a sample at the last snapshot's time";
  EXPECT_NEAR(0.5 * (corners[2] + corners[3 * 7 + 2]), zs[static_cast<std::size_t>(at - ts.begin())], 1e-15);
  EXPECT_NEAR(corners[3 * 7 + 2] - corners[2], 9.45e-3, 1e-12) << "inside height";
}

TEST(ShakeCommand, StartFileIsUsedAndChecked)
{
  // The shipped peers' case (its box is 9.45 mm along x); the start file's path in it is relative
  // to the repository root, ctest runs elsewhere, so the test names it absolutely.
  const auto ok = run_pdamp("shake '" + peers + "shake_fill64.prm' --json --set particles/start_file='" + peers +
                            "data.fill64' --set time/settle=0.005 --set shake/duration=0.005 --set shake/window=0.005");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto wrong_count = run_pdamp("shake '" + peers + "shake_fill64.prm' --set particles/start_file='" + peers +
                                     "data.fill512'");
  EXPECT_EQ(wrong_count.exit_code, 2);
  EXPECT_NE(wrong_count.err.find("particles/count = 64"), std::string::npos) << wrong_count.err;
  const auto outside = run_pdamp("shake --set particles/start_file='" + peers + "data.fill64'");
  EXPECT_EQ(outside.exit_code, 2) << "the peers' spheres do not fit the paper's cavity turned by 90 degrees";
  EXPECT_NE(outside.err.find("is not inside the"), std::string::npos) << outside.err;
  const auto missing = run_pdamp("shake --set particles/start_file=/nonexistent/data.fill64");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("particles/start_file = /nonexistent/data.fill64"), std::string::npos) << missing.err;
}

TEST(ShakeCommand, TooManySpheresIsBadInput)
{
  const auto r = run_pdamp("shake --set particles/count=100000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("pdamp: error: ", 0), 0u) << r.err;
}

TEST(BenchCommand, RunsWithoutThePeer)
{
  const auto r = run_pdamp("bench --json --no-lammps --scene gas dense --fills 1 64 --duration 0.001 --repeat 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"scenes\":{\"gas\":{\"fills\":{\"1\":{"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"dense\":{\"fills\":{\"64\":{"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\"ride\""), std::string::npos) << "a scene not asked for ran: " << r.out;
  EXPECT_TRUE(has_keys(r.out, {"us_per_step", "olson_us_per_step", "contacts_per_step", "ns_per_contact",
                               "power_w", "lammps"}))
    << r.out;
  // A settled 64-sphere bed rests on ~2 contacts per sphere; the gas at its start far fewer.
  const double contacts = json_number_after(r.out, "\"dense\":{\"fills\":{\"64\":{", "contacts_per_step");
  EXPECT_GT(contacts, 100.0);
  EXPECT_LT(contacts, 200.0);
}

TEST(BenchCommand, CoupledOverheadAgainstTheSameDemSteps)
{
  // The replayed DEM steps must be the coupled run's own (the command checks the ledgers and
  // fails otherwise), so a run that finishes has compared the same work.
  const auto r = run_pdamp("bench --json --scene coupled --fills 64 --coupled-duration 0.01 --repeat 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"coupled\":{\"fills\":{\"64\":{"), std::string::npos) << r.out;
  EXPECT_TRUE(has_keys(r.out, {"dem_only_us_per_step", "overhead"})) << r.out;
  EXPECT_GT(json_number_after(r.out, "\"coupled\":{", "steps"), 19000.0); // 0.01 s at 0.5 us
}

TEST(ShakeCommand, TheSkinChangesTheRebuildsNotTheGas)
{
  // particles/skin is speed only: the 64-sphere gas (its pairs are summed in key order whatever
  // the candidate rows) gives the same power to all digits at a third of the default skin, with
  // more rebuilds (docs/speed-accuracy/skin.md).
  const std::string gas = "shake --json --quiet '" + peers + "shake_fill64.prm' --set particles/start_file='" + peers +
                          "data.fill64' --set shake/duration=0.02 --set shake/window=0.02";
  const auto a = run_pdamp(gas);
  const auto b = run_pdamp(gas + " --set particles/skin=0.008");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(json_number(a.out, "power_w"), json_number(b.out, "power_w"));
  EXPECT_GT(json_number(b.out, "neighbour_rebuilds"), json_number(a.out, "neighbour_rebuilds"));
  const auto bad = run_pdamp("shake --set particles/skin=-1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("particles/skin"), std::string::npos) << bad.err;
}
