// `pdamp sweep` as a user runs it: fresh and continued sweeps, MPI ranks against a serial run,
// the work queue's share over ranks and its idle ranks, order independence of fresh points, an
// interrupted sweep's results file, bad input.
#include "tests/apps/run_pdamp.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using namespace pdamp::testing;

namespace
{
  // One 6.35 mm sphere, 0.3 s per point after 20 ms of settling: short and cheap (~0.2 s a point),
  // and at 200mV near resonance the sphere (not yet at rest after 20 ms) bounces, so the points are
  // not trivially linear. Simulated at every point: `auto` would carry it rigid where the riding
  // fill's cavity stays below particles/rigid_below (docs/rigid-fill).
  const std::string one_sphere = "--set particles/count=1 --set particles/diameter=6.35e-3 --set time/settle=0.02 "
                                 "--set particles/model=dem --set time/min=0.3 --set time/max=0.3 --quiet";
} // namespace

namespace
{
  /// The sweep `args` serially and on 2 ranks: each key's array must be the same text in both
  /// and hold `n_points` values (at least -n_points for a negative one: a sweep that refines its
  /// grid). Returns the 2-rank run's output ("" if either run failed).
  std::string expect_two_ranks_equal_serial(const std::string& args, std::initializer_list<const char*> keys,
                                            const long n_points)
  {
    const auto serial = run_pdamp(args);
    const auto mpi    = run_pdamp_mpi(2, args);
    EXPECT_EQ(serial.exit_code, 0) << serial.err;
    EXPECT_EQ(mpi.exit_code, 0) << mpi.err;
    if (serial.exit_code != 0 || mpi.exit_code != 0)
      return "";
    for (const char* key : keys)
    {
      EXPECT_EQ(json_array_text(mpi.out, key), json_array_text(serial.out, key)) << key;
      const long n = static_cast<long>(json_array(serial.out, key).size());
      if (n_points >= 0)
        EXPECT_EQ(n, n_points) << key;
      else
        EXPECT_GE(n, -n_points) << key;
    }
    return mpi.out;
  }
} // namespace

// The same fresh sweep on 2 MPI ranks and on one: each point is computed whole by one rank
// from the same seeded fill, and rank 0 plans the later rounds (other starts, refinement) from
// the same points, so every number must be identical, to the last printed digit: 4 frequencies
// from 2 starts, and what the rounds add.
TEST(SweepCommand, TwoRanksEqualSerial)
{
  const std::string out = expect_two_ranks_equal_serial(
    "sweep --json " + one_sphere + " --set sweep/frequencies=36:39:1",
    {"frequency_hz", "tip_amplitude_m", "tip_phase_rad", "tip_amplitude_accel_m", "converged", "simulated_time_s",
     "start", "round"},
    -8);
  EXPECT_NE(out.find("\"ranks\":2"), std::string::npos) << out;
}

// `both` on 2 ranks: each branch stays on one rank and runs in order from its own settled fill,
// as the serial run computes it, so the continued points are identical too.
TEST(SweepCommand, TwoRanksContinueAsSerial)
{
  const std::string out = expect_two_ranks_equal_serial(
    "sweep --json " + one_sphere + " --set sweep/frequencies=36:38:1 --set sweep/mode=both",
    {"frequency_hz", "direction", "tip_amplitude_m", "tip_phase_rad", "converged", "simulated_time_s"}, 6);
  // Whole branches: 3 points each, whichever rank took which.
  const auto points = json_array(out, "rank_points");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0] + points[1], 6.0);
  EXPECT_EQ(std::fmod(points[0], 3.0), 0.0);
}

// 3 fresh points on 2 ranks: the queue gives every point to exactly one rank, both ranks take
// work (each takes a point at the start), and rank 0 writes all of them.
TEST(SweepCommand, TwoRanksShareThreeFreshPoints)
{
  const std::string dir = scratch_dir("sweep_queue");
  const auto        r   = run_pdamp_mpi(2, "sweep --json " + one_sphere + " --set 'sweep/frequencies=36, 37, 38' "
                                              "--set sweep/starts=steady --set sweep/refine_rounds=0 -o '" + dir + "/s.h5'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_array(r.out, "frequency_hz"), (std::vector<double>{36, 37, 38}));
  const auto points = json_array(r.out, "rank_points");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0] + points[1], 3.0);
  EXPECT_GE(points[0], 1.0);
  EXPECT_GE(points[1], 1.0);
  for (const char* key : {"rank_busy_s", "rank_cpu_s", "rank_wall_s"})
    EXPECT_EQ(json_array(r.out, key).size(), 2u) << key;

  dealii::HDF5::File f(dir + "/s.h5", dealii::HDF5::File::FileAccessMode::open);
  auto               sweep = f.open_group("sweep");
  EXPECT_EQ(sweep.open_dataset("frequency").read<std::vector<double>>(), (std::vector<double>{36, 37, 38}));
  EXPECT_EQ(sweep.get_attribute<std::string>("points_done"), "3");
}

