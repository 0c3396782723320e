// Checkpoint and restart below the program (core/state_archive.h): a DEM stepper, a structure and
// a frequency point saved part-way and restored into objects built afresh from the same inputs
// step on exactly as the originals, bit for bit; a checkpoint of another case, a truncated one
// and one with bytes left over are refused. (The program's own restart tests are in
// tests/apps/restart_test.cc; these also run in CI's sanitizer build.)
#include "coupling/frequency_point.h"
#include "dem/contact_law_registry.h"
#include "dem/initial_fill.h"
#include "dem/shake.h"
#include "fem/drive_calibration.h"
#include "fem/structure_factory.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

using namespace pdamp;

namespace
{
  /// Bitwise equality of two arrays of vectors (NaN-safe, -0 distinct from 0).
  bool same_bits(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b)
  {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Eigen::Vector3d)) == 0;
  }

  dem::Particles fill64(const dem::StepperSetup& setup, const unsigned int seed)
  {
    dem::ParticlesParameters pp;
    pp.count    = 64;
    pp.diameter = 1.59e-3;
    pp.seed     = seed;
    return dem::random_fill(pp, setup.material, setup.inside_size);
  }

  fem::StructureInputs lumped()
  {
    fem::StructureInputs c;
    c.structure.model = pdamp::fem::StructureModel::lumped;
    return c;
  }
} // namespace

// A 64 fill shaken at ~5 g (falling from its random placement, then contacts opening and
// closing, rebuilds) for 0.05 s, saved with contacts closed, and stepped 0.05 s more: a stepper built from the same fill and restored from the bytes gives the
// same positions, velocities, spins, forces and ledger to the bit.
TEST(Checkpoint, ARestoredDemStepperStepsOnBitForBit)
{
  for (const std::string law : {"olson", "hertz-mindlin"})
  {
    dem::StepperSetup setup;
    setup.material.contact_law = law;
    const dem::Particles start = fill64(setup, 3);
    auto                 a     = dem::make_stepper(start, setup);
    dem::ShakeParameters shake;
    shake.amplitude = 7.8e-4;
    shake.frequency = 40.0;
    const auto motion = [&](const std::uint64_t k) { return dem::shake_motion(shake, 0.5e-6 * static_cast<double>(k)); };
    std::uint64_t k = 0;
    // Saved at the first step after 0.05 s with a contact closed (the gas has free flights).
    for (; k < 100000 || (k < 400000 && a->n_touching_pairs() + a->n_touching_walls() == 0); ++k)
      a->step(motion(k + 1));
    ASSERT_GT(a->n_touching_pairs() + a->n_touching_walls(), 0u) << law << ": contact histories to carry over";
    StateArchive saved = StateArchive::for_saving();
    a->checkpoint(saved);

    auto         b    = dem::make_stepper(start, setup); // as a restarted program builds it
    StateArchive load = StateArchive::for_loading(saved.bytes());
    b->checkpoint(load);
    load.expect_end();
    const std::uint64_t rebuilds = a->n_rebuilds();
    for (std::uint64_t j = k; j < k + 100000; ++j)
    {
      a->step(motion(j + 1));
      b->step(motion(j + 1));
    }
    EXPECT_GT(a->n_rebuilds(), rebuilds) << law << ": the lists were rebuilt after the checkpoint";
    EXPECT_TRUE(same_bits(a->particles().position_world, b->particles().position_world)) << law;
    EXPECT_TRUE(same_bits(a->particles().velocity_world, b->particles().velocity_world)) << law;
    EXPECT_TRUE(same_bits(a->particles().omega_world, b->particles().omega_world)) << law;
    EXPECT_TRUE(same_bits(a->particles().force_world, b->particles().force_world)) << law;
    const dem::EnergyLedger la = a->ledger(), lb = b->ledger();
    EXPECT_EQ(std::memcmp(&la, &lb, sizeof la), 0) << law << ": ledger";
    EXPECT_EQ(a->n_rebuilds(), b->n_rebuilds()) << law;
    EXPECT_EQ(a->n_touching_pairs() + a->n_touching_walls(), b->n_touching_pairs() + b->n_touching_walls()) << law;
  }
}

