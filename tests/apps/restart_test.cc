// Checkpoint and restart (apps/session/checkpointing.h) and reproducibility, as a user meets them: a
// run stopped by SIGTERM or SIGINT exits 143 / 130 leaving a readable results file and a
// checkpoint; `--restart` from it ends with a results file equal, bit for bit, to that of the
// uninterrupted run (tests/apps/compare_results.py; wall-clock figures aside); a sweep killed
// with SIGKILL and started again with the same command resumes and ends equal to an
// uninterrupted sweep; a checkpoint of another case or a damaged one is refused (exit 2); two
// runs with one seed are identical. Each run is a few seconds; the signal or the kill comes once
// the run has written its first checkpoint (or results file), so it lands mid-run on a machine
// of any speed (the first checkpoint is due after 0.2-0.3 s of a 3-10 s run here).
#include "run_pdamp.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

using namespace pdamp::testing;

namespace
{
  const std::string cases   = PDAMP_SOURCE_DIR "/apps/cases/";
  const std::string compare = PDAMP_SOURCE_DIR "/tests/apps/compare_results.py";

  /// The 64 peers' fill shaken at 5 g for 3 s (~3 s of wall here, 6e6 steps).
  const std::string shake = "shake " + cases + "peers/shake_fill64.prm --set particles/start_file=" + cases +
                            "peers/data.fill64 --set time/settle=0.005 --set shake/duration=3 --set shake/window=3 "
                            "--set shake/sample_interval=0.01 --set shake/snapshot_interval=0.5 -q";
  /// The 64 damper bouncing at 400mV near resonance for 1 s (~5 s of wall here).
  const std::string coupled = "run " + cases + "olson2003/spheres64_400mV.prm --set structure/model=lumped "
                              "--set drive/frequency=37.5 --set time/settle=0.01 --set time/settle_max=0.01 "
                              "--set time/min=1 --set time/max=1 -q";

  /**
   * @brief `args` in `dir`, sent `signal` (TERM, INT, KILL) once every file of `files` (shell
   * globs) exists; out holds `exit=N`, the program's exit status (128 + signal when killed).
   */
  Outcome run_until_signal(const std::string& dir, const std::string& args, const std::string& signal,
                           const std::string& files)
  {
    return run_shell("cd '" + dir + "' && (" + PDAMP_BINARY + " " + args + " & pid=$!; for i in $(seq 1500); do "
                     "if ls " + files + " >/dev/null 2>&1; then kill -" + signal + " $pid; break; fi; sleep 0.02; "
                     "done; wait $pid; echo exit=$?)");
  }

  Outcome compare_files(const std::string& a, const std::string& b) { return run_shell(compare + " " + a + " " + b); }

  /// The JSON summary without the figures that are wall-clock measurements or a rank's own
  /// account (rank_points: the points this process computed, fewer after a resume).
  std::string without_timings(std::string json)
  {
    for (const std::string key : {"us_per_step", "wall_time_s", "cpu_us_per_step", "rank_busy_s", "rank_cpu_s",
                                  "rank_wall_s", "rank_points"})
      json = std::regex_replace(json, std::regex("\"" + key + "\":(\\[[^\\]]*\\]|[^,}]*)"), "\"" + key + "\":-");
    return json;
  }

  /// Stopped by `signal`, restarted, and compared with the uninterrupted run.
  void expect_restart_equal(const std::string& name, const std::string& args, const std::string& signal,
                            const int exit_code)
  {
    const std::string dir = scratch_dir(name);
    const Outcome     ref = run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " " + args + " --json -o ref.h5");
    ASSERT_EQ(ref.exit_code, 0) << ref.err;