// A rank with no work left waits without spinning a core. `up` is one branch, so on 2 ranks one
// rank computes all 3 points and the other has nothing to do but wait for it (rank 0 waiting
// takes in the points, another rank waits for the end): its idle time is the whole sweep.
TEST(SweepCommand, IdleRankDoesNotSpin)
{
  const auto r = run_pdamp_mpi(2, "sweep --json " + one_sphere +
                                    " --set time/min=1.2 --set time/max=1.2 --set sweep/frequencies=36:38:1 "
                                    "--set sweep/mode=up");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto points = json_array(r.out, "rank_points"), busy = json_array(r.out, "rank_busy_s"),
             cpu = json_array(r.out, "rank_cpu_s"), wall = json_array(r.out, "rank_wall_s");
  ASSERT_EQ(points.size(), 2u);
  ASSERT_EQ(busy.size(), 2u);
  ASSERT_EQ(cpu.size(), 2u);
  ASSERT_EQ(wall.size(), 2u);
  const std::size_t idle_rank = points[0] == 0.0 ? 0 : 1;
  EXPECT_EQ(points[idle_rank], 0.0);
  EXPECT_EQ(points[1 - idle_rank], 3.0);
  // Outside its points a rank spends CPU on its start-up within the command (MPI and PETSc,
  // parsing, building the structure: 0.15-0.2 s measured) and on polling every 5 ms (~0.1 % of a
  // core); a spinning wait would spend all of its idle time. Half the idle time plus 0.3 s for
  // the start-up tells the two apart once a rank idles more than 2 x 0.3 s: the idle rank waits
  // for 3.6 s of simulated time (~1.8 s here), so require more than 1 s.
  constexpr double startup_s = 0.3;
  EXPECT_GT(wall[idle_rank] - busy[idle_rank], 1.0) << r.out;
  for (std::size_t rank = 0; rank < 2; ++rank)
  {
    const double idle_s = wall[rank] - busy[rank];
    EXPECT_LT(cpu[rank] - busy[rank], 0.5 * idle_s + startup_s) << "rank " << rank << ": " << r.out;
  }
}

