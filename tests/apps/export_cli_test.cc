// Export (docs/reference/export.md) as a user runs it: `--uff` of modes, sweep and run parsed back by a
// minimal reader of the Universal File Format; `run -o` series with units and an XDMF file whose
// every HDF5 reference exists in the results file with the shape it claims.
#include "core/constants.h"
#include "run_pdamp.h"
#include "uff_records.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <regex>
#include <sstream>

using namespace pdamp::testing;
using pdamp::two_pi;

namespace
{
  // E13.5 keeps 6 significant digits: a printed value is within half a unit of the 6th digit,
  // 5e-6 relative; E20.12 keeps 13 (5e-13, so 1e-12 allows for the division in |H| = A/F).
  constexpr double e13_rel  = 5e-6;
  constexpr double e20_rel  = 1e-12;

  /// The 164 units dataset every pdamp universal file starts with: SI.
  void expect_si_units_first(const std::vector<Dataset>& sets)
  {
    ASSERT_FALSE(sets.empty());
    ASSERT_EQ(sets[0].number, 164);
    ASSERT_EQ(sets[0].lines.size(), 3u);
    const auto r1 = fields(sets[0].lines[0], {10, 20, 10});
    EXPECT_EQ(std::stoi(r1[0]), 1) << "units code 1 = SI";
    EXPECT_EQ(numbers(sets[0].lines[1], 25), (std::vector<double>{1.0, 1.0, 1.0}));
  }

  /// Record 6 of dataset 58: Format(2(I5,I10),2(1X,10A1,I10,I4)).
  std::vector<std::string> record6_58(const std::string& line) { return fields(line, {5, 10, 5, 10, 1, 10, 10, 4, 1, 10, 10, 4}); }
} // namespace

// Modes of the EB beam: one 55 per mode, frequencies and modal masses equal to the JSON's to
// the printed precision, 6 values at each of the 21 beam nodes and the cavity node, the shape
// scaled to unit cavity z (so the modal mass field is the JSON's modal mass).
TEST(ExportUff, ModesHaveOne55PerModeWithTheJsonFrequencies)
{
  const std::string dir = scratch_dir("uff_modes");
  const auto r = run_pdamp("modes --json --set structure/model=eb --set structure/modes=4 --uff '" + dir +
                           "/m.uff' -o '" + dir + "/m.h5'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto f  = json_array(r.out, "frequencies_hz");
  const auto mm = json_array(r.out, "modal_masses_kg");
  ASSERT_EQ(f.size(), 4u);

  const auto sets = read_uff(dir + "/m.uff");
  expect_si_units_first(sets);
  const auto nodes = of_number(sets, 2411);
  ASSERT_EQ(nodes.size(), 1u);
  ASSERT_EQ(nodes[0].lines.size(), 2u * 22u) << "21 beam nodes (20 elements, root included) + the cavity node";
  EXPECT_EQ(std::stoi(fields(nodes[0].lines[42], {10})[0]), 1001);
  EXPECT_NEAR(numbers(nodes[0].lines[41], 25)[0], 0.3048, 1e-15) << "last beam node at the free end";

  const auto modes = of_number(sets, 55);
  ASSERT_EQ(modes.size(), f.size());
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    const auto& m = modes[i].lines;
    // 5 ID lines, records 6-8, then 22 x (node line, one line of 6 values).
    ASSERT_EQ(m.size(), 5u + 3u + 2u * 22u);
    EXPECT_EQ(fields(m[5], {10, 10, 10, 10, 10, 10}),
              (std::vector<std::string>{"         1", "         2", "         3", "         8", "         2",
                                        "         6"}));
    EXPECT_EQ(std::stoi(fields(m[6], {10, 10, 10, 10})[3]), static_cast<int>(i + 1)) << "mode number";
    EXPECT_NE(m[4].find("ry = -dw/dx (about +y)"), std::string::npos) << "the rotation convention, stated: " << m[4];
    const auto r8 = numbers(m[7], 13);
    ASSERT_EQ(r8.size(), 4u);
    EXPECT_NEAR(r8[0], f[i], e13_rel * f[i]) << "frequency of mode " << i + 1;
    EXPECT_NEAR(r8[1], mm[i], e13_rel * mm[i]) << "modal mass of mode " << i + 1;
    EXPECT_DOUBLE_EQ(r8[2], 0.002) << "the modal damping ratio (default beam/damping_ratio)";
    for (std::size_t n = 0; n < 22; ++n)
      EXPECT_EQ(numbers(m[9 + 2 * n], 13).size(), 6u) << "6 values at node line " << n;
    EXPECT_EQ(numbers(m[8], 10)[0], 1.0) << "first node is the root";
    EXPECT_EQ(numbers(m[9], 13), std::vector<double>(6, 0.0)) << "the clamped root does not move";
    EXPECT_EQ(numbers(m[5 + 3 + 2 * 21 + 1], 13)[2], 1.0) << "unit cavity z";
  }
  // One sign for rotation y in both files (the right-hand rotation about +y, -dw/dx): at the tip
  // node the ratio rotation / translation of mode 1 is the same in UFF and HDF5 (UFF's E13.5 to
  // its 6 digits; the files scale the shape differently), and negative (the slope is positive).
  dealii::HDF5::File h5(dir + "/m.h5", dealii::HDF5::File::FileAccessMode::open);
  auto               group = h5.open_group("modes");
  const auto z   = group.open_dataset("shape_translation_z").read<std::vector<double>>(); // 21 x 4, row-major
  const auto ry  = group.open_dataset("shape_rotation_y").read<std::vector<double>>();
  const auto tip = numbers(modes[0].lines[9 + 2 * 20], 13);
  ASSERT_EQ(z.size(), 21u * 4u);
  EXPECT_NEAR(ry[20 * 4] / z[20 * 4], tip[4] / tip[2], 2e-5 * std::abs(tip[4] / tip[2]));
  EXPECT_LT(ry[20 * 4] / z[20 * 4], 0.0);
  EXPECT_EQ(group.get_attribute<std::string>("shape_rotation_y"),
            "right-hand rotation about +y = -dw/dx (minus the beam's slope), as UFF ry");
}