    const Outcome stopped =
      run_until_signal(dir, args + " --json -o run.h5 --checkpoint-every 0.3", signal, "run.h5.checkpoint");
    ASSERT_NE(stopped.out.find("exit=" + std::to_string(exit_code)), std::string::npos) << stopped.out << stopped.err;
    EXPECT_NE(stopped.err.find("pdamp: interrupted by SIG" + signal + ": checkpoint run.h5.checkpoint written; "
                               "continue with --restart run.h5.checkpoint"),
              std::string::npos)
      << stopped.err;
    EXPECT_EQ(stopped.out.find('{'), std::string::npos) << "no summary of an interrupted run: " << stopped.out;
    // What the interrupted run left opens (its series so far) and the checkpoint is there.
    const Outcome readable = run_shell("/usr/bin/python3 -c \"import h5py; h5py.File('" + dir +
                                       "/run.h5', 'r')['series/time'][()]\"");
    EXPECT_EQ(readable.exit_code, 0) << readable.out << readable.err;
    ASSERT_TRUE(std::filesystem::exists(dir + "/run.h5.checkpoint"));

    // Another case's checkpoint (one entry changed) and a damaged one are refused before work.
    const Outcome other = run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " " + args +
                                    " --set particles/skin=0.03 --restart run.h5.checkpoint -o other.h5");
    EXPECT_EQ(other.exit_code, 2) << other.err;
    EXPECT_NE(other.err.find("pdamp: error: --restart = run.h5.checkpoint: written for another case"),
              std::string::npos)
      << other.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/other.h5"));
    const Outcome cut = run_shell("cd '" + dir + "' && head -c 20000 run.h5.checkpoint > cut.checkpoint && " +
                                  PDAMP_BINARY + " " + args + " --restart cut.checkpoint");
    EXPECT_EQ(cut.exit_code, 2) << cut.err;
    EXPECT_NE(cut.err.find("pdamp: error: --restart = cut.checkpoint: damaged checkpoint"), std::string::npos)
      << cut.err;

    const Outcome restarted =
      run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " " + args + " --json -o run.h5 --restart run.h5.checkpoint");
    ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
    EXPECT_EQ(without_timings(restarted.out), without_timings(ref.out));
    const Outcome same = compare_files(dir + "/ref.h5", dir + "/run.h5");
    EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  }
} // namespace

TEST(Restart, AShakeStoppedBySigtermRestartsBitIdentical)
{
  expect_restart_equal("restart_shake", shake, "TERM", 143);
}

TEST(Restart, ACoupledRunStoppedBySigintRestartsBitIdentical)
{
  expect_restart_equal("restart_run", coupled, "INT", 130);
}

// A fresh sweep and a continuation sweep killed with SIGKILL (no chance to write anything at the
// kill) after their first checkpoints, then started again with the same command: the finished
// points are taken from the sweep's checkpoint, the others continue from their branches' files,
// and the final file equals that of the uninterrupted sweep.
TEST(Restart, ASweepKilledMidwayAndStartedAgainEqualsTheUninterruptedSweep)
{
  for (const std::string mode : {"fresh", "up"})
  {
    const std::string dir  = scratch_dir("restart_sweep_" + mode);
    std::string       args = "sweep " + cases + "olson2003/one_sphere_400mV.prm --set structure/model=lumped "
                             "--set sweep/frequencies=37:38.5:0.5 --set sweep/mode=" + mode +
                             " --set time/min=1 --set time/max=1 -q --json --checkpoint-every 0.2";
    const Outcome ref = run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " " + args + " --checkpoint-file ref.ck "
                                  "-o ref.h5");
    args += " -o s.h5";
    ASSERT_EQ(ref.exit_code, 0) << ref.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/ref.ck")) << "a complete sweep removes its checkpoint";

    // Killed once the sweep's checkpoint holds a point and a branch has a file of its own.
    const Outcome killed = run_until_signal(dir, args, "KILL", "s.h5.checkpoint s.h5.checkpoint.branch*");
    EXPECT_NE(killed.out.find("exit=137"), std::string::npos) << mode << ": " << killed.out << killed.err;
    ASSERT_TRUE(std::filesystem::exists(dir + "/s.h5.checkpoint")) << mode;

    const Outcome resumed = run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " " + args);
    ASSERT_EQ(resumed.exit_code, 0) << mode << ": " << resumed.err;
    EXPECT_GE(json_number(resumed.out, "resumed_points"), 1.0) << mode << ": " << resumed.out;
    EXPECT_EQ(without_timings(std::regex_replace(resumed.out, std::regex("\"resumed_points\":[0-9]+,?"), "")),
              without_timings(std::regex_replace(ref.out, std::regex("\"resumed_points\":[0-9]+,?"), "")))
      << mode;
    const Outcome same = compare_files(dir + "/ref.h5", dir + "/s.h5");
    EXPECT_EQ(same.exit_code, 0) << mode << ": " << same.out << same.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/s.h5.checkpoint")) << mode;
  }
}

