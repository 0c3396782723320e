// The DEM step as a user sets it (coupling/step_choice.h): a step that cannot resolve the scene's
// fastest contact, or that the structure cannot take, is refused before any work (exit 2, one
// line, no results file); `time/dt = auto` picks a step that meets time/accuracy and says so.
#include "run_pdamp.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <filesystem>

using namespace pdamp::testing;

namespace
{
  const std::string cases = PDAMP_SOURCE_DIR "/apps/cases/olson2003/";
  /// A short point: the refusals below must come before any of it.
  const std::string short_point = " --set time/settle=0.001 --set time/settle_max=0.001 --set time/min=0.002 "
                                  "--set time/max=0.002 --set sweep/frequencies=38 --set drive/frequency=38";

  void expect_refused(const Outcome& r, const std::string& start, const std::string& h5)
  {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.rfind(start, 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(h5)) << "no results file for a refused run";
  }
} // namespace

TEST(StepChoice, AStepThatCannotResolveTheContactsIsRefusedBeforeWork)
{
  // 64 x 1.59 mm spheres: the fastest contact (~2.4 m/s, a pair) lasts ~3.4 us, so 2 us is 1.7 steps.
  const std::string dir = scratch_dir("step_refused");
  for (const std::string command : {"run", "sweep"})
  {
    const std::string h5 = dir + "/" + command + ".h5";
    const auto        r  = run_pdamp(command + " " + cases + "spheres64_200mV.prm --set structure/model=lumped "
                                     "--set time/dt=2e-6 -o '" + h5 + "'" + short_point);
    expect_refused(r, "pdamp: error: time/dt = 2e-06: resolves the fastest contact this scene can produce", h5);
    EXPECT_NE(r.err.find("fewer than 3"), std::string::npos) << r.err;
  }
  const std::string h5    = dir + "/shake.h5";
  const std::string peers = PDAMP_SOURCE_DIR "/apps/cases/peers/";
  const auto        r     = run_pdamp("shake '" + peers + "shake_fill64.prm' --set particles/start_file='" + peers +
                                      "data.fill64' --set time/dt=3e-6 -o '" + h5 + "'");
  expect_refused(r, "pdamp: error: time/dt = 3e-06: resolves the fastest contact", h5);
}

TEST(StepChoice, AStepAboveTheStructuresStableStepIsRefusedBeforeTheFillSettles)
{
  // The 1-sphere fill (6.35 mm: ~14 us contacts at the fastest impact it can produce, 1.9 m/s)
  // resolves 3 us steps; the EB beam's stable step is ~1.4 us. Settling 100 s would take
  // minutes: the refusal must come before it.
  const std::string h5 = scratch_dir("step_stable") + "/run.h5";
  const auto        r  = run_pdamp("run " + cases + "one_sphere_200mV.prm --set structure/model=eb --set time/dt=3e-6 "
                                   "--set time/settle=100 --set time/settle_max=100 -o '" + h5 + "'");
  expect_refused(r, "pdamp: error: time/dt = 3e-06: the structure step 3e-06 s exceeds the structure's stable step",
                 h5);
}