// A point that fails on one rank (1 MHz: too few samples per cycle for the harmonic fit) closes
// the queue: the other rank takes no more work and says why it stops, the failing one names its
// error, and the results file keeps the points finished, without the failed one.
TEST(SweepCommand, FailedPointStopsTheOtherRanks)
{
  const std::string dir = scratch_dir("sweep_failed");
  const auto        r   = run_pdamp_mpi(2, "sweep --json " + one_sphere +
                                      " --set 'sweep/frequencies=36, 1000000, 37, 38, 39, 40' -o '" + dir + "/s.h5'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("harmonic fit: too few samples over the cycle"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("another rank's point went unstable"), std::string::npos) << r.err;

  dealii::HDF5::File f(dir + "/s.h5", dealii::HDF5::File::FileAccessMode::open);
  auto               sweep = f.open_group("sweep");
  const auto         freq  = sweep.open_dataset("frequency").read<std::vector<double>>();
  ASSERT_GE(freq.size(), 1u);
  EXPECT_LT(freq.size(), 5u) << "the sweep went on after the failure";
  EXPECT_EQ(freq[0], 36.0);
  for (const double hz : freq)
    EXPECT_NE(hz, 1e6);
  EXPECT_NE(r.err.find("the results file keeps the " + std::to_string(freq.size()) + " points finished"),
            std::string::npos)
    << r.err;
}

// Fresh points do not depend on which other points ran before them, or in which order; each
// frequency runs from the steady start and from rest (sweep/starts), in that order.
TEST(SweepCommand, FreshPointsAreIndependentOfOrder)
{
  const auto a = run_pdamp("sweep --json " + one_sphere + " --set 'sweep/frequencies=36, 38' --set sweep/refine_rounds=0");
  const auto b = run_pdamp("sweep --json " + one_sphere + " --set 'sweep/frequencies=38, 36' --set sweep/refine_rounds=0");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto amp_a = json_array(a.out, "tip_amplitude_m"), amp_b = json_array(b.out, "tip_amplitude_m");
  const auto start = json_array(a.out, "start");
  ASSERT_EQ(amp_a.size(), 4u);
  ASSERT_EQ(amp_b.size(), 4u);
  EXPECT_EQ(start, (std::vector<double>{0, 1, 0, 1}));
  EXPECT_EQ(amp_a[0], amp_b[2]);
  EXPECT_EQ(amp_a[1], amp_b[3]);
  EXPECT_EQ(amp_a[2], amp_b[0]);
  EXPECT_EQ(amp_a[3], amp_b[1]);
}

// The grid refines itself at a peak: the undamped lumped beam at 200mV (calibrated to peak at
// 0.2 mm, half-power width 2 zeta f_1 = 0.152 Hz) swept on a 1 Hz grid, which misses the peak by
// a third, ends with its largest point within 1e-3 of 0.2 mm (the refinement's resolution; the
// steady start's points are exact to 1e-6) and its frequency bracketed to a tenth of the width.
TEST(SweepCommand, RefinementResolvesThePeak)
{
  const auto r = run_pdamp("sweep --json --quiet " PDAMP_SOURCE_DIR "/apps/cases/olson2003/undamped_200mV.prm "
                           "--set structure/model=lumped --set sweep/frequencies=36:40:1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto peak = json_array(r.out, "peak_amplitude_m"), bracket = json_array(r.out, "peak_frequency_bracket_hz"),
             width = json_array(r.out, "peak_half_power_width_hz");
  ASSERT_EQ(peak.size(), 1u);
  EXPECT_NEAR(peak[0] / 0.2e-3, 1.0, 1e-3);
  EXPECT_LE(bracket[0], 0.1 * width[0]);
  EXPECT_NEAR(width[0], 2.0 * 2e-3 * 38.06, 0.05 * 0.152); // read off the refined curve: within 5 %
  EXPECT_GT(json_array(r.out, "frequency_hz").size(), 5u);
}

// Two branches at one frequency (one 6.35 mm sphere, 400mV, 37.70 Hz, 3 s a point): from the
// linear steady start the sphere never lifts off (ride-along at the lift-off amplitude
// g / omega^2 = 0.175 mm), from rest it bounces. The two outcomes differ, so the next round adds
// a thrown start there, which bounces too; the points report their start, regime and outcome.
TEST(SweepCommand, FreshPointsShowEveryBranchAndItsStart)
{
  const auto r = run_pdamp("sweep --json --quiet " PDAMP_SOURCE_DIR "/apps/cases/olson2003/one_sphere_400mV.prm "
                           "--set structure/model=lumped --set sweep/frequencies=37.7 --set time/min=3 --set time/max=3 "
                           "--set sweep/refine_rounds=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_array(r.out, "start"), (std::vector<double>{0, 1, 2}));   // steady, rest, thrown
  EXPECT_EQ(json_array(r.out, "round"), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(json_array(r.out, "regime"), (std::vector<double>{1, 2, 2}));  // ride-along, bouncing, bouncing
  EXPECT_EQ(json_array(r.out, "outcome"), (std::vector<double>{0, 1, 1}));
  const auto amp = json_array(r.out, "tip_amplitude_m");
  ASSERT_EQ(amp.size(), 3u);
  EXPECT_NEAR(amp[0], 9.81 / std::pow(2.0 * M_PI * 37.7, 2), 0.03 * amp[0]); // riding at lift-off, within 3 %
  EXPECT_LT(amp[1], 0.85 * amp[0]);                                         // bouncing: attenuated
}

// `both`: an increasing branch then a decreasing one, each point continuing from the last
// (the first of each branch from a settled fill); the results file holds every point with its
// direction and units.
TEST(SweepCommand, BothDirectionsContinueAndAreWritten)
{
  const std::string dir = scratch_dir("sweep_both");
  const auto        r   = run_pdamp("sweep --json " + one_sphere +
                           " --set sweep/frequencies=36:38:1 --set sweep/mode=both -o '" + dir + "/s.h5'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_array(r.out, "frequency_hz"), (std::vector<double>{36, 37, 38, 38, 37, 36}));
  EXPECT_EQ(json_array(r.out, "direction"), (std::vector<double>{1, 1, 1, -1, -1, -1}));
  // The decreasing branch starts at 38 Hz from a settled fill, like the increasing branch's
  // last point's start; the two 38 Hz answers differ because one continued from 37 Hz.
  const auto amp = json_array(r.out, "tip_amplitude_m");
  ASSERT_EQ(amp.size(), 6u);
  EXPECT_NE(amp[2], amp[3]);

  dealii::HDF5::File f(dir + "/s.h5", dealii::HDF5::File::FileAccessMode::open);
  auto               sweep = f.open_group("sweep");
  EXPECT_EQ(sweep.open_dataset("frequency").read<std::vector<double>>(), (std::vector<double>{36, 37, 38, 38, 37, 36}));
  EXPECT_EQ(sweep.open_dataset("tip_amplitude").get_attribute<std::string>("units"), "m");
  EXPECT_EQ(sweep.open_dataset("direction").read<std::vector<int>>(), (std::vector<int>{1, 1, 1, -1, -1, -1}));
  EXPECT_EQ(sweep.open_dataset("tip_amplitude").read<std::vector<double>>(), amp);
  // The point runner's statistics and the settled start, each with its unit.
  for (const auto& [name, unit] : std::vector<std::pair<std::string, std::string>>{
         {"tip_amplitude_stderr", "m"}, {"n_batches", "1"}, {"averaged_time", "s"}, {"settle_time", "s"},
         {"settle_kinetic_energy", "J"}})
    EXPECT_EQ(sweep.open_dataset(name).get_attribute<std::string>("units"), unit) << name;
  // One settling per case: every point reports the same settled bed.
  const auto settle = json_array(r.out, "settle_time_s");
  ASSERT_EQ(settle.size(), 6u);
  for (const double t : settle)
    EXPECT_EQ(t, settle[0]);
  EXPECT_GE(settle[0], 0.02);
}

// A sweep killed part-way leaves a complete results file with the points it finished (the file
// is rewritten through a rename after every point, so it is never half-written).
TEST(SweepCommand, InterruptedSweepKeepsFinishedPoints)
{
  const std::string dir  = scratch_dir("sweep_killed");
  const std::string path = dir + "/s.h5";
  const std::string cmd  = std::string(PDAMP_BINARY) + " sweep " + one_sphere +
                          " --set sweep/frequencies=30:45:0.1 --set sweep/starts=steady -o '" + path +
                          "' >/dev/null 2>&1 & echo $!";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  int pid = 0;
  ASSERT_EQ(std::fscanf(pipe, "%d", &pid), 1);
  pclose(pipe);
  // Wait (at most 60 s) for the first rewrite, then a little more, then kill without warning.
  for (int i = 0; i < 600 && !std::ifstream(path).good(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(pid, SIGKILL);
  ASSERT_TRUE(std::ifstream(path).good()) << "no results file after 60 s";
  std::this_thread::sleep_for(std::chrono::milliseconds(200));

  dealii::HDF5::File f(path, dealii::HDF5::File::FileAccessMode::open);
  auto               sweep = f.open_group("sweep");
  const auto         freq  = sweep.open_dataset("frequency").read<std::vector<double>>();
  const auto         amp   = sweep.open_dataset("tip_amplitude").read<std::vector<double>>();
  ASSERT_GE(freq.size(), 1u);
  EXPECT_LT(freq.size(), 151u) << "the sweep was not interrupted";
  EXPECT_EQ(amp.size(), freq.size());
  EXPECT_EQ(freq[0], 30.0);
  EXPECT_EQ(sweep.get_attribute<std::string>("points_planned"), "151");
}

TEST(SweepCommand, BadModeExitsTwoNamingIt)
{
  const auto r = run_pdamp("sweep --set particles/count=0 --set sweep/mode=sideways");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sweep/mode"), std::string::npos) << r.err;
}

// More MPI ranks than points: warned of before any work, and the sweep still runs
// (the numbers are a serial run's; the third rank builds its structure and waits).
TEST(SweepCommand, MoreRanksThanPointsIsWarnedOf)
{
  const auto r = run_pdamp_mpi(3, "sweep --quiet " PDAMP_SOURCE_DIR "/apps/cases/olson2003/undamped_200mV.prm "
                                  "--set 'sweep/frequencies=37, 38' --set time/min=0.05 --set time/max=0.05");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("pdamp: warning: 3 MPI ranks for 2 points: 1 of them will have nothing to do"), std::string::npos)
    << r.err;
  const auto two = run_pdamp_mpi(2, "sweep --quiet " PDAMP_SOURCE_DIR "/apps/cases/olson2003/undamped_200mV.prm "
                                    "--set 'sweep/frequencies=37, 38' --set time/min=0.05 --set time/max=0.05");
  EXPECT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(two.err.find("MPI ranks for"), std::string::npos) << two.err;
}