// A continuation sweep stopped by SIGTERM between or inside its points: exit 143, the points
// finished are in the results file, and the same command finishes it as if never stopped.
TEST(Restart, ASweepStoppedBySigtermKeepsItsPointsAndFinishesWithTheSameCommand)
{
  const std::string dir  = scratch_dir("restart_sweep_term");
  const std::string args = "sweep " + cases + "olson2003/one_sphere_400mV.prm --set structure/model=lumped "
                           "--set sweep/frequencies=37:38.5:0.5 --set sweep/mode=down --set time/min=1 "
                           "--set time/max=1 -q --checkpoint-every 0.2";
  const Outcome ref = run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " " + args + " --checkpoint-file r.ck -o ref.h5");
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  // Once the first point is in the results file, so that there is something to keep.
  const Outcome stopped = run_until_signal(dir, args + " -o s.h5", "TERM", "s.h5");
  ASSERT_NE(stopped.out.find("exit=143"), std::string::npos) << stopped.out << stopped.err;
  EXPECT_NE(stopped.err.find("pdamp: interrupted by SIGTERM: checkpoint s.h5.checkpoint written; the same command "
                             "continues"),
            std::string::npos)
    << stopped.err;
  const Outcome readable =
    run_shell("/usr/bin/python3 -c \"import h5py; h5py.File('" + dir + "/s.h5', 'r')['sweep/frequency'][()]\"");
  EXPECT_EQ(readable.exit_code, 0) << "the points finished before the signal: " << readable.out << readable.err;
  const Outcome resumed = run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " " + args + " -o s.h5");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const Outcome same = compare_files(dir + "/ref.h5", dir + "/s.h5");
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
}

// Same input, same seed: the same numbers, every dataset bit for bit (a random fill of the 64
// damper, so the seed matters); another seed gives another fill and other numbers.
TEST(Reproducibility, TwoRunsWithOneSeedAreIdentical)
{
  const std::string dir  = scratch_dir("reproducible");
  const std::string args = "run " + cases + "olson2003/spheres64_400mV.prm --set structure/model=lumped "
                           "--set drive/frequency=37.5 --set time/settle=0.01 --set time/settle_max=0.01 "
                           "--set time/min=0.1 --set time/max=0.1 -q";
  for (const std::string name : {"a", "b"})
    ASSERT_EQ(run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " " + args + " --seed 7 -o " + name + ".h5").exit_code,
              0);
  ASSERT_EQ(run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " " + args + " --seed 8 -o c.h5").exit_code, 0);
  const Outcome same = compare_files(dir + "/a.h5", dir + "/b.h5");
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  const Outcome other = compare_files(dir + "/a.h5", dir + "/c.h5");
  EXPECT_EQ(other.exit_code, 1) << other.out << other.err;
}

