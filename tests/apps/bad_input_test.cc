// Every class of bad input, refused as a user meets it: exit code 2, one line
// `pdamp: error: <entry> = <value>: <why>` on stderr, nothing on stdout (no progress, no
// summary), and no file written: neither the results file of `-o` nor anything else in the
// run's directory. The checks run in the order parse, consistency pass, work, so a refusal
// here means no settling and no step was taken. More MPI ranks than points is a warning, not a
// refusal: SweepCommand.MoreRanksThanPointsIsWarnedOf (sweep_cli_test.cc).
#include "run_pdamp.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

using namespace pdamp::testing;

namespace
{
  const std::string cases = PDAMP_SOURCE_DIR "/apps/cases/";
  const std::string fill64_start = PDAMP_SOURCE_DIR "/apps/cases/peers/data.fill64";

  struct BadInput
  {
    const char* name;     ///< the class, as the test's name
    std::string args;     ///< subcommand, case and overrides ({dir}: the run's scratch directory)
    std::string message;  ///< the start of the expected stderr line
  };

  /// gtest prints a parameter by its class name, not its bytes.
  [[maybe_unused]] void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

  std::string expand(std::string text, const std::string& dir)
  {
    for (std::size_t at; (at = text.find("{dir}")) != std::string::npos;)
      text.replace(at, 5, dir);
    return text;
  }

  std::set<std::string> entries(const std::string& dir)
  {
    std::set<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      names.insert(e.path().filename().string());
    return names;
  }

  /// The inputs a case reads, written into its directory before the run.
  void write_inputs(const std::string& dir)
  {
    const std::string start = read_file(fill64_start);
    write_file(dir + "/garbage.msh", "garbage\n$Nodes\nnot a mesh\n");
    // 64 atoms in the header, 63 in the Atoms section.
    write_file(dir + "/short64.data", start.substr(0, start.rfind('\n', start.size() - 2) + 1));
  }

  class BadInputTest : public ::testing::TestWithParam<BadInput>
  {
  };

