// The contact loops' run-time checks (dem/contact_guard.h): a contact that closes faster than
// the step resolves is counted, one that is resolved is not; an overlap beyond 10 % of R* stops
// the run with a message instead of letting a sphere pass through a wall.
#include "dem/granular_stepper.h"
#include "dem/step_accuracy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace pdamp::dem;

namespace
{
  /// One 0.79 mm sphere dropped onto the floor of a 6 mm box at `speed`, no gravity, `steps` steps.
  GranularStepper<OlsonLaw> floor_impact(const double speed, const double dt, const int steps)
  {
    StepperSetup s;
    s.dt                    = dt;
    s.inside_size           = Eigen::Vector3d::Constant(6e-3);
    s.options.gravity_world = Eigen::Vector3d::Zero();
    const double R          = 0.395e-3;
    Particles    p;
    p.add(Eigen::Vector3d(0.0, 0.0, -3e-3 + R + 0.2 * speed * dt), Eigen::Vector3d(0.0, 0.0, -speed), R,
          s.material.density);
    GranularStepper<OlsonLaw> st(p, s);
    for (int k = 0; k < steps; ++k)
      st.step(pdamp::CavityMotion{});
    return st;
  }
} // namespace

TEST(ContactGuard, CountsContactsClosingFasterThanTheStepResolves)
{
  // The wall contact of a 0.79 mm sphere lasts ~2.6 us at 0.3 m/s (elastic Hertz): 0.1 us
  // gives it ~26 steps, 1 us fewer than 3.
  const double dt_fine = 1e-7, dt_coarse = 1e-6;
  const auto   fine   = floor_impact(0.3, dt_fine, 100);
  EXPECT_GT(fine.collision_time(0.3) / dt_fine, warn_steps_per_contact);
  EXPECT_EQ(fine.n_fast_closings(), 0u);
  const auto coarse = floor_impact(0.3, dt_coarse, 20);
  EXPECT_LT(coarse.collision_time(0.3) / dt_coarse, warn_steps_per_contact);
  EXPECT_EQ(coarse.n_fast_closings(), 1u) << "one impact, counted once when it closes";
}

TEST(ContactGuard, AnOverlapBeyondTenPercentOfTheRadiusStopsTheRun)
{
  // 30 m/s with 2 us steps: the sphere moves 60 um (15 % of R) into the floor in one step.
  try
  {
    (void)floor_impact(30.0, 2e-6, 5);
    FAIL() << "the overlap guard did not stop the run";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("overlap passed 10 %"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("went unstable (reduce time/dt)"), std::string::npos) << e.what();
  }
  // The same impact resolved (10 ns) overlaps ~2.6 % of R at its deepest (Hertz) and runs through.
  EXPECT_NO_THROW((void)floor_impact(30.0, 1e-8, 400));
}

TEST(ContactGuard, NonFiniteMotionStopsTheRunAtTheStep)
{
  // A NaN velocity (what a blow-up leaves) reaches the step's displacement check: the run stops
  // there with a message instead of binning a NaN position (dem/granular_stepper_impl.h).
  StepperSetup s;
  s.dt          = 1e-7;
  s.inside_size = Eigen::Vector3d::Constant(6e-3);
  Particles p;
  p.add(Eigen::Vector3d::Zero(), Eigen::Vector3d(std::nan(""), 0.0, 0.0), 0.395e-3, s.material.density);
  GranularStepper<OlsonLaw> st(p, s);
  try
  {
    st.step(pdamp::CavityMotion{});
    FAIL() << "a NaN velocity was stepped";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind("DEM went unstable (non-finite particle motion) at t = ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("reduce time/dt"), std::string::npos) << e.what();
  }
}
