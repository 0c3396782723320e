// `pdamp characterize` as a user runs it: a fill that rides along is its own mass, a bouncing
// fill's power identity, the results file, 2 MPI ranks against one, and grids refused before
// any work.
#include "tests/apps/run_pdamp.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace pdamp::testing;

namespace
{
  const std::string case64 = std::string(PDAMP_SOURCE_DIR) + "/apps/cases/olson2003/fill64.prm";
  /// A JSON array that may hold null (NaN in the program: a lift-off that never happened).
  std::vector<double> json_array_with_nulls(const std::string& json, const std::string& key)
  {
    std::vector<double> values;
    std::stringstream   in(json_array_text(json, key));
    for (std::string item; std::getline(in, item, ',');)
      values.push_back(item.find("null") != std::string::npos ? std::nan("") : std::stod(item));
    return values;
  }

  /// The apparent masses of a map's JSON, cell by cell, with their standard errors.
  struct ApparentMasses
  {
    explicit ApparentMasses(const std::string& json)
      : re(json_array(json, "apparent_mass_re"))
      , im(json_array(json, "apparent_mass_im"))
      , re_stderr(json_array(json, "apparent_mass_re_stderr"))
      , im_stderr(json_array(json, "apparent_mass_im_stderr"))
    {
    }
    std::vector<double> re, im, re_stderr, im_stderr;
  };

  /**
   * @brief The impact damper in 1-D, written for the test: a ball between floor and lid of a
   * cavity moving as z = A sin(w t), free flight under gravity between instantaneous impacts
   * that reverse the relative velocity times e. Each impact is found by a scan of T / 4000 and
   * bisection to 1e-15 s, the walls' force on the ball is the sum of the impulses, and the
   * apparent mass over the last `measured` of `total` cycles is F1 / (m a1), a1 = i A w^2, as
   * the program defines it. It starts from rest on the floor where the floor first falls away
   * faster than g, w t = asin(1 / Gamma) (Gamma > 1); an orbit that would stick to the floor
   * again (a chatter) throws, the orbits tested here never do.
   */
  struct ImpactDamperOrbit
  {
    std::complex<double> apparent_mass;
    double               floor_impacts_per_cycle = 0.0, lid_impacts_per_cycle = 0.0;
  };
  ImpactDamperOrbit impact_damper(const double gamma, const double frequency_hz, const double e, const double free_height,
                                  const int total, const int measured)
  {
    const double g = 9.81, w = 2.0 * std::acos(-1.0) * frequency_hz, T = 1.0 / frequency_hz, A = gamma * g / (w * w);
    const auto   z = [&](double t) { return A * std::sin(w * t); };
    const auto   v = [&](double t) { return A * w * std::cos(w * t); };
    const double t_measure = (total - measured) * T, t_end = total * T, scan = T / 4000.0;
    double               t = std::asin(1.0 / gamma) / w, y = 0.0, u = 0.0; // y, u: over the floor
    std::complex<double> impulses;
    ImpactDamperOrbit    orbit;
    while (t < t_end)
    {
      const double x0 = z(t) + y, v0 = v(t) + u, t0 = t;
      const auto   height = [&](double s) { return x0 + v0 * (s - t0) - 0.5 * g * (s - t0) * (s - t0) - z(s); };
      double       lo = t0, hi = t0 + scan;
      while (hi < t_end + T && height(hi) >= 0.0 && height(hi) <= free_height)
        lo = hi, hi += scan;
      const bool lid = height(hi) > free_height;
      while (hi - lo > 1e-15)
      {
        const double mid = 0.5 * (lo + hi), h = height(mid);
        (lid ? h > free_height : h < 0.0) ? hi = mid : lo = mid;
      }
      t                       = hi;
      const double u_arriving = v0 - g * (t - t0) - v(t);
      u                       = -e * u_arriving;
      y                       = lid ? free_height : 0.0;
      if (!lid && std::abs(u) < 1e-9)
        throw std::runtime_error("impact_damper: the ball sticks to the floor");
      if (t >= t_measure && t < t_end)
      {
        impulses += (u - u_arriving) * std::polar(1.0, -w * t); // per unit mass
        (lid ? orbit.lid_impacts_per_cycle : orbit.floor_impacts_per_cycle) += 1.0;
      }
    }
    orbit.floor_impacts_per_cycle /= measured;
    orbit.lid_impacts_per_cycle /= measured;
    orbit.apparent_mass = 2.0 / (measured * T) * impulses / std::complex<double>(0.0, A * w * w);
    return orbit;
  }

