// `pdamp predict` as a user runs it: a map of a fill that rides along at every level predicts
// the rigid fill's frequency response, its curves are a sweep file and a UFF FRF, and maps it
// cannot use are refused with exit 2.
#include "tests/apps/run_pdamp.h"
#include "tests/apps/uff_records.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

using namespace pdamp::testing;

namespace
{
  const std::string case64 = std::string(PDAMP_SOURCE_DIR) + "/apps/cases/olson2003/spheres64_200mV.prm";

  /// The 64 fill's mass as `pdamp characterize` reports it (one resting cell).
  double fill64_mass()
  {
    const auto r = run_pdamp("characterize " + std::string(PDAMP_SOURCE_DIR) +
                             "/apps/cases/olson2003/fill64.prm --set characterize/gamma=0.25 "
                             "--set characterize/thrown=false --set characterize/ring_in=1 --set characterize/ring_in_time=0 "
                             "--set characterize/cycles=8 --set time/settle_max=0.05 --json --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json_array(r.out, "fill_mass").at(0);
  }

  /// A map as `pdamp characterize` writes it: M*/m = mu(Gamma) at 38 Hz, both starts alike.
  void write_map(const std::string& path, const double mass, const std::vector<double>& gamma,
                 const std::vector<double>& re, const std::vector<double>& im)
  {
    dealii::HDF5::File  f(path, dealii::HDF5::File::FileAccessMode::create);
    dealii::HDF5::Group g = f.create_group("characterize");
    std::vector<double> G, F, T, R, I, S, M;
    for (const double thrown : {0.0, 1.0})
      for (std::size_t k = 0; k < gamma.size(); ++k)
      {
        G.push_back(gamma[k]);
        F.push_back(38.0);
        T.push_back(thrown);
        R.push_back(re[k]);
        I.push_back(im[k]);
        S.push_back(1e-3);
        M.push_back(mass);
      }
    for (const auto& [name, v] : std::vector<std::pair<std::string, std::vector<double>>>{
           {"gamma", G}, {"frequency", F}, {"thrown", T}, {"apparent_mass_re", R}, {"apparent_mass_im", I},
           {"apparent_mass_re_stderr", S}, {"apparent_mass_im_stderr", S}, {"fill_mass", M}})
      g.write_dataset(name, v);
  }

  const std::string lumped = " --set structure/model=lumped --set sweep/frequencies=36.5:39.5:0.5";
  /// Below, on and above the first resonance.
  const std::string modal = " --set structure/model=eb-modal --set sweep/frequencies=36.5,37.5,38.5";
} // namespace

// A fill that moves with the cavity at every level (M*/m = 1) is the rigid fill: the prediction
// has the frequency response of the rigid fill's sweep (`particles/model = rigid`, whose points
// start in the linear steady state). Both carry the fill on the empty structure's modes with its
// drive (fem/carried_body.h), so they are one linear model, and the sweep's points differ from
// its exact response by the central difference's error only, within 1e-3 even on a resonance
// flank (coupling/frequency_point.cc; measured 3e-5 to 2e-4 here). 1e-3 is far below what a wrong
// mass or stiffness changes between the resonance's flanks (a 1e-3 shift of the resonance moves
// the ratio by about 4 % at 36.5 Hz and more at 37.5), and than the 0.35 % of a drive converted
// by the loaded structure's mode. One response, stable, at every frequency; both sweeps alike.
TEST(PredictCommand, AFillThatRidesAlongAtEveryLevelIsTheRigidFill)
{
  const std::string dir = scratch_dir("predict_rigid");
  write_map(dir + "/rigid.h5", fill64_mass(), {0.25, 1.0, 100.0}, {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0});
  const auto predicted = run_pdamp("predict " + case64 + modal + " --fill-map " + dir + "/rigid.h5 --json --quiet");
  ASSERT_EQ(predicted.exit_code, 0) << predicted.err;
  const auto rigid =
    run_pdamp("sweep " + case64 + modal +
              " --set particles/model=rigid --set sweep/refine_rounds=0 --json --quiet");
  ASSERT_EQ(rigid.exit_code, 0) << rigid.err;
  const auto up = json_array(predicted.out, "up_tip_amplitude"), down = json_array(predicted.out, "down_tip_amplitude");
  const auto want = json_array(rigid.out, "tip_amplitude_m");
  ASSERT_EQ(up.size(), 3u);
  ASSERT_EQ(want.size(), 3u);
  for (std::size_t k = 0; k < up.size(); ++k)
  {
    EXPECT_NEAR(up[k] / want[k], 1.0, 1e-3) << k;
    EXPECT_EQ(up[k], down[k]) << k;
    EXPECT_EQ(json_array(predicted.out, "responses_per_frequency")[k], 1.0) << k;
  }
}

// The predicted curves in the sweep file's layout (apps/output/predicted_sweep.h), for what
// reads sweeps: an increasing and a decreasing curve at every frequency (one stable response
// each), the JSON's amplitudes, the accelerometer amplitude equal to it (a sinusoid), half the
// band as the standard error, each curve's peak its largest point; and as `--uff`, one FRF per
// curve with H = amplitude / F exp(i phase). 1e-12: E20.12 keeps 13 digits (5e-13) and |H| is a
// division; 5e-6: E13.5 keeps 6 of the frequency.
TEST(PredictCommand, ItsCurvesAreASweepFileAndAUffFrf)
{
  const std::string dir = scratch_dir("predict_files");
  write_map(dir + "/rigid.h5", fill64_mass(), {0.25, 1.0, 100.0}, {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0});
  const auto r = run_pdamp("predict " + case64 + lumped + " --fill-map " + dir + "/rigid.h5 --json --quiet -o " + dir +
                           "/p.h5 --uff " + dir + "/p.uff");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto frequency = json_array(r.out, "frequency"), up = json_array(r.out, "up_tip_amplitude");
  const double force    = json_number(r.out, "tip_force");
  const std::size_t n   = frequency.size();
  ASSERT_EQ(n, 7u);

  dealii::HDF5::File  f(dir + "/p.h5", dealii::HDF5::File::FileAccessMode::open);
  dealii::HDF5::Group g = f.open_group("sweep");
  EXPECT_EQ(g.get_attribute<std::string>("method"), "predict");
  EXPECT_EQ(g.get_attribute<std::string>("model"), "lumped");
  const auto read = [&](const std::string& name) { return g.open_dataset(name).read<std::vector<double>>(); };
  const auto freq = read("frequency"), amp = read("tip_amplitude"), accel = read("tip_amplitude_accel"),
             se = read("tip_amplitude_stderr"), low = read("tip_amplitude_low"), high = read("tip_amplitude_high"),
             phase = read("tip_phase");
  const auto direction = g.open_dataset("direction").read<std::vector<int>>();
  EXPECT_EQ(g.open_dataset("tip_amplitude").get_attribute<std::string>("units"), "m");
  ASSERT_EQ(freq.size(), 2 * n);
  ASSERT_EQ(direction.size(), 2 * n);
  for (std::size_t k = 0; k < 2 * n; ++k)
  {
    EXPECT_EQ(direction[k], k < n ? 1 : -1) << k;
    EXPECT_EQ(freq[k], frequency[k % n]) << k;
    EXPECT_EQ(amp[k], up[k % n]) << k;
    EXPECT_EQ(accel[k], amp[k]) << k;
    EXPECT_DOUBLE_EQ(se[k], 0.5 * (high[k] - low[k])) << k;
    EXPECT_LE(low[k], amp[k]) << k;
    EXPECT_GE(high[k], amp[k]) << k;
  }
  const auto peak = g.open_group("peaks").open_dataset("tip_amplitude").read<std::vector<double>>();
  ASSERT_EQ(peak.size(), 2u);
  EXPECT_EQ(peak[0], *std::max_element(up.begin(), up.end()));

  const auto frf = of_number(read_uff(dir + "/p.uff"), 58);
  ASSERT_EQ(frf.size(), 2u);
  EXPECT_NE(frf[0].lines[0].find("predict"), std::string::npos) << frf[0].lines[0];
  EXPECT_NE(frf[0].lines[0].find("up sweep"), std::string::npos) << frf[0].lines[0];
  EXPECT_NE(frf[1].lines[0].find("down sweep"), std::string::npos) << frf[1].lines[0];
  ASSERT_EQ(frf[0].lines.size(), 5u + 6u + n) << "ID lines, records 6-11, one line per frequency";
  for (std::size_t k = 0; k < n; ++k)
  {
    const auto v = fields(frf[0].lines[11 + k], {13, 20, 20});
    EXPECT_NEAR(number(v[0]), frequency[k], 5e-6 * frequency[k]);
    const std::complex<double> h(number(v[1]), number(v[2]));
    EXPECT_NEAR(std::abs(h), up[k] / force, 1e-12 * up[k] / force) << k;
    EXPECT_NEAR(std::arg(h), phase[k], 1e-11) << k;
  }
}

// Maps the prediction cannot use, refused with exit 2 and one line naming the map: one whose
// levels end below what the drive reaches at resonance, one of another fill's mass, one that
// does not exist.
TEST(PredictCommand, MapsItCannotUseAreRefused)
{
  const std::string dir  = scratch_dir("predict_refused");
  const double      mass = fill64_mass();
  write_map(dir + "/low.h5", mass, {0.25, 0.5}, {1.0, 1.0}, {0.0, 0.0});
  write_map(dir + "/other.h5", 2.0 * mass, {0.25, 100.0}, {1.0, 1.0}, {0.0, 0.0});
  for (const auto& [map, says] : std::vector<std::pair<std::string, std::string>>{
         {dir + "/low.h5", "leaves the fill map"}, {dir + "/other.h5", "the case's is"}, {dir + "/none.h5", "cannot read"}})
  {
    const auto r = run_pdamp("predict " + case64 + lumped + " --fill-map " + map + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << map << ": " << r.err;
    EXPECT_NE(r.err.find("--fill-map"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}
