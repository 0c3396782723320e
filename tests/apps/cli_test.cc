// The pdamp program's common machinery, exercised as a user would: parameter files, --set, error
// classes (one line on stderr, exit 2), params output re-read to the same values.
#include "run_pdamp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

using namespace pdamp::testing;

namespace
{
  /// `set KEY = VALUE` in .prm output, whatever the alignment padding (it follows the longest key).
  bool has_entry(const std::string& prm, const std::string& key, const std::string& value)
  {
    return std::regex_search(prm, std::regex("set " + key + " += " + value + "( |\n)"));
  }

  bool is_one_error_line(const std::string& err)
  {
    return err.rfind("pdamp: error: ", 0) == 0 && std::count(err.begin(), err.end(), '\n') == 1 &&
           err.back() == '\n';
  }
} // namespace

TEST(Params, PrintsEverySectionWithHelpAndUnits)
{
  const auto r = run_pdamp("params");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* section : {"beam", "cavity", "particles", "material", "structure", "solid", "drive", "time",
                              "steady", "sweep", "impact", "shake"})
    EXPECT_NE(r.out.find(std::string("subsection ") + section + "\n"), std::string::npos) << section;
  EXPECT_NE(r.out.find("# Young's modulus E [Pa]"), std::string::npos);
  EXPECT_TRUE(has_entry(r.out, "E0", "1\\.896e\\+11"));
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(Params, OutputReparsesToSameValues)
{
  const std::string dir   = scratch_dir("reparse");
  const auto        first = run_pdamp("params --set beam/length=0.5 --set sweep/frequencies='36, 37.5' "
                                      "--set material/contact_law=hertz-mindlin --seed 11");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  write_file(dir + "/case.prm", first.out);

  const auto again = run_pdamp("params '" + dir + "/case.prm'");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, first.out);

  // The JSON view of both agrees too (values, defaults, patterns).
  const auto json_first = run_pdamp("params --json --set beam/length=0.5 --set sweep/frequencies='36, 37.5' "
                                    "--set material/contact_law=hertz-mindlin --seed 11");
  const auto json_again = run_pdamp("params --json '" + dir + "/case.prm'");
  ASSERT_EQ(json_first.exit_code, 0);
  EXPECT_EQ(json_again.out, json_first.out);
  EXPECT_NE(json_first.out.find("\"value\": \"hertz-mindlin\""), std::string::npos);
}

TEST(Params, SetOverridesWinOverFile)
{
  const std::string dir = scratch_dir("override");
  write_file(dir + "/case.prm", "subsection beam\n  set length = 0.5\n  set elements = 7\nend\n");
  const auto r = run_pdamp("params '" + dir + "/case.prm' --set beam/length=0.4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has_entry(r.out, "length", "0\\.4")) << r.out;
  EXPECT_TRUE(has_entry(r.out, "elements", "7")) << "file entries not overridden stay";
}

TEST(Params, SeedOptionSetsParticleSeed)
{
  const auto r = run_pdamp("params --set particles/seed=3 --seed 9");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has_entry(r.out, "seed", "9")) << "--seed is applied after --set";
}