// A coupled point (lumped beam + bouncing 64 fill at 400mV) saved at its third cycle end and
// restored into a structure and fill built afresh: the point's result is the uninterrupted
// point's, every number of it (wall time aside).
TEST(Checkpoint, ARestoredFrequencyPointEndsWithTheSameResult)
{
  const fem::StructureInputs c = lumped();
  const double force = fem::level_tip_force("400mV", 0.0, fem::calibrated_tip_force(c.beam, c.cavity));
  coupling::PointSetup setup;
  setup.drive           = fem::HarmonicDrive{force, 37.5};
  setup.steady.min_time = 0.2;
  setup.steady.max_time = 0.2;

  // Structure and fill as a program builds them (the fill placed at the structure's rest pose).
  const auto build = [&](std::unique_ptr<fem::Structure>& s, std::unique_ptr<dem::DemStepper>& dem) {
    s = fem::make_structure(c);
    dem::StepperSetup ds;
    ds.motion           = s->attachment_motion();
    dem::Particles fill = fill64(ds, 5);
    for (auto& x : fill.position_world)
      x = ds.motion.rotation_world * x + ds.motion.position_world;
    dem = dem::make_stepper(std::move(fill), ds);
  };
  std::unique_ptr<fem::Structure>  s1, s2;
  std::unique_ptr<dem::DemStepper> d1, d2;
  build(s1, d1);
  build(s2, d2);

  std::string bytes;
  int         cycle_ends = 0;
  setup.at_cycle_end     = [&](const std::function<void(StateArchive&)>& save_point) {
    if (++cycle_ends != 3)
      return;
    StateArchive a = StateArchive::for_saving();
    s1->checkpoint(a);
    d1->checkpoint(a);
    save_point(a);
    bytes = a.bytes();
  };
  coupling::PointRun whole(*s1, d1.get(), setup);
  whole.run();
  const coupling::PointResult expected = whole.result();
  ASSERT_FALSE(bytes.empty());

  setup.at_cycle_end = {};
  coupling::PointRun restarted(*s2, d2.get(), setup); // built as a first run builds it, then overwritten
  StateArchive       a = StateArchive::for_loading(bytes);
  s2->checkpoint(a);
  d2->checkpoint(a);
  restarted.checkpoint(a);
  a.expect_end();
  restarted.run();
  coupling::PointResult got = restarted.result();
  got.wall_time_s           = expected.wall_time_s;
  EXPECT_EQ(std::memcmp(&got.tip_amplitude_m, &expected.tip_amplitude_m, sizeof(double)), 0);
  EXPECT_EQ(got.tip_phase_rad, expected.tip_phase_rad);
  EXPECT_EQ(got.tip_amplitude_stderr_m, expected.tip_amplitude_stderr_m);
  EXPECT_EQ(got.steps, expected.steps);
  EXPECT_EQ(got.simulated_time_s, expected.simulated_time_s);
  EXPECT_EQ(got.total.drive_work, expected.total.drive_work);
  EXPECT_EQ(got.total.dissipated(), expected.total.dissipated());
  EXPECT_EQ(got.total.residual(), expected.total.residual());
  EXPECT_EQ(got.per_cycle.dissipated(), expected.per_cycle.dissipated());
  EXPECT_EQ(s1->tip_displacement(), s2->tip_displacement());
}

// Bytes of another case (another fill size), a truncated checkpoint and one with bytes left
// over are refused with std::invalid_argument naming --restart, before anything is stepped.
TEST(Checkpoint, ACheckpointOfAnotherCaseOrDamagedIsRefused)
{
  dem::StepperSetup setup;
  auto              a     = dem::make_stepper(fill64(setup, 1), setup);
  StateArchive      saved = StateArchive::for_saving();
  a->checkpoint(saved);

  dem::ParticlesParameters pp;
  pp.count    = 63;
  pp.diameter = 1.59e-3;
  auto other  = dem::make_stepper(dem::random_fill(pp, setup.material, setup.inside_size), setup);
  StateArchive wrong = StateArchive::for_loading(saved.bytes());
  try
  {
    other->checkpoint(wrong);
    FAIL() << "a checkpoint of 64 spheres restored into 63";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("--restart: the checkpoint's number of spheres differs"), std::string::npos)
      << e.what();
  }

  auto         b   = dem::make_stepper(fill64(setup, 1), setup);
  StateArchive cut = StateArchive::for_loading(saved.bytes().substr(0, saved.bytes().size() / 2));
  EXPECT_THROW(b->checkpoint(cut), std::invalid_argument);
  StateArchive longer = StateArchive::for_loading(saved.bytes() + "x");
  b->checkpoint(longer);
  EXPECT_THROW(longer.expect_end(), std::invalid_argument);
}
