// The one field list of a point's result (coupling/point_fields.h): every member travels between
// ranks, and every reported name is unique and carries a unit and a help line.
#include "coupling/point_fields.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace pdamp::coupling;

namespace
{
  /// A point whose every member differs from its default and from every other member, so a
  /// member left out of the list, or two rows swapped, shows.
  PointResult distinct_point()
  {
    PointResult r;
    r.frequency_hz               = 37.55;
    r.tip_amplitude_m            = 1.9e-4;
    r.tip_amplitude_stderr_m     = 3.1e-7;
    r.tip_amplitude_cycle_mean_m = 1.8e-4;
    r.n_batches                  = 12;
    r.batch_cycles               = 7;
    r.tip_phase_rad              = -1.23;
    r.tip_amplitude_accel_m      = 2.2e-4;
    r.converged                  = true;
    r.simulated_time_s           = 6.5;
    r.averaged_time_s            = 4.25;
    r.steps                      = 13000001;
    r.wall_time_s                = 81.5;
    r.substeps                   = 3;
    r.fast_closings              = 42;
    r.start                      = PointStart::thrown;
    r.regime                     = PointRegime::bouncing;
    r.settle_time_s              = 0.37;
    r.settle_kinetic_energy_j    = 7e-17;
    const auto energies = [](const double base) {
      CoupledEnergies e;
      e.drive_work             = base + 1;
      e.structure_stored       = base + 2;
      e.particles_stored       = base + 3;
      e.structural_damping     = base + 4;
      e.dissipated_normal      = base + 5;
      e.dissipated_friction_pp = base + 6;
      e.dissipated_friction_pw = base + 7;
      e.coupling_mismatch      = base + 8;
      return e;
    };
    r.per_cycle = energies(10.0);
    r.total     = energies(20.0);
    return r;
  }

  void expect_equal(const CoupledEnergies& a, const CoupledEnergies& b)
  {
    EXPECT_EQ(a.drive_work, b.drive_work);
    EXPECT_EQ(a.structure_stored, b.structure_stored);
    EXPECT_EQ(a.particles_stored, b.particles_stored);
    EXPECT_EQ(a.structural_damping, b.structural_damping);
    EXPECT_EQ(a.dissipated_normal, b.dissipated_normal);
    EXPECT_EQ(a.dissipated_friction_pp, b.dissipated_friction_pp);
    EXPECT_EQ(a.dissipated_friction_pw, b.dissipated_friction_pw);
    EXPECT_EQ(a.coupling_mismatch, b.coupling_mismatch);
  }
} // namespace

TEST(PointFields, EveryMemberSurvivesPackingExactly)
{
  const PointResult r = distinct_point();
  const PointResult u = unpack_point(pack_point(r));
  EXPECT_EQ(u.frequency_hz, r.frequency_hz);
  EXPECT_EQ(u.tip_amplitude_m, r.tip_amplitude_m);
  EXPECT_EQ(u.tip_amplitude_stderr_m, r.tip_amplitude_stderr_m);
  EXPECT_EQ(u.tip_amplitude_cycle_mean_m, r.tip_amplitude_cycle_mean_m);
  EXPECT_EQ(u.n_batches, r.n_batches);
  EXPECT_EQ(u.batch_cycles, r.batch_cycles);
  EXPECT_EQ(u.tip_phase_rad, r.tip_phase_rad);
  EXPECT_EQ(u.tip_amplitude_accel_m, r.tip_amplitude_accel_m);
  EXPECT_EQ(u.converged, r.converged);
  EXPECT_EQ(u.simulated_time_s, r.simulated_time_s);
  EXPECT_EQ(u.averaged_time_s, r.averaged_time_s);
  EXPECT_EQ(u.steps, r.steps);
  EXPECT_EQ(u.wall_time_s, r.wall_time_s);
  EXPECT_EQ(u.substeps, r.substeps);
  EXPECT_EQ(u.fast_closings, r.fast_closings);
  EXPECT_EQ(u.start, r.start);
  EXPECT_EQ(u.regime, r.regime);
  EXPECT_EQ(u.settle_time_s, r.settle_time_s);
  EXPECT_EQ(u.settle_kinetic_energy_j, r.settle_kinetic_energy_j);
  expect_equal(u.per_cycle, r.per_cycle);
  expect_equal(u.total, r.total);
}

TEST(PointFields, PackedLengthIsCheckedBothWays)
{
  std::vector<double> numbers = pack_point(distinct_point());
  numbers.push_back(0.0);
  EXPECT_THROW(unpack_point(numbers), std::invalid_argument);
  numbers.resize(numbers.size() - 2);
  EXPECT_THROW(unpack_point(numbers), std::invalid_argument);
}

TEST(PointFields, ReportedNamesAreUniqueWithUnitAndHelp)
{
  std::set<std::string> datasets, keys;
  for (const PointField& f : point_fields())
  {
    ASSERT_NE(f.unit, nullptr);
    ASSERT_NE(f.help, nullptr);
    EXPECT_FALSE(std::string(f.unit).empty()) << (f.json ? f.json : "?");
    EXPECT_FALSE(std::string(f.help).empty()) << (f.json ? f.json : "?");
    EXPECT_NE(f.get, nullptr);
    if (f.dataset)
    {
      EXPECT_TRUE(datasets.insert(f.dataset).second) << f.dataset;
    }
    if (f.json)
    {
      EXPECT_TRUE(keys.insert(f.json).second) << f.json;
    }
    // A derived field is reported (else it would be computed for nothing).
    if (!f.set)
    {
      EXPECT_TRUE(f.dataset || f.json);
    }
  }
  // The balance the derived fields are read from.
  const PointResult r = distinct_point();
  for (const PointField& f : point_fields())
    if (f.json && std::string(f.json) == "energy_residual_j")
    {
      EXPECT_EQ(f.get(r), r.total.residual());
    }
}