TEST(Params, JsonIsOneObjectOnStdout)
{
  const auto r = run_pdamp("params --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_FALSE(r.out.empty());
  EXPECT_EQ(r.out.front(), '{');
  int depth = 0, objects = 0;
  for (const char c : r.out)
  {
    if (c == '{' && depth++ == 0)
      ++objects;
    if (c == '}')
      --depth;
  }
  EXPECT_EQ(depth, 0);
  EXPECT_EQ(objects, 1);
  EXPECT_TRUE(r.err.empty());
}

// Every class of bad input: exit code 2, one line naming the entry and the value.
struct BadInput
{
  const char* name;
  const char* case_text; // written to case.prm when not null
  const char* args;      // after `params`; CASE stands for the case file's path
  const char* expected;  // must appear in the error line
};

// Test names in ctest show the case's name, not its bytes.
void PrintTo(const BadInput& bad, std::ostream* os) { *os << bad.name; }

class ParamsErrors : public ::testing::TestWithParam<BadInput>
{
};

TEST_P(ParamsErrors, ExitTwoWithOneLine)
{
  const BadInput&   bad  = GetParam();
  const std::string dir  = scratch_dir(std::string("error_") + bad.name);
  std::string       args = bad.args;
  if (bad.case_text != nullptr)
    write_file(dir + "/case.prm", bad.case_text);
  if (const auto at = args.find("CASE"); at != std::string::npos)
    args.replace(at, 4, "'" + dir + "/case.prm'");
  if (const auto at = args.find("DIR"); at != std::string::npos)
    args.replace(at, 3, "'" + dir + "'");

  const auto r = run_pdamp("params " + args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(is_one_error_line(r.err)) << r.err;
  EXPECT_NE(r.err.find(bad.expected), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << "nothing on stdout after an error";
}

INSTANTIATE_TEST_SUITE_P(
  EveryClass, ParamsErrors,
  ::testing::Values(
    BadInput{"unknown_key_in_file", "subsection beam\n  set lenght = 1\nend\n", "CASE", "<lenght>"},
    BadInput{"unknown_section_in_file", "subsection bream\n  set length = 1\nend\n", "CASE", "bream"},
    BadInput{"out_of_range_in_file", "subsection beam\n  set length = 30.48\nend\n", "CASE", "30.48"},
    BadInput{"not_a_number_in_file", "subsection time\n  set dt = fast\nend\n", "CASE", "fast"},
    BadInput{"unknown_key_set", nullptr, "--set beam/lenght=1", "beam/lenght=1"},
    BadInput{"unknown_section_set", nullptr, "--set bream/length=1", "bream"},
    BadInput{"out_of_range_set", nullptr, "--set beam/damping_ratio=2", "beam/damping_ratio=2"},
    BadInput{"bad_selection_set", nullptr, "--set structure/model=timoshenko", "timoshenko"},
    BadInput{"malformed_set_no_equals", nullptr, "--set beam/length", "beam/length"},
    BadInput{"malformed_set_no_section", nullptr, "--set length=1", "length=1"},
    BadInput{"missing_file", nullptr, "DIR/absent.prm", "absent.prm"},
    BadInput{"unreadable_file", nullptr, "DIR", "cannot read case file"},
    BadInput{"invalid_relation", nullptr, "--set particles/diameter=0.02", "particles/diameter = 0.02"},
    BadInput{"zero_step", nullptr, "--set time/dt=0", "time/dt = 0"},
    BadInput{"bad_sweep_list", nullptr, "--set sweep/frequencies=30:20:1", "sweep/frequencies = 30:20:1"},
    BadInput{"unknown_option", nullptr, "--bogus", "--bogus"},
    BadInput{"bad_seed", nullptr, "--seed minus", "minus"},
    BadInput{"continued_start", nullptr, "--set time/start=continued", "time/start = continued"},
    BadInput{"settle_max_below_settle", nullptr, "--set time/settle=0.5 --set time/settle_max=0.1",
             "time/settle_max = 0.1"},
    BadInput{"unwritable_output", nullptr, "-o DIR/no/such/dir.h5", "-o"}),
  [](const ::testing::TestParamInfo<BadInput>& param_info) { return std::string(param_info.param.name); });

// An output that cannot be written is refused before any work: every subcommand that
// writes -o checks it after parsing, before a structure is built or a fill settles (a sweep would
// otherwise find out after its first point), with one line, exit 2, and no file left behind.
TEST(OutputPath, AnUnwritableOutputIsRefusedBeforeAnyWork)
{
  const std::string olson = PDAMP_SOURCE_DIR "/apps/cases/olson2003/";
  const std::string peers = PDAMP_SOURCE_DIR "/apps/cases/peers/";
  const std::string bad   = "/nonexistent_pdamp_dir/results.h5";
  const std::vector<std::string> commands = {
    "sweep '" + olson + "spheres64_200mV.prm'", "run '" + olson + "spheres64_200mV.prm'",
    "shake '" + peers + "shake_fill64.prm' --set particles/start_file='" + peers + "data.fill64'", "modes", "impact",
    "params"};
  for (const std::string& command : commands)
  {
    const auto r = run_pdamp(command + " -o '" + bad + "'");
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_TRUE(is_one_error_line(r.err)) << command << ": " << r.err; // no settling warning before it
    EXPECT_NE(r.err.find("-o '" + bad + "': cannot create the results file"), std::string::npos) << r.err;
  }
  // A writable one leaves no probe behind.
  const std::string dir = scratch_dir("output_probe");
  const auto        ok  = run_pdamp("params -o '" + dir + "/p.h5'");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto listing = run_shell("ls -A '" + dir + "'");
  EXPECT_EQ(listing.out, "p.h5\n");
}

// Paths a case file names (start file, mesh) are relative to the case file's directory, from
// whatever directory pdamp runs in; a path given with --set is relative to the working directory.
TEST(CaseFiles, RelativePathsInACaseFileResolveAgainstItsDirectory)
{
  const std::string dir = scratch_dir("case_relative_paths");
  const std::string copy = "mkdir -p '" + dir + "/case' && cp " PDAMP_SOURCE_DIR "/apps/cases/peers/shake_fill64.prm " +
                           PDAMP_SOURCE_DIR "/apps/cases/peers/data.fill64 '" + dir + "/case/'";
  ASSERT_EQ(run_shell(copy).exit_code, 0);
  const std::string shake = " --set time/settle=0.001 --set shake/duration=0.002 --set shake/window=0.002 -q --json";
  const auto        r     = run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " shake case/shake_fill64.prm" + shake);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_DOUBLE_EQ(json_number(r.out, "n_particles"), 64.0) << r.out;
  const auto p = run_shell("cd '" + dir + "' && " + PDAMP_BINARY + " params case/shake_fill64.prm");
  EXPECT_TRUE(has_entry(p.out, "start_file", "case/data\\.fill64")) << p.out;
  // From --set the same name is looked for in the working directory, where there is none.
  const auto set = run_shell("cd '" + dir + "' && " + PDAMP_BINARY +
                             " shake case/shake_fill64.prm --set particles/start_file=data.fill64" + shake);
  EXPECT_EQ(set.exit_code, 2) << set.err;
  EXPECT_TRUE(is_one_error_line(set.err)) << set.err;
  EXPECT_NE(set.err.find("particles/start_file = data.fill64: cannot read"), std::string::npos) << set.err;
}

// The study subcommands hand --help to their scripts, so a user sees the scripts' options.
TEST(StudyCommands, HelpListsTheScriptsOptions)
{
  const std::pair<std::string, std::vector<std::string>> studies[] = {
    {"validate olson2003 --help", {"--profile", "--models", "--levels", "--cases", "--ranks", "--out", "--no-run"}},
    {"study speed-accuracy --help", {"--quick", "--parts", "--out", "--replot"}},
    {"compare --help", {"--models", "--second-mode", "--ranks", "--out"}}};
  for (const auto& [command, options] : studies)
  {
    const auto r = run_pdamp(command);
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
    for (const auto& option : options)
      EXPECT_NE(r.out.find(option), std::string::npos) << command << " lacks " << option << ":\n" << r.out;
  }
  const auto bare = run_pdamp("validate --help");
  EXPECT_EQ(bare.exit_code, 0) << bare.err;
  EXPECT_NE(bare.out.find("pdamp validate olson2003 --help"), std::string::npos) << bare.out;
  const auto missing = run_pdamp("validate");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(missing.err)) << missing.err;
}