  /// One 1.59 mm sphere, frictionless, rebounding at e = 0.8 exactly: the bouncing ball in 1-D.
  const std::string one_bouncing_ball = "characterize --set particles/count=1 --set particles/diameter=1.59e-3 "
                                        "--set material/contact_law=hertz-mindlin --set material/friction=0 "
                                        "--set material/damping=restitution --set material/restitution=0.8 ";

  // Short cells: 2 cycles of ring-in and 8 measured (one per batch); the fill settles for at
  // least 20 ms, and on until it is at rest.
  const std::string short_cells = " --set time/settle=0.02 --set characterize/ring_in=2 --set characterize/ring_in_time=0 "
                                  "--set characterize/cycles=8 --set characterize/frequencies=38 --json --quiet";
} // namespace

// One 6.35 mm sphere at Gamma = 0.3 never lifts off: the walls' dynamic force is its mass times
// the cavity's acceleration, M* / m = 1 and no loss. It comes to rest from its random start in
// 0.66 s, which the settling finds by itself (at rest by time/settle_kinetic); the sine's start
// rings its contact for a few cycles (tests/dem/shake_cycles_test.cc), so 6 cycles of ring-in.
// 1e-3: what is left of that ringing, far above the batch errors.
TEST(CharacterizeCommand, AFillThatRidesAlongIsItsOwnMass)
{
  const auto r = run_pdamp("characterize --set particles/count=1 --set particles/diameter=6.35e-3 "
                           "--set characterize/gamma=0.3 --set characterize/thrown=false" +
                           short_cells + " --set characterize/ring_in=6");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(json_array(r.out, "settle_kinetic_ratio")[0], 1.0) << "settled until at rest";
  EXPECT_GT(json_array(r.out, "settle_time")[0], 0.2);
  ASSERT_EQ(json_array(r.out, "apparent_mass_re").size(), 1u);
  EXPECT_NEAR(json_array(r.out, "apparent_mass_re")[0], 1.0, 1e-3);
  EXPECT_NEAR(json_array(r.out, "apparent_mass_im")[0], 0.0, 1e-3);
  EXPECT_NEAR(json_array(r.out, "apparent_mass_magnitude")[0], 1.0, 1e-3);
  EXPECT_LT(std::abs(json_array(r.out, "loss_factor")[0]), 1e-3);
}

// With time/dt = auto a map takes one step, the finest its cells need (the fastest impact grows
// with Gamma): the Gamma 3 cell's own, for the Gamma 0.5 cell too, so that the fill settles once
// and every cell shakes a copy of it (the same settling in each).
TEST(CharacterizeCommand, AMapTakesTheFinestStepItsCellsNeedAndSettlesOnce)
{
  const std::string args = "characterize --set particles/count=1 --set particles/diameter=6.35e-3 "
                           "--set characterize/thrown=false --set time/dt=auto" +
                           short_cells;
  const auto both = run_pdamp(args + " --set characterize/gamma=0.5,3");
  const auto low  = run_pdamp(args + " --set characterize/gamma=0.5");
  const auto high = run_pdamp(args + " --set characterize/gamma=3");
  ASSERT_EQ(both.exit_code, 0) << both.err;
  ASSERT_EQ(low.exit_code, 0) << low.err;
  ASSERT_EQ(high.exit_code, 0) << high.err;
  const auto dt = json_array(both.out, "dt");
  ASSERT_EQ(dt.size(), 2u);
  EXPECT_EQ(dt[0], dt[1]);
  EXPECT_EQ(dt[1], json_array(high.out, "dt")[0]);
  EXPECT_GT(json_array(low.out, "dt")[0], dt[0]) << "Gamma 0.5 alone takes a coarser step";
  const auto settle = json_array(both.out, "settle_time");
  EXPECT_EQ(settle[0], settle[1]);
}

