// The explicit step limit measured (fem/stability_probe.h) against the computed one, 2/omega_max
// with omega_max from the generalised eigenproblem: the bisection's bracket must contain it, for
// every Eigen model, with and without damping (central differences' limit does not depend on the
// damping for gamma = 1/2: Hughes sec. 9.1.2), and the probe leaves the structure at rest.
#include "fem/linear_structure.h"
#include "fem/stability_probe.h"
#include "fem/structure_factory.h"

#include <gtest/gtest.h>

#include <string>

using namespace pdamp::fem;

TEST(FemStabilityProbe, MeasuredLimitBracketsTwoOverOmegaMaxForEveryModel)
{
  struct Case
  {
    std::string model;
    unsigned    elements;
    double      zeta;
  };
  for (const Case& c : {Case{"lumped", 10, 0.002}, Case{"eb", 10, 0.002}, Case{"eb", 20, 0.0}, Case{"eb-modal", 20, 0.002}})
  {
    StructureInputs in;
    in.structure.model      = pdamp::parse_option<pdamp::fem::StructureModel>("structure/model", c.model);
    in.structure.modes      = 4;
    in.beam.elements        = c.elements;
    in.beam.damping_ratio   = c.zeta;
    auto  s                 = make_structure(in);
    auto& cd                = dynamic_cast<CentralDifferenceStructure&>(*s);
    const StableStepMeasurement m = measure_stable_step(cd);
    const std::string           what = c.model + " " + std::to_string(c.elements) + " elements";
    EXPECT_DOUBLE_EQ(m.computed_s, cd.stable_step()) << what;
    // The bracket [measured, unstable] is 1e-4 wide and holds the exact limit; the probe's own
    // sensitivity (~1e-5 relative, stability_probe.h) is inside it.
    EXPECT_LE(m.measured_s, m.computed_s) << what;
    EXPECT_GE(m.unstable_s, m.computed_s) << what;
    EXPECT_LE(m.unstable_s - m.measured_s, 1.0001e-4 * m.measured_s) << what;
    EXPECT_GT(m.trials, 10u) << what;
    // Left at rest at t = 0, steppable at its stable step.
    EXPECT_EQ(cd.time(), 0.0);
    EXPECT_EQ(cd.displacement().norm(), 0.0);
    EXPECT_NO_THROW(cd.step(cd.stable_step()));
  }
}