// The MPI rank count changes no number: a fresh sweep and a continuation (`both`, one branch per
// rank) on 2 ranks write the serial run's results file, every dataset bit for bit.
TEST(Reproducibility, OneAndTwoMpiRanksWriteIdenticalSweepFiles)
{
  const std::string dir = scratch_dir("reproducible_ranks");
  for (const std::string mode : {"fresh", "both"})
  {
    const std::string args = "sweep " + cases + "olson2003/one_sphere_400mV.prm --set structure/model=lumped "
                             "--set sweep/frequencies=37:38:0.5 --set sweep/mode=" + mode +
                             " --set time/min=0.5 --set time/max=0.5 -q";
    ASSERT_EQ(run_pdamp(args + " -o " + dir + "/serial_" + mode + ".h5").exit_code, 0);
    const Outcome mpi = run_pdamp_mpi(2, args + " -o " + dir + "/mpi_" + mode + ".h5");
    ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
    const Outcome same = compare_files(dir + "/serial_" + mode + ".h5", dir + "/mpi_" + mode + ".h5");
    EXPECT_EQ(same.exit_code, 0) << mode << ": " << same.out << same.err;
  }
}

// A run that fails part-way with -o (here its checkpoint directory is removed under it, as a full
// or vanished disk would fail it) exits 1 with the one-line message, and the results file it
// leaves is closed and readable with what it held (the error closes it first: left open, deal.II's
// HDF5 destructor would abort during the exception). Input errors with -o leave no file at all
// (bad_input_test.cc; params and impact here).
TEST(FailureWithOutput, EachCommandClosesItsFileAndKeepsWhatItHolds)
{
  const std::string dir = scratch_dir("failure_with_output");
  const std::pair<std::string, std::string> runs[] = {
    {"shake", shake + " -o shake.h5"},
    {"run", coupled + " -o run.h5"},
    {"sweep", "sweep " + cases + "olson2003/one_sphere_400mV.prm --set structure/model=lumped "
              "--set sweep/frequencies=37:38.5:0.5 --set time/min=1 --set time/max=1 -q -o sweep.h5"}};
  for (const auto& [name, args] : runs)
  {
    // The directory goes once a checkpoint is in it (for the sweep: and a point is in its file,
    // so that the file has something to keep). It is renamed away, which is atomic: `rm -rf`
    // can fail with "Directory not empty" when pdamp writes its next checkpoint meanwhile, and
    // the run then finishes unharmed.
    const std::string ck      = "gone_" + name;
    const std::string trigger = ck + "/c*" + (name == "sweep" ? " sweep.h5" : "");
    const Outcome     r       = run_shell(
      "cd '" + dir + "' && mkdir -p " + ck + " && (" + PDAMP_BINARY + " " + args + " --checkpoint-every 0.2 "
      "--checkpoint-file " + ck + "/c & pid=$!; for i in $(seq 1500); do if ls " + trigger + " >/dev/null 2>&1; then "
      "mv " + ck + " " + ck + ".removed; break; fi; sleep 0.02; done; wait $pid; echo exit=$?)");
    EXPECT_NE(r.out.find("exit=1\n"), std::string::npos) << name << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("pdamp: error: --checkpoint-file = " + ck + "/c"), std::string::npos) << name << ": " << r.err;
    EXPECT_NE(r.err.find("cannot be written"), std::string::npos) << name << ": " << r.err;
    EXPECT_EQ(r.err.find("abort"), std::string::npos) << name << ": " << r.err;
    const std::string dataset = name == "sweep" ? "sweep/frequency" : "series/time";
    const Outcome     read    = run_shell("/usr/bin/python3 -c \"import h5py; f = h5py.File('" + dir + "/" + name +
                                          ".h5', 'r'); print(f.attrs['program'], len(f['" + dataset + "'][()]) > 0)\"");
    EXPECT_EQ(read.out, "pdamp True\n") << name << ": " << read.out << read.err;
  }
  for (const std::string args : {"params --set material/restitution=2 -o p.h5", "impact --set impact/speed=-1 -o i.h5"})
  {
    const Outcome r = run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/p.h5"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/i.h5"));
}