// A cell stops measuring once its M*/m is known to characterize/target_error (checked at 8, 16,
// ... cycles): the resting sphere's errors are 1e-5 after 8 cycles, so it measures 8 of the 32
// it may; without a target it measures all 32.
TEST(CharacterizeCommand, ACellStopsOnceItsApparentMassIsKnownToTheTarget)
{
  const std::string cell = "characterize --set particles/count=1 --set particles/diameter=6.35e-3 "
                           "--set characterize/gamma=0.3 --set characterize/thrown=false" +
                           short_cells + " --set characterize/ring_in=6 --set characterize/cycles=32";
  const auto stopped = run_pdamp(cell + " --set characterize/target_error=0.02");
  ASSERT_EQ(stopped.exit_code, 0) << stopped.err;
  EXPECT_EQ(json_array(stopped.out, "cycles")[0], 8.0);
  const auto whole = run_pdamp(cell + " --set characterize/target_error=0");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_EQ(json_array(whole.out, "cycles")[0], 32.0);
  EXPECT_NEAR(json_array(stopped.out, "apparent_mass_re")[0], json_array(whole.out, "apparent_mass_re")[0], 1e-4);
}

// The 64 fill at rest at 240 Hz, Gamma = 0.5: its own mass. 10 cycles are 42 ms there, so a
// bed settled for a fixed 50 ms was still settling when it was measured and read 0.93; settled
// until at rest (0.33 s) it reads 1.0012 +- 0.0003 - 0.0007i. 0.005: the bed's own compliance,
// its resonance a few kHz above 240 Hz (M* = m / (1 - (w / w_n)^2): 1.2e-3 at 7 kHz), and the
// ring of the sine's start, with room for the 8 batches' scatter.
TEST(CharacterizeCommand, ABedSettledUntilAtRestIsItsOwnMassAtTheHigherFrequency)
{
  const auto r = run_pdamp("characterize " + case64 + " --set characterize/gamma=0.5 --set characterize/thrown=false" +
                           short_cells + " --set characterize/frequencies=240 --set characterize/ring_in=10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(json_array(r.out, "apparent_mass_re")[0], 1.0, 5e-3);
  EXPECT_NEAR(json_array(r.out, "apparent_mass_im")[0], 0.0, 5e-3);
  EXPECT_LT(json_array(r.out, "settle_kinetic_ratio")[0], 1.0);
}

// The 64 fill bouncing at Gamma = 2 and 4, from the settled and the thrown start: what the walls
// put in by the first harmonic equals what the fill dissipates over the measured cycles, within
// 3 combined standard errors, in every cell (the cell reports the gap in those units); the fill
// lifts off (|M*| / m below 0.95) and dissipates.
TEST(CharacterizeCommand, ThePowerIdentityHoldsInEveryBouncingCell)
{
  const std::string dir = scratch_dir("characterize_identity");
  const auto        r   = run_pdamp("characterize " + case64 + " --set characterize/gamma=2,4" + short_cells + " -o " +
                           dir + "/map.h5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto P = json_array(r.out, "power"), Ps = json_array(r.out, "power_stderr");
  const auto H = json_array(r.out, "first_harmonic_power"), Hs = json_array(r.out, "first_harmonic_power_stderr");
  const auto M = json_array(r.out, "apparent_mass_magnitude");
  ASSERT_EQ(P.size(), 4u) << "2 levels x settled and thrown";
  for (std::size_t c = 0; c < P.size(); ++c)
  {
    EXPECT_GT(P[c], 0.0);
    EXPECT_LT(M[c], 0.95) << c;
    EXPECT_NEAR(H[c], P[c], 3.0 * std::hypot(Ps[c], Hs[c])) << c;
    EXPECT_NEAR(json_array(r.out, "power_identity_gap")[c], (P[c] - H[c]) / std::hypot(Ps[c], Hs[c]), 1e-6) << c;
    // The ledger's balance over the same cycles: what is dissipated is what the walls put in
    // plus what the fill's own energy gave up, to the integrator's residual (1e-3 of it).
    EXPECT_NEAR(P[c], H[c] + json_array(r.out, "released_power")[c], 1e-3 * P[c]) << c;
  }
  // The results file: every field on the grid, with units.
  dealii::HDF5::File file(dir + "/map.h5", dealii::HDF5::File::FileAccessMode::open);
  auto               g = file.open_group("characterize");
  EXPECT_EQ(g.open_dataset("gamma").read<std::vector<double>>(), (std::vector<double>{2.0, 2.0, 4.0, 4.0}));
  EXPECT_EQ(g.open_dataset("power").get_attribute<std::string>("units"), "W");
  EXPECT_EQ(g.open_dataset("apparent_mass_re_stderr").get_attribute<std::string>("units"), "1");
  EXPECT_EQ(g.open_dataset("loss_factor").read<std::vector<double>>().size(), 4u);
}

// Each cell is computed whole by one rank from the same seeded fill: the same numbers.
TEST(CharacterizeCommand, TwoRanksEqualSerial)
{
  const std::string args = "characterize --set particles/count=1 --set particles/diameter=6.35e-3 "
                           "--set characterize/gamma=0.5,1.5,3" +
                           short_cells;
  const auto serial = run_pdamp(args);
  const auto mpi    = run_pdamp_mpi(2, args);
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  for (const char* key : {"gamma", "apparent_mass_re", "apparent_mass_im", "power", "loss_factor_stderr"})
    EXPECT_EQ(json_array_text(mpi.out, key), json_array_text(serial.out, key)) << key;
  EXPECT_EQ(json_array(serial.out, "gamma").size(), 6u);
}

// Bad grids, each refused with exit 2 and the entry named, before any work (no results file).
TEST(CharacterizeCommand, BadGridsAreRefusedBeforeWork)
{
  const std::string dir = scratch_dir("characterize_bad");
  struct Bad
  {
    std::string set, named;
  };
  const std::vector<Bad> bad = {
    {"--set characterize/gamma=0", "characterize/gamma"},
    {"--set characterize/gamma=-1,2", "characterize/gamma"},
    {"--set characterize/gamma=", "characterize/gamma"},
    {"--set characterize/frequencies=0", "characterize/frequencies"},
    {"--set characterize/cycles=4", "characterize/cycles"},
    {"--set characterize/target_error=-0.1", "characterize/target_error"},
    {"--set characterize/ring_in=0", "characterize/ring_in"},
    {"--set particles/count=0", "particles/count"},
    // The 512 fill's 0.79 mm spheres at 20 g and 10 Hz (A = 5 cm, 3 m/s walls): the fastest
    // contact in fewer than 3 steps of 0.5 us.
    {"--set particles/count=512 --set particles/diameter=0.79e-3 --set characterize/gamma=1,20 "
     "--set characterize/frequencies=10",
     "time/dt"},
  };
  for (const Bad& b : bad)
  {
    const std::string out = dir + "/never.h5";
    const auto        r   = run_pdamp("characterize " + case64 + " " + b.set + " --quiet -o " + out);
    EXPECT_EQ(r.exit_code, 2) << b.set << ": " << r.err;
    EXPECT_NE(r.err.find(b.named), std::string::npos) << b.set << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(std::ifstream(out).good()) << b.set;
  }
}

// SIGTERM part-way: exit 143 with the finished cells in the results file and in a checkpoint
// (written on the signal, without --checkpoint-every); --restart runs the other cells, and the
// map equals an uninterrupted one's to the last digit (every cell is computed whole from its
// own seeded fill, so a cell stopped by the signal is run again from its start).
TEST(CharacterizeCommand, AStoppedMapRestartsToTheUninterruptedOne)
{
  const std::string dir  = scratch_dir("characterize_stopped");
  const std::string args = "characterize " + case64 + " --set characterize/gamma=2:4.5:0.5" + short_cells;
  const auto        full = run_pdamp(args);
  ASSERT_EQ(full.exit_code, 0) << full.err;

  const auto stopped = run_shell("cd '" + dir + "' && rm -f m.h5 m.h5.checkpoint && (" + PDAMP_BINARY + " " + args +
                                 " -o m.h5 > /dev/null 2> err & pid=$!; for i in $(seq 1200); do [ -f m.h5 ] && break; "
                                 "sleep 0.05; done; kill -TERM $pid; wait $pid; echo $? > rc)");
  ASSERT_EQ(stopped.exit_code, 0) << stopped.err;
  const std::string rc = read_file(dir + "/rc"), err = read_file(dir + "/err");
  if (rc == "0\n")
    GTEST_SKIP() << "the map finished before the signal: nothing to restart";
  EXPECT_EQ(rc, "143\n") << err;
  EXPECT_NE(err.find("m.h5.checkpoint"), std::string::npos) << err;
  dealii::HDF5::File kept(dir + "/m.h5", dealii::HDF5::File::FileAccessMode::open);
  const auto         n_kept = kept.open_group("characterize").open_dataset("gamma").read<std::vector<double>>().size();
  EXPECT_GE(n_kept, 1u);
  EXPECT_LT(n_kept, 10u) << "the map was not stopped";

  const auto resumed = run_pdamp(args + " --restart '" + dir + "/m.h5.checkpoint' -o '" + dir + "/m.h5'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_GE(json_number(resumed.out, "resumed_jobs"), 1.0);
  for (const char* key : {"gamma", "thrown", "apparent_mass_re", "apparent_mass_im", "power", "power_stderr"})
    EXPECT_EQ(json_array_text(resumed.out, key), json_array_text(full.out, key)) << key;
}

// One 1.59 mm sphere, frictionless, restitution exactly 0.8 (hertz-mindlin, material/damping =
// restitution): in 1-D, and with contacts 1e-3 of a cycle long, the bouncing ball on a table of
// instantaneous impacts, whose period-1 orbit (one floor impact per cycle, apex 0.85 mm below a
// lid 5 mm up) has a closed form. Flight T, so the take-off speed is gT/2, the impulse m g T;
// the impact phase phi of z = A sin(w t) satisfies cos(phi) = pi (1 - e) / (Gamma (1 + e)), so
// F1 = 2 m g exp(-i phi) and M*/m = -(2 / Gamma) (sin(phi) + i cos(phi)). The orbit exists above
// Gamma = pi (1 - e)/(1 + e) = 0.35; the settled sphere rests there (it needs Gamma > 1 to lift
// off), the thrown one lands on the orbit at Gamma = 0.65 and 0.7 (and 0.55; at 0.6 it falls to
// rest, at 0.75-0.8 it does not settle on it within the cells' 72 cycles). Within 3 standard errors plus
// 2e-3 of |M*| (the contacts' finite duration).
TEST(CharacterizeCommand, AThrownSphereOnItsPeriodOneOrbitIsTheBouncingBallsClosedForm)
{
  const auto r = run_pdamp(one_bouncing_ball + "--set characterize/gamma=0.65,0.7 --set time/settle=0.3 --set characterize/ring_in=40 "
                           "--set characterize/cycles=32 --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto           gamma = json_array(r.out, "gamma"), thrown = json_array(r.out, "thrown");
  const ApparentMasses m(r.out);
  const auto &re = m.re, &im = m.im, &sre = m.re_stderr, &sim = m.im_stderr;
  ASSERT_EQ(gamma.size(), 4u);
  const double e = 0.8, pi = std::acos(-1.0);
  for (std::size_t c = 0; c < gamma.size(); ++c)
  {
    if (thrown[c] < 0.5)
    {
      EXPECT_NEAR(re[c], 1.0, 1e-3) << "the settled sphere rests at Gamma = " << gamma[c];
      continue;
    }
    const double cos_phi = pi * (1.0 - e) / (gamma[c] * (1.0 + e));
    const double want_re = -2.0 / gamma[c] * std::sqrt(1.0 - cos_phi * cos_phi), want_im = -2.0 / gamma[c] * cos_phi;
    const double slack   = 2e-3 * std::hypot(want_re, want_im);
    EXPECT_NEAR(re[c], want_re, 3.0 * sre[c] + slack) << "Gamma = " << gamma[c];
    EXPECT_NEAR(im[c], want_im, 3.0 * sim[c] + slack) << "Gamma = " << gamma[c];
    // The regime: it leaves the floor at the impact phase (the contact lasts 2e-3 rad of the
    // cycle, hence 0.01), touches it 1e-3 of the cycle at most, and never reaches the lid.
    EXPECT_NEAR(json_array_with_nulls(r.out, "lift_off_phase")[c], std::acos(cos_phi), 0.01) << "Gamma = " << gamma[c];
    EXPECT_LT(json_array(r.out, "floor_contact_fraction")[c], 1e-3);
    EXPECT_EQ(json_array(r.out, "lid_impacts_per_cycle")[c], 0.0);
  }
}

// One 1.59 mm sphere between floor and lid (7.86 mm of free height in the paper's cavity),
// frictionless, rebounding at e = 0.8 exactly: at Gamma = 5, 8 and 12 and 38 Hz it settles on
// the orbit with one floor and one lid impact per cycle, from either start, in the test's own
// impact-damper integrator (impact_damper, above: periodic, the same to 1e-4 over 300 and
// 400 cycles) as in the program. At Gamma = 3 neither settles on a periodic orbit. Within 3
// standard errors plus 3e-3 of |M*|: the contacts last 2-4e-4 of a cycle, the integrator's
// impacts none.
TEST(CharacterizeCommand, ASphereBetweenFloorAndLidIsTheImpactDampersOrbit)
{
  const auto r = run_pdamp(one_bouncing_ball + "--set characterize/gamma=5,8,12 --set characterize/ring_in=40 "
                           "--set characterize/cycles=32 --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto           gamma = json_array(r.out, "gamma"), lid = json_array(r.out, "lid_impacts_per_cycle");
  const ApparentMasses m(r.out);
  ASSERT_EQ(gamma.size(), 6u);
  for (std::size_t c = 0; c < gamma.size(); ++c)
  {
    const ImpactDamperOrbit want = impact_damper(gamma[c], 38.0, 0.8, 9.45e-3 - 1.59e-3, 300, 100);
    ASSERT_EQ(want.floor_impacts_per_cycle, 1.0) << "Gamma = " << gamma[c];
    ASSERT_EQ(want.lid_impacts_per_cycle, 1.0) << "Gamma = " << gamma[c];
    const double slack = 3e-3 * std::abs(want.apparent_mass);
    EXPECT_NEAR(m.re[c], want.apparent_mass.real(), 3.0 * m.re_stderr[c] + slack) << "Gamma = " << gamma[c];
    EXPECT_NEAR(m.im[c], want.apparent_mass.imag(), 3.0 * m.im_stderr[c] + slack) << "Gamma = " << gamma[c];
    EXPECT_EQ(lid[c], 1.0) << "Gamma = " << gamma[c];
  }
}

// A fill that never reaches the lid is only ever pushed up by the floor (side-wall friction
// aside): the walls' force F >= 0 carries its weight on average, so |F1| <= (2/T) int F dt =
// 2 m g and |M*| / m <= 2 / Gamma, with equality for one impact per cycle (the bouncing ball's
// period-1 orbit). The 64 fill at 240 Hz, where A is 16x smaller than at 38 Hz and the lid is
// out of reach: within 3 standard errors of the bound or below it, and near it (above 0.6 of it:
// a bouncing bed lands in a short part of the cycle).
TEST(CharacterizeCommand, AFillBelowTheLidHasAtMostTwoOverGammaOfItsMass)
{
  const auto r = run_pdamp("characterize " + case64 +
                           " --set time/settle=0.02 --set characterize/ring_in=4 --set characterize/ring_in_time=0 "
                           "--set characterize/cycles=16 --set characterize/frequencies=240 --set characterize/gamma=4,8,16 "
                           "--json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto           gamma = json_array(r.out, "gamma"), lid = json_array(r.out, "lid_impacts_per_cycle");
  const ApparentMasses m(r.out);
  const auto &re = m.re, &im = m.im, &sre = m.re_stderr, &sim = m.im_stderr;
  ASSERT_EQ(gamma.size(), 6u);
  for (std::size_t c = 0; c < gamma.size(); ++c)
  {
    ASSERT_EQ(lid[c], 0.0) << "Gamma = " << gamma[c] << " reached the lid";
    const double magnitude = std::hypot(re[c], im[c]), bound = 2.0 / gamma[c];
    EXPECT_LE(magnitude, bound + 3.0 * std::hypot(sre[c], sim[c])) << "Gamma = " << gamma[c];
    EXPECT_GT(magnitude, 0.6 * bound) << "Gamma = " << gamma[c];
  }
}