TEST(StepChoice, AutoPicksAStepThatMeetsTheAccuracyAndRecordsIt)
{
  // The 512 fill's tip amplitude: its measured sensitivity to the per-impact loss is small
  // (docs/speed-accuracy, part g), so for 5 % the stability margin binds: the fastest contact
  // (~4.8 m/s, a pair, ~1.5 us) in 3.75 steps, ~0.4 us. At 0.01 % the answer binds.
  for (const std::string accuracy : {"0.05", "1e-4"})
  {
    const auto r = run_pdamp("run --json --quiet " + cases + "spheres512_400mV.prm --set structure/model=lumped "
                             "--set time/dt=auto --set time/accuracy=" + accuracy + short_point);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"dt_auto\":true"), std::string::npos) << r.out;
    const double dt = json_number(r.out, "dt_s"), n = json_number(r.out, "steps_per_contact");
    EXPECT_LE(json_number(r.out, "predicted_answer_error"), std::stod(accuracy) * (1.0 + 1e-9)) << r.out;
    EXPECT_GE(n, 3.75 * (1.0 - 1e-9)) << "never on the refusal's edge: " << r.out;
    EXPECT_GT(json_number(r.out, "typical_steps_per_contact"), n) << "the typical impact is slower: " << r.out;
    EXPECT_GT(dt, 5e-9) << r.out;
    EXPECT_LT(dt, 5e-7) << r.out;
    const char* limit = accuracy == "0.05" ? "\"dt_auto_limit\":\"stability\"" : "\"dt_auto_limit\":\"answer\"";
    EXPECT_NE(r.out.find(limit), std::string::npos) << r.out;
  }

  // A fixed step says what it resolves, and warns when the answer's predicted error is above
  // time/accuracy: the paper's 0.5 us gives the 64 fill's typical impact at 200mV ~13 steps, a
  // per-impact error up to ~6 % that moves its tip amplitude by under 1 % (0.7 %), and it warns
  // only when asked for less than that.
  const auto fixed = run_pdamp("run --json " + cases + "spheres64_200mV.prm --set structure/model=lumped" + short_point);
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  EXPECT_NE(fixed.out.find("\"dt_auto\":false"), std::string::npos) << fixed.out;
  EXPECT_DOUBLE_EQ(json_number(fixed.out, "dt_s"), 5e-7);
  EXPECT_LT(json_number(fixed.out, "predicted_answer_error"), 0.01) << fixed.out;
  EXPECT_EQ(fixed.err.find("pdamp: warning: time/dt"), std::string::npos) << fixed.err;
  const auto strict = run_pdamp("run --json " + cases + "spheres64_200mV.prm --set structure/model=lumped "
                                "--set time/accuracy=1e-4" + short_point);
  ASSERT_EQ(strict.exit_code, 0) << strict.err;
  EXPECT_NE(strict.err.find("pdamp: warning: time/dt = 5e-07 s resolves the typical impact of this scene"),
            std::string::npos) << strict.err;
  EXPECT_NE(strict.err.find("predicted error of the tip amplitude"), std::string::npos) << strict.err;
}

