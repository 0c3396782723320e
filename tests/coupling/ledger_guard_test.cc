// The coupled point's ledger checks (coupling/frequency_point.cc): the structure's energies must
// stay finite, checked at every cycle end, and a structure whose energies go non-finite stops the
// point there with a message (exit 1 in the CLI); an honest structure runs to the end. The
// particles' ledger tolerance is tests/dem/ledger_guard_test.cc.
#include "coupling/frequency_point.h"
#include "fem/structure_factory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

using namespace pdamp;

namespace
{
  /** The lumped model, stepped as it is, whose reported energies turn NaN after `fail_after`
   * seconds (a blow-up the step refusal cannot see, e.g. a defect in a model). */
  class FailingStructure final : public fem::Structure
  {
  public:
    FailingStructure(std::unique_ptr<fem::Structure> inner, const double fail_after)
      : inner_(std::move(inner)), fail_after_(fail_after)
    {}
    std::string          model() const override { return inner_->model(); }
    unsigned int         n_unknowns() const override { return inner_->n_unknowns(); }
    double               stable_step() const override { return inner_->stable_step(); }
    double               time() const override { return inner_->time(); }
    void                 step(const double dt) override { inner_->step(dt); }
    void                 drift(const double dt) override { inner_->drift(dt); }
    void                 kick() override { inner_->kick(); }
    CavityMotion         attachment_motion() const override { return inner_->attachment_motion(); }
    CavityMotion         attachment_pose() const override { return inner_->attachment_pose(); }
    void                 apply_wrench(const CavityWrench& w) override { inner_->apply_wrench(w); }
    void                 set_drive(const fem::HarmonicDrive& d) override { inner_->set_drive(d); }
    void                 start_from_equilibrium(const bool h, const double m) override { inner_->start_from_equilibrium(h, m); }
    double               drive_phase() const override { return inner_->drive_phase(); }
    double               tip_displacement() const override { return inner_->tip_displacement(); }
    double               tip_acceleration() const override { return inner_->tip_acceleration(); }
    std::complex<double> tip_receptance(const double f) const override { return inner_->tip_receptance(f); }
    fem::StructureEnergies energies() const override
    {
      fem::StructureEnergies e = inner_->energies();
      if (inner_->time() > fail_after_)
        e.kinetic = std::numeric_limits<double>::quiet_NaN();
      return e;
    }

  private:
    std::unique_ptr<fem::Structure> inner_;
    double                          fail_after_;
  };

  coupling::PointResult run_point(const double fail_after)
  {
    fem::StructureInputs in;
    in.structure.model = pdamp::fem::StructureModel::lumped;
    FailingStructure     s(fem::make_structure(in), fail_after);
    coupling::PointSetup setup;
    setup.drive           = fem::HarmonicDrive{1e-3, 38.0};
    setup.steady.min_time = 0.5;
    setup.steady.max_time = 0.5;
    return coupling::run_frequency_point(s, nullptr, setup);
  }
} // namespace

TEST(CoupledLedgerGuard, AStructureWithFiniteEnergiesRunsToTheEnd)
{
  const coupling::PointResult r = run_point(std::numeric_limits<double>::infinity());
  EXPECT_GE(r.simulated_time_s, 0.5);
}

TEST(CoupledLedgerGuard, NonFiniteStructureEnergiesStopThePointAtTheNextCycleEnd)
{
  try
  {
    run_point(0.1);
    FAIL() << "the ledger check did not stop the point";
  }
  catch (const std::runtime_error& e)
  {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("the structure went unstable (non-finite energy) at t = ", 0), 0u) << what;
    EXPECT_NE(what.find("s: reduce time/dt"), std::string::npos) << what;
    // At the first cycle end after 0.1 s (cycles of 1/38 s), not at the end of the run.
    const double t = std::stod(what.substr(std::string("the structure went unstable (non-finite energy) at t = ").size()));
    EXPECT_GT(t, 0.1);
    EXPECT_LT(t, 0.1 + 1.5 / 38.0) << what;
  }
}