TEST(ExportUff, LumpedModesHaveTheCavityNodeOnly)
{
  const std::string dir = scratch_dir("uff_modes_lumped");
  const auto        r   = run_pdamp("modes --json --uff '" + dir + "/m.uff'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto sets = read_uff(dir + "/m.uff");
  ASSERT_EQ(sets.size(), 3u);
  EXPECT_EQ(sets[1].number, 2411);
  EXPECT_EQ(sets[1].lines.size(), 2u);
  ASSERT_EQ(sets[2].number, 55);
  EXPECT_NEAR(numbers(sets[2].lines[7], 13)[0], json_number(r.out, "frequencies_hz"),
              e13_rel * json_number(r.out, "frequencies_hz"));
}

// A linear sweep (no particles): the 58 FRF holds, per point, H = amplitude/F exp(i phase) as
// the JSON reports amplitude, phase and force; frequencies round-trip to E13.5's precision.
TEST(ExportUff, SweepFrfIsAmplitudeOverForce)
{
  const std::string dir = scratch_dir("uff_sweep");
  const auto        r = run_pdamp("sweep --json --quiet --set particles/count=0 --set 'sweep/frequencies=36.5, 38, 39.25' "
                                  "--set sweep/refine_rounds=0 --set time/min=0.5 --set time/max=0.5 --uff '" + dir +
                                  "/s.uff'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto   freq = json_array(r.out, "frequency_hz"), amp = json_array(r.out, "tip_amplitude_m"),
             phase = json_array(r.out, "tip_phase_rad");
  const double force = json_number(r.out, "tip_force_n");
  ASSERT_EQ(freq.size(), 3u);

  const auto sets = read_uff(dir + "/s.uff");
  expect_si_units_first(sets);
  ASSERT_EQ(of_number(sets, 2411).size(), 1u);
  const auto frf = of_number(sets, 58);
  ASSERT_EQ(frf.size(), 1u) << "one direction (fresh)";
  const auto& l = frf[0].lines;
  ASSERT_EQ(l.size(), 5u + 6u + 3u) << "ID lines, records 6-11, one line per point";
  const auto r6 = record6_58(l[5]);
  EXPECT_EQ(std::stoi(r6[0]), 4) << "function type 4: frequency response function";
  EXPECT_EQ(std::stoi(r6[6]), 1001);
  EXPECT_EQ(std::stoi(r6[7]), 3) << "+Z";
  const auto r7 = fields(l[6], {10, 10, 10, 13, 13, 13});
  EXPECT_EQ(std::stoi(r7[0]), 6) << "complex double";
  EXPECT_EQ(std::stoi(r7[1]), 3);
  EXPECT_EQ(std::stoi(r7[2]), 0) << "uneven abscissa";
  // Abscissa frequency [Hz], ordinate displacement (length exponent 1) per force (force exponent 1).
  EXPECT_EQ(fields(l[7], {10, 5, 5, 5, 1, 20, 1, 20})[5], "Frequency           ");
  EXPECT_EQ(std::stoi(fields(l[7], {10})[0]), 18);
  EXPECT_EQ(fields(l[8], {10, 5, 5, 5}), (std::vector<std::string>{"         8", "    1", "    0", "    0"}));
  EXPECT_EQ(fields(l[9], {10, 5, 5, 5}), (std::vector<std::string>{"        13", "    0", "    1", "    0"}));
  for (std::size_t k = 0; k < 3; ++k)
  {
    const auto v = fields(l[11 + k], {13, 20, 20});
    ASSERT_EQ(l[11 + k].size(), 53u) << "E13.5, 2E20.12";
    EXPECT_NEAR(number(v[0]), freq[k], e13_rel * freq[k]);
    const std::complex<double> h(number(v[1]), number(v[2]));
    EXPECT_NEAR(std::abs(h), amp[k] / force, e20_rel * amp[k] / force) << "point " << k;
    EXPECT_NEAR(std::arg(h), phase[k], 1e-11) << "point " << k;
  }
}

TEST(ExportUff, SweepBothDirectionsGiveTwoFrfs)
{
  const std::string dir = scratch_dir("uff_sweep_both");
  const auto        r = run_pdamp("sweep --quiet --set particles/count=0 --set sweep/frequencies=37:39:1 --set sweep/mode=both "
                                  "--set time/min=0.3 --set time/max=0.3 --uff '" + dir + "/s.uff'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto frf = of_number(read_uff(dir + "/s.uff"), 58);
  ASSERT_EQ(frf.size(), 2u);
  EXPECT_NE(frf[0].lines[0].find("up sweep"), std::string::npos) << frf[0].lines[0];
  EXPECT_NE(frf[1].lines[0].find("down sweep"), std::string::npos) << frf[1].lines[0];
  for (const auto& d : frf)
  {
    ASSERT_EQ(d.lines.size(), 5u + 6u + 3u);
    // Ascending frequency in both, the decreasing branch included.
    EXPECT_LT(number(fields(d.lines[11], {13})[0]), number(fields(d.lines[13], {13})[0]));
  }
}

TEST(ExportUff, BadPathIsRefusedNamingTheOption)
{
  const auto r = run_pdamp("modes --uff /nonexistent-folder/m.uff");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pdamp: error: --uff"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/nonexistent-folder/m.uff"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const auto s = run_pdamp("run --samples-per-cycle 2");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("--samples-per-cycle"), std::string::npos) << s.err;
}

// `run -o` with one bouncing sphere: series with units, evenly spaced about 50 per cycle; the
// XDMF is well-formed XML whose every HDF5 reference exists with the dimensions it states; the
// UFF time series equal the HDF5 series to E20.12's precision.
TEST(ExportRun, SeriesSnapshotsXdmfAndUff)
{
  const std::string dir = scratch_dir("run_export");
  const auto        r   = run_pdamp("run --json --quiet --set particles/count=1 --set particles/diameter=6.35e-3 "
                                    "--set particles/model=dem --set time/settle=0.02 --set time/min=0.3 "
                                    "--set time/max=0.3 -o '" + dir +
                                    "/r.h5' --uff '" + dir + "/r.uff'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double f = 38.0, force = json_number(r.out, "tip_force_n");

  std::vector<double> t, z, a, F;
  double              dt_sample = 0.0;
  {
    // Closed before Python opens the file (HDF5 locks files open for reading too).
    dealii::HDF5::File h5(dir + "/r.h5", dealii::HDF5::File::FileAccessMode::open);
    auto               series = h5.open_group("series");
    t = series.open_dataset("time").read<std::vector<double>>();
    z = series.open_dataset("tip_displacement").read<std::vector<double>>();
    a = series.open_dataset("tip_acceleration").read<std::vector<double>>();
    F = series.open_dataset("drive_force").read<std::vector<double>>();
    EXPECT_EQ(series.open_dataset("time").get_attribute<std::string>("units"), "s");
    EXPECT_EQ(series.open_dataset("tip_displacement").get_attribute<std::string>("units"), "m");
    EXPECT_EQ(series.open_dataset("tip_acceleration").get_attribute<std::string>("units"), "m/s^2");
    EXPECT_EQ(series.open_dataset("drive_force").get_attribute<std::string>("units"), "N");
    dt_sample = series.open_dataset("sample_interval").read<std::vector<double>>()[0];
  }
  ASSERT_EQ(z.size(), t.size());
  ASSERT_EQ(a.size(), t.size());
  ASSERT_EQ(F.size(), t.size());
  // Every m-th step of 0.5 us: the interval is within half a step of 1/(50 f).
  EXPECT_NEAR(dt_sample, 1.0 / (50.0 * f), 0.5 * 0.5e-6);
  EXPECT_EQ(t.front(), 0.0);
  for (std::size_t k = 1; k < t.size(); ++k)
    ASSERT_NEAR(t[k] - t[k - 1], dt_sample, 1e-12) << "evenly spaced (the step sum is compensated)";
  EXPECT_NEAR(t.back(), 0.3, dt_sample);
  for (std::size_t k = 0; k < t.size(); k += 97)
    EXPECT_NEAR(F[k], force * std::sin(two_pi * f * t[k]), 1e-15);
  // The sphere bounces: the tip moves by more than its settling noise.
  EXPECT_GT(*std::max_element(z.begin(), z.end()), 1e-6);

  // XDMF checked against the HDF5 file (tests/apps/check_xdmf.py: references and their
  // dimensions, explicit connectivity for every topology, one attribute value per node). 0.3 s at
  // 38 Hz is 11 cycles, so the last 5 cycles x 20 snapshots are all kept: per object a temporal
  // collection of 100 grids, the beam a polyline of 21 nodes, the sphere one vertex cell, the
  // cavity 12 edges over its 8 corners.
  const auto py = run_shell("HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 " PDAMP_SOURCE_DIR "/tests/apps/check_xdmf.py '" + dir + "/r.xdmf'");
  ASSERT_EQ(py.exit_code, 0) << py.out << py.err;
  EXPECT_EQ(py.out, "beam: 100 grids, 21 points, 20 cells\nparticles: 100 grids, 1 points, 1 cells\n"
                    "cavity: 100 grids, 8 points, 12 cells\n");
  // And one file per object (for Xdmf3ReaderS, which reads a file's grids as one dataset).
  for (const std::string object : {"beam", "particles", "cavity"})
  {
    const auto one = run_shell("HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 " PDAMP_SOURCE_DIR
                               "/tests/apps/check_xdmf.py '" + dir + "/r_" + object + ".xdmf'");
    EXPECT_EQ(one.exit_code, 0) << one.out << one.err;
    EXPECT_EQ(one.out.rfind(object + ": 100 grids, ", 0), 0u) << one.out;
  }

  const auto sets = read_uff(dir + "/r.uff");
  expect_si_units_first(sets);
  const auto ts = of_number(sets, 58);
  ASSERT_EQ(ts.size(), 3u) << "tip displacement, tip acceleration, drive force";
  const std::vector<double>* hdf[] = {&z, &a, &F};
  const int                  ordinate_type[] = {8, 12, 13};
  for (std::size_t s = 0; s < 3; ++s)
  {
    const auto& l = ts[s].lines;
    EXPECT_EQ(std::stoi(record6_58(l[5])[0]), 1) << "function type 1: time response";
    const auto r7 = fields(l[6], {10, 10, 10, 13, 13, 13});
    EXPECT_EQ(std::stoi(r7[0]), 4) << "real double";
    EXPECT_EQ(static_cast<std::size_t>(std::stoi(r7[1])), t.size());
    EXPECT_EQ(std::stoi(r7[2]), 1) << "even abscissa";
    EXPECT_NEAR(number(r7[4]), dt_sample, e13_rel * dt_sample);
    EXPECT_EQ(std::stoi(fields(l[7], {10})[0]), 17) << "abscissa time";
    EXPECT_EQ(std::stoi(fields(l[8], {10})[0]), ordinate_type[s]);
    std::vector<double> values;
    for (std::size_t j = 11; j < l.size(); ++j)
      for (const double v : numbers(l[j], 20))
        values.push_back(v);
    ASSERT_EQ(values.size(), t.size());
    EXPECT_EQ(l.size() - 11, (t.size() + 3) / 4) << "4E20.12 per line";
    for (std::size_t k = 0; k < t.size(); ++k)
      ASSERT_NEAR(values[k], (*hdf[s])[k], 5e-13 * std::abs((*hdf[s])[k]) + 1e-300) << "series " << s << " at " << k;
  }
}

// Without particles (structure alone, eb-modal): the XDMF shows the beam only.
TEST(ExportRun, BeamOnlyXdmfWithoutParticles)
{
  const std::string dir = scratch_dir("run_export_beam");
  const auto        r = run_pdamp("run --quiet --set particles/count=0 --set structure/model=eb-modal --set time/min=0.3 "
                                  "--set time/max=0.3 --snapshot-cycles 2 -o '" + dir + "/r.h5'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string xdmf = read_file(dir + "/r.xdmf");
  EXPECT_NE(xdmf.find("r.h5:/beam/position_39"), std::string::npos) << "2 cycles x 20 snapshots";
  EXPECT_EQ(xdmf.find("r.h5:/beam/position_40"), std::string::npos);
  EXPECT_EQ(xdmf.find("particles"), std::string::npos);
  dealii::HDF5::File h5(dir + "/r.h5", dealii::HDF5::File::FileAccessMode::open);
  const auto         p = h5.open_group("beam").open_dataset("position_39").read<std::vector<double>>();
  ASSERT_EQ(p.size(), 3u * 21u);
  EXPECT_EQ(p[2], 0.0) << "the root is clamped";
  EXPECT_NE(p[3 * 20 + 2], 0.0) << "the tip moves";
}