  TEST_P(BadInputTest, IsRefusedWithExitCode2AndOneLineBeforeAnyWork)
  {
    const BadInput&   c   = GetParam();
    const std::string dir = scratch_dir(std::string("bad_input_") + c.name);
    write_inputs(dir);
    const auto        before = entries(dir);
    const std::string h5     = dir + "/results.h5";
    const std::string args   = expand(c.args, dir);
    const bool        has_o  = args.find(" -o ") != std::string::npos;
    const auto        r      = run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " " + args +
                                         (has_o ? "" : " -o '" + h5 + "'"));
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    const std::string expected = "pdamp: error: " + expand(c.message, dir);
    EXPECT_EQ(r.err.rfind(expected, 0), 0u) << "expected: " << expected << "\ngot: " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_EQ(r.out, "") << "nothing on stdout before a refusal";
    EXPECT_EQ(entries(dir), before) << "no file written (results, probe, checkpoint or sidecar)";
  }

  const std::string olson   = cases + "olson2003/";
  const std::string peers64 = cases + "peers/shake_fill64.prm";

  INSTANTIATE_TEST_SUITE_P(
    EveryClass, BadInputTest,
    ::testing::Values(
      // Parsing: an entry outside its pattern, an unknown entry, a malformed override.
      BadInput{"ValueOutsideItsBounds", "run " + olson + "spheres64_200mV.prm --set material/restitution=1.5",
               "--set 'material/restitution=1.5': The string <1.5> does not match the given pattern"},
      BadInput{"UnknownEntry", "run " + olson + "spheres64_200mV.prm --set material/stiffnes=1",
               "--set 'material/stiffnes=1': You can't ask for entry <stiffnes>"},
      BadInput{"MalformedOverride", "run " + olson + "spheres64_200mV.prm --set material/friction",
               "--set 'material/friction': expected section/key=value"},
      // The fill: more spheres than a random fill can place; one sphere as large as the cavity.
      BadInput{"FillBeyondRandomPacking", "run " + olson + "spheres64_200mV.prm --set particles/count=2000",
               "particles/count = 2000: too many spheres for a random fill of this cavity"},
      BadInput{"SphereAsLargeAsTheCavity",
               "run " + olson + "one_sphere_200mV.prm --set particles/diameter=0.00668",
               "particles/diameter = 0.00668: must be smaller than the cavity's smallest inside dimension"},
      // The step: above the structure's stable step; too coarse for the fastest contact (refused
      // before any work, not after the fill settled).
      BadInput{"StepAboveTheStructuresStableStep",
               "run " + olson + "one_sphere_200mV.prm --set structure/model=eb --set time/dt=3e-6",
               "time/dt = 3e-06: the structure step 3e-06 s exceeds the structure's stable step"},
      BadInput{"StepTooCoarseForTheContacts",
               "run " + olson + "spheres64_200mV.prm --set structure/model=eb --set time/dt=1e-2",
               "time/dt = 0.01: resolves the fastest contact this scene can produce"},
      BadInput{"StepTooCoarseForTheContactsOfAShake", "shake " + peers64 + " --set particles/start_file=" +
                                                        fill64_start + " --set time/dt=1e-5",
               "time/dt = 1e-05: resolves the fastest contact this scene can produce"},
      // The drive and the frequencies.
      BadInput{"DriveOffTheBeam", "run " + olson + "spheres64_200mV.prm --set drive/location=0.5",
               "drive/location = 0.5: must lie on the beam"},
      BadInput{"FrequencyNotPositive", "sweep " + olson + "spheres64_200mV.prm --set sweep/frequencies=-3",
               "sweep/frequencies = -3: must be positive numbers"},
      BadInput{"FrequencyListMalformed", "sweep " + olson + "spheres64_200mV.prm --set sweep/frequencies=34:abc",
               "sweep/frequencies = 34:abc: must be positive numbers"},
      BadInput{"FrequencyRangeBackwards", "sweep " + olson + "spheres64_200mV.prm --set sweep/frequencies=40:34:1",
               "sweep/frequencies = 40:34:1: range must be start:stop:step with stop >= start"},
      BadInput{"SweepStartUnknown", "sweep " + olson + "spheres64_200mV.prm --set 'sweep/starts=steady, sideways'",
               "sweep/starts = steady, sideways: must list steady, rest or thrown"},
      BadInput{"SweepStartTwice", "sweep " + olson + "spheres64_200mV.prm --set 'sweep/starts=rest, rest'",
               "sweep/starts = rest, rest: names rest twice"},
      // The mesh: missing, unreadable (for modes, which once opened its results file first, and run).
      BadInput{"MeshMissing", "modes " + cases + "beam/bare_beam.prm --set structure/model=solid "
                                                 "--set solid/mesh_file=missing.msh",
               "solid/mesh_file = missing.msh: cannot be opened"},
      BadInput{"MeshUnreadable", "modes " + cases + "beam/bare_beam.prm --set structure/model=solid "
                                                    "--set solid/mesh_file=garbage.msh",
               "solid/mesh_file = garbage.msh: The string <garbage> is not recognized"},
      BadInput{"MeshUnreadableForARun", "run " + olson + "spheres64_200mV.prm --set structure/model=solid "
                                                         "--set solid/mesh_file=garbage.msh",
               "solid/mesh_file = garbage.msh: The string <garbage> is not recognized"},
      // The start file: missing, its count against its header, against particles/count, a
      // sphere outside the cavity.
      BadInput{"StartFileMissing", "shake " + peers64 + " --set particles/start_file=missing.data",
               "particles/start_file = missing.data: cannot"},
      BadInput{"StartFileShorterThanItsHeader", "shake " + peers64 + " --set particles/start_file=short64.data",
               "particles/start_file = short64.data: LAMMPS data file: atom count does not match the Atoms section"},
      BadInput{"StartFileCountAgainstTheCase", "run " + olson + "spheres64_200mV.prm --set particles/count=63 "
                                                                "--set particles/start_file=" + fill64_start,
               "particles/count = 63: the start file " + fill64_start + " holds 64 spheres"},
      BadInput{"StartFileSphereOutsideTheCavity",
               "shake " + peers64 + " --set particles/start_file=" + fill64_start + " --set cavity/height=0.004",
               "particles/start_file = " + fill64_start + ": sphere 41 is not inside the"},
      // The output: a directory that does not exist, for a command that writes only at its end.
      BadInput{"OutputNotWritable", "sweep " + olson + "spheres64_200mV.prm -o {dir}/no/such/dir/s.h5",
               "-o '{dir}/no/such/dir/s.h5': cannot create the results file"}),
    [](const ::testing::TestParamInfo<BadInput>& param) { return std::string(param.param.name); });
} // namespace