TEST(StepChoice, NoContactOfABouncingCoupledPointClosesFasterThanTheBound)
{
  // The 64 fill at the 400mV point where it damps most (37.54 Hz, lumped beam), 1 s from the
  // linear steady start: it lifts off, bounces and damps (tip amplitude 0.23 mm over the second, 0.41 mm with the fill rigid).
  // The bound (dem/impact_bound.h) takes the walls at the loaded structure's resonance peak,
  // 0.096 m/s (fem/cavity_envelope.h); measured fastest closings, settling included, ~0.2 (wall)
  // and ~0.3 m/s (pair) against 1.8 and 3.7 m/s.
  const auto r = run_pdamp("run --json --quiet " + cases + "spheres64_400mV.prm --set structure/model=lumped "
                           "--set drive/frequency=37.54 --set time/min=1 --set time/max=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(json_number(r.out, "tip_amplitude_m"), 0.29e-3) << "the fill must bounce and damp: " << r.out;
  EXPECT_LE(json_number(r.out, "largest_wall_closing_speed_m_s"), json_number(r.out, "largest_wall_impact_speed_m_s"))
    << r.out;
  EXPECT_LE(json_number(r.out, "largest_pair_closing_speed_m_s"), json_number(r.out, "largest_pair_impact_speed_m_s"))
    << r.out;
  EXPECT_GT(json_number(r.out, "cavity_speed_m_s"), 0.09) << "the loaded resonance's peak: " << r.out;
}

TEST(StepChoice, TimeDtTextOtherThanAutoOrSecondsIsRefused)
{
  for (const std::string bad : {"fast", "0", "-1e-6", "2", "1e-6s"})
  {
    const auto r = run_pdamp("run --set time/dt=" + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("time/dt = " + bad + ": must be auto or a step in seconds"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  }
}

TEST(ImpactCommand, DtListGivesOneValuePerStep)
{
  const auto r = run_pdamp("impact --json --dt-list '1e-8, 1e-7, 5e-7'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_array(r.out, "dt_s"), (std::vector<double>{1e-8, 1e-7, 5e-7}));
  const auto e = json_array(r.out, "restitution");
  ASSERT_EQ(e.size(), 3u);
  // Converging in dt: the finest two differ less than the coarsest two.
  EXPECT_LT(std::abs(e[0] - e[1]), std::abs(e[1] - e[2])) << r.out;
  EXPECT_EQ(json_array(r.out, "contact_time_s").size(), 3u);
  const auto bad = run_pdamp("impact --dt-list '1e-8, x'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err.rfind("pdamp: error: --dt-list = 1e-8, x: ", 0), 0u) << bad.err;
}

TEST(ContactGuards, ASphereThroughTheWallStopsTheImpactWithExitOneAndTheListKeepsItsResults)
{
  // --dt-list is the stability experiment (scripts/sa/stability.py): the 0.79 mm sphere at the
  // default impact speed (t_c 2.8 us) is resolved at 0.1 us; at 30 us (11 t_c) its first overlap
  // is met with a force that throws it back far faster than it came (the energy a coarse step
  // creates), and within 4 steps it is out of the 40 R box (`left the cavity`, checked at every
  // list rebuild). The failed step's values are null, its message is in `failure`, and the
  // command exits 1 with the first failure's message on one line.
  const auto r = run_pdamp("impact --json --set particles/diameter=0.79e-3 --dt-list '1e-7, 3e-5'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("pdamp: error: impact at time/dt = 0.000030 s: sphere 0 left the cavity at t = ", 0), 0u)
    << r.err;
  EXPECT_NE(r.err.find("the run went unstable (reduce time/dt)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_NE(r.out.find("\"restitution\":[0.9"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(",null]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"failure\":[\"\",\"sphere 0 left the cavity"), std::string::npos) << r.out;
  // What a run would refuse (t_c / 3) and what auto would take (t_c / n(time/accuracy), 1 % by
  // default: the impact's answer is its own loss), for this impact.
  const double t_c = json_number(r.out, "hertz_collision_time_s");
  EXPECT_NEAR(json_number(r.out, "refused_above_dt_s"), t_c / 3.0, 1e-9 * t_c);
  EXPECT_LT(json_number(r.out, "auto_dt_s"), t_c / 25.0) << r.out; // 1 % needs ~30 or more steps (chart (a))
}

TEST(ContactGuards, AFailedStepOfAListWithOutputLeavesAReadableFileAndNoAbort)
{
  // With -o the list's file is written, then closed before the exit-1 error (deal.II's HDF5
  // objects abort when destroyed during stack unwinding): one error line, the file readable
  // with the failed step as NaN.
  const std::string dir = scratch_dir("impact_list_failure");
  const auto r = run_pdamp("impact --quiet --set particles/diameter=0.79e-3 --dt-list '1e-7, 3e-5' -o '" + dir +
                           "/i.h5'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("pdamp: error: impact at time/dt = 0.000030 s: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line, no abort: " << r.err;
  dealii::HDF5::File file(dir + "/i.h5", dealii::HDF5::File::FileAccessMode::open);
  const auto         e = file.open_dataset("dt_list/restitution").read<std::vector<double>>();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_GT(e[0], 0.9);
  EXPECT_TRUE(std::isnan(e[1]));
}

TEST(ModesChoice, AutoRecordsKAndItsTruncationError)
{
  // At the first resonance one mode does (the others' share of the tip receptance at 38 Hz is
  // 5.2e-4); the band through the second bending mode needs more. Each point its own K: a fresh
  // sweep over 34, 38, 42 Hz keeps 5, 1, 5 (off the resonance the others' static share is a
  // larger part of the answer) and reports the most. `modes` reports what serves its band.
  const std::string modal =
    "--set structure/model=eb-modal --set structure/modes=auto --set particles/count=0 --set sweep/refine_rounds=0 ";
  const auto r = run_pdamp("run --json --quiet " + modal + "--set drive/frequency=38 --set time/min=0.2 --set time/max=0.2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_DOUBLE_EQ(json_number(r.out, "modes"), 1.0) << r.out;
  EXPECT_LE(json_number(r.out, "predicted_truncation_error"), 1e-3) << r.out;
  const std::string file  = scratch_dir("modes_choice") + "/sweep.h5";
  const auto        sweep = run_pdamp("sweep --json --quiet " + modal +
                                      "--set 'sweep/frequencies=34, 38, 42' --set time/min=0.05 --set time/max=0.05 -o " +
                                      file);
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  EXPECT_EQ(json_array(sweep.out, "modes_by_frequency"), (std::vector<double>{5.0, 1.0, 5.0})) << sweep.out;
  EXPECT_DOUBLE_EQ(json_number(sweep.out, "modes"), 5.0) << sweep.out;
  EXPECT_LE(json_number(sweep.out, "predicted_truncation_error"), 1e-3) << sweep.out;
  // The sweep file says the same (the validation table's error budget reads it there).
  dealii::HDF5::File h5(file, dealii::HDF5::File::FileAccessMode::open);
  auto               g = h5.open_group("sweep").open_group("modes");
  EXPECT_EQ(g.open_dataset("modes").read<std::vector<int>>(), (std::vector<int>{5}));
  auto truncation = g.open_dataset("predicted_truncation_error");
  EXPECT_EQ(truncation.get_attribute<std::string>("units"), "1");
  EXPECT_NEAR(truncation.read<std::vector<double>>().at(0), json_number(sweep.out, "predicted_truncation_error"), 1e-9);
  // A continued sweep carries one state from point to point: one structure, its points' largest K.
  const auto up = run_pdamp("sweep --json --quiet " + modal + "--set sweep/mode=up "
                            "--set 'sweep/frequencies=34, 38, 42' --set time/min=0.05 --set time/max=0.05");
  ASSERT_EQ(up.exit_code, 0) << up.err;
  EXPECT_EQ(json_array(up.out, "modes_by_frequency"), (std::vector<double>{5.0, 5.0, 5.0})) << up.out;
  const auto m = run_pdamp("modes --json " + modal + "--set 'sweep/frequencies=230:250:1'");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_GE(json_array(m.out, "frequencies_hz").size(), 2u) << m.out;
  // A fixed K is reported as it is, with no prediction; a model without modes reports neither.
  const auto fixed = run_pdamp("run --json --quiet --set structure/model=eb-modal --set structure/modes=3 "
                               "--set particles/count=0 --set time/min=0.2 --set time/max=0.2");
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  EXPECT_DOUBLE_EQ(json_number(fixed.out, "modes"), 3.0);
  EXPECT_NE(fixed.out.find("\"predicted_truncation_error\":null"), std::string::npos) << fixed.out;
  const auto lumped = run_pdamp("run --json --quiet --set structure/modes=auto --set particles/count=0 "
                                "--set time/min=0.2 --set time/max=0.2");
  ASSERT_EQ(lumped.exit_code, 0) << lumped.err;
  EXPECT_NE(lumped.out.find("\"modes\":null"), std::string::npos) << lumped.out;
  // Refused: a K that is not a whole number, or none (solid-modal's auto: tests/apps/solid_cli_test.cc).
  for (const std::string bad : {"--set structure/modes=2.5", "--set structure/modes=0"})
  {
    const auto e = run_pdamp("run " + bad);
    EXPECT_EQ(e.exit_code, 2) << bad << ": " << e.err;
    EXPECT_EQ(e.err.rfind("pdamp: error: structure/modes = ", 0), 0u) << e.err;
  }
}

TEST(ContactGuards, AnOverlapBeyondTenPercentStopsTheRunWithExitOne)
{
  // pdamp impact runs any step: at 60 m/s and 2 us the 0.79 mm sphere starts 1.5 steps above the
  // wall (dem/impact.cc) and is 60 um (15 % of its radius) into it at the second step. (At 30 m/s
  // it is 7.6 % in and is thrown back: the guard is not a resolution check.)
  const auto r = run_pdamp("impact --set impact/speed=60 --set time/dt=2e-6 --set particles/diameter=0.79e-3");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("overlap passed 10 % of its effective radius"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("went unstable (reduce time/dt)"), std::string::npos) << r.err;
}

TEST(ContactGuards, ContactsClosingFasterThanTheStepResolvesAreCountedAndWarnedOf)
{
  // The peers' 512 gas (0.79 mm) at 0.6 us: its fastest contact (bound 3.9 m/s, a pair; ~1.8 us
  // contact) gets 3.05 steps, so the step is accepted, but impacts faster than ~0.32 m/s get
  // fewer than 5 (7 of them in the first 0.05 s of shaking; the 1 - cos shake starts at rest).
  const std::string peers = PDAMP_SOURCE_DIR "/apps/cases/peers/";
  const auto        r     = run_pdamp("shake --json '" + peers + "shake_fill512.prm' --set particles/start_file='" +
                                      peers + "data.fill512' --set time/dt=6e-7 --set shake/duration=0.05 "
                                      "--set shake/window=0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(json_number(r.out, "under_resolved_contacts"), 0.0) << r.out;
  EXPECT_NE(r.err.find("contacts closed faster than time/dt = 6e-07 s resolves"), std::string::npos) << r.err;
}

TEST(ContactGuards, ASweepRecordsUnderResolvedContactsPerPointAndWarnsOfThem)
{
  // The 6.35 mm sphere at 400mV, 37.6 Hz, thrown and from rest, at 4.5 us: its fastest possible
  // contact (2.27 m/s) gets 3.06 steps, so the step is accepted, but impacts faster than ~0.5 m/s
  // get fewer than 5 (24 and 5 of them in these 3 s). Each point keeps its count, in the file
  // and in JSON, and the sweep warns of their sum once, as `run` does.
  const std::string dir = scratch_dir("sweep_under_resolved");
  const auto        r   = run_pdamp("sweep --json '" PDAMP_SOURCE_DIR "/apps/cases/olson2003/one_sphere_400mV.prm' "
                                    "--set structure/model=lumped --set sweep/frequencies=37.6 "
                                    "--set 'sweep/starts=thrown, rest' --set sweep/refine_rounds=0 --set time/dt=4.5e-6 "
                                    "--set time/min=3 --set time/max=3 -o '" + dir + "/s.h5'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> counts = json_array(r.out, "under_resolved_contacts");
  ASSERT_EQ(counts.size(), 2u) << r.out;
  EXPECT_GT(counts[0], 0.0) << r.out;
  EXPECT_GT(counts[1], 0.0) << r.out;
  const std::string total = std::to_string(static_cast<long long>(counts[0] + counts[1]));
  EXPECT_NE(r.err.find("pdamp: warning: " + total + " contacts closed faster than time/dt = 4.5e-06 s resolves"),
            std::string::npos) << r.err;
  dealii::HDF5::File file(dir + "/s.h5", dealii::HDF5::File::FileAccessMode::open);
  EXPECT_EQ(file.open_dataset("sweep/under_resolved_contacts").read<std::vector<double>>(), counts);
  // The file says what its step leaves: the step, the fastest contact's steps and the tip
  // amplitude's predicted error, as JSON has them (write_step_choice).
  const auto step = file.open_group("sweep").open_group("step");
  EXPECT_EQ(step.open_dataset("dt").read<std::vector<double>>(), std::vector<double>{4.5e-6});
  EXPECT_EQ(step.open_dataset("dt").get_attribute<std::string>("units"), "s");
  EXPECT_EQ(step.open_dataset("dt_auto").read<std::vector<int>>(), std::vector<int>{0});
  EXPECT_NEAR(step.open_dataset("steps_per_contact").read<std::vector<double>>().at(0),
              json_number(r.out, "steps_per_contact"), 1e-9 * json_number(r.out, "steps_per_contact"));
  EXPECT_NEAR(step.open_dataset("predicted_answer_error").read<std::vector<double>>().at(0),
              json_number(r.out, "predicted_answer_error"), 1e-9);
  EXPECT_EQ(step.get_attribute<std::string>("auto_limit"), "answer");
}
