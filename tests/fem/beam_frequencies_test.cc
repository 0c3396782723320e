// Euler-Bernoulli beam against closed forms: cantilever frequencies (bare and with a tip body)
// and static tip deflection.
#include "core/constants.h"
#include "fem/beam_model.h"
#include "fem/euler_bernoulli_beam.h"
#include "fem/modal_data.h"
#include "fem/tip_body.h"
#include "tests/support/cantilever_closed_forms.h"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

using namespace pdamp::fem;
using pdamp::pi;
using pdamp::test::roots;
using pdamp::test::tip_mass_determinant;

namespace
{

  // beta_n L from the test's own frequency equation; lambda = L (omega^2 rho A / EI)^(1/4).
  double beta_l(const EulerBernoulliBeam& b, const double omega, const double length)
  {
    return length * std::pow(omega * omega * b.mass_per_length() / b.flexural_rigidity(), 0.25);
  }

  BeamParameters scene_beam(unsigned int elements)
  {
    BeamParameters b;
    b.elements = elements;
    return b;
  }
} // namespace

// Bare cantilever (no tip body): beta_n L = 1.87510, 4.69409, 7.85476, 10.99554 (Blevins,
// Formulas for Natural Frequency and Mode Shape, table 8-1). Cubic elements' frequency error
// falls as h^4, so the change from 40 to 80 elements (checked below: under 1e-5 on omega,
// measured 3.7e-6 for mode 4) is 15/16 of the 40-element error; lambda = sqrt(omega) halves it,
// about 2e-6, 50 x below the required relative 1e-4, which the 6-digit references also need.
TEST(FemBeamFrequencies, BareCantileverBetaL)
{
  const double             reference[] = {1.87510, 4.69409, 7.85476, 10.99554};
  const BeamParameters     p           = scene_beam(40);
  const EulerBernoulliBeam b(p, TipBody{}, MassMatrix::consistent);
  const Eigenmodes         m = solve_eigenmodes(b.stiffness(), b.mass(), b.attachment_map());
  const EulerBernoulliBeam fine(scene_beam(80), TipBody{}, MassMatrix::consistent);
  const Eigenmodes mf = solve_eigenmodes(fine.stiffness(), fine.mass(), fine.attachment_map());
  for (int i = 0; i < 4; ++i)
  {
    const double lambda = beta_l(b, m.omega[i], p.length);
    EXPECT_NEAR(lambda / reference[i], 1.0, 1e-4) << "mode " << i + 1;
    // Mesh converged: relative change 40 -> 80 elements below 1e-5.
    EXPECT_NEAR(m.omega[i] / mf.omega[i], 1.0, 1e-5) << "mode " << i + 1;
  }
}

// HRZ lumped mass converges to the same frequencies, only more slowly (O(h^2)): at 200
// elements the first four beta L agree with the references to relative 1e-4 as well.
TEST(FemBeamFrequencies, LumpedMassConverges)
{
  const double             reference[] = {1.87510, 4.69409, 7.85476, 10.99554};
  const BeamParameters     p           = scene_beam(200);
  const EulerBernoulliBeam b(p, TipBody{}, MassMatrix::lumped);
  const Eigenmodes         m = solve_eigenmodes(b.stiffness(), b.mass(), b.attachment_map());
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(beta_l(b, m.omega[i], p.length) / reference[i], 1.0, 1e-4) << "mode " << i + 1;
}

// docs/design.md section 1: the bare beam's first mode is 39.09 Hz (4 digits, so absolute
// 0.005 Hz).
TEST(FemBeamFrequencies, SceneBareBeamIs3909Hz)
{
  const EulerBernoulliBeam b(scene_beam(20), TipBody{}, MassMatrix::consistent);
  const Eigenmodes         m = solve_eigenmodes(b.stiffness(), b.mass(), b.attachment_map());
  EXPECT_NEAR(m.omega[0] / (2.0 * pi), 39.09, 0.005);
}

// Tip point mass, with and without rotary inertia, against the roots of the frequency
// equation solved here. The tip body sits on the tip node (no setback, no height), so the FE
// model and the equation describe the same system. The mesh error of lambda_4 is 1.5e-6 at 40
// elements and falls as h^4: 80 elements leave ~1e-7, so relative 1e-6 holds with a margin of 10
// (lower modes are far more accurate).
TEST(FemBeamFrequencies, TipMassAndRotaryInertia)
{
  const BeamParameters p   = scene_beam(80);
  const double         rho_a_l = p.density * p.width * p.thickness * p.length;
  for (const double j : {0.0, 0.002})
  {
    const double mu = 0.3;
    TipBody      tip;
    tip.mass           = mu * rho_a_l;
    tip.rotary_inertia = j * rho_a_l * p.length * p.length;
    const EulerBernoulliBeam b(p, tip, MassMatrix::consistent);
    const Eigenmodes         m = solve_eigenmodes(b.stiffness(), b.mass(), b.attachment_map());
    const std::vector<double> exact =
      roots([&](double x) { return tip_mass_determinant(x, mu, j); }, 0.5, 14.0, 4);
    ASSERT_EQ(exact.size(), 4u);
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(beta_l(b, m.omega[i], p.length) / exact[i], 1.0, 1e-6)
        << "mode " << i + 1 << ", j = " << j;
  }
}

// A tip body with height and setback: its mass matrix from the rigid kinematics must give the
// same kinetic energy as the body's own velocity field (m |v_c|^2 + J theta'^2)/2. Exact
// algebra, so relative 1e-14 (rounding).
TEST(FemBeamFrequencies, TipBodyKineticEnergy)
{
  TipBody t;
  t.mass           = 2e-3;
  t.rotary_inertia = 2.2e-8;
  t.setback        = 5e-3;
  t.height         = 8.55e-3;
  const Eigen::Vector2d            rate(0.3, -1.7); // (w', theta')
  const Eigen::Matrix<double, 6, 1> v = t.attachment_map() * rate;
  const double kinetic = 0.5 * t.mass * v.head<3>().squaredNorm() +
                         0.5 * t.rotary_inertia * v.tail<3>().squaredNorm();
  EXPECT_NEAR(0.5 * rate.dot(t.mass_matrix() * rate) / kinetic, 1.0, 1e-14);
}

// Static tip load P: cubic Hermite elements are exact at the nodes, so w(L) = P L^3 / (3 EI)
// and theta(L) = P L^2 / (2 EI) up to the rounding of solving K u = f (condition number of K
// ~1e8 for 7 elements: relative 1e-10 leaves a margin).
TEST(FemBeamFrequencies, StaticTipDeflectionExact)
{
  for (const unsigned int n : {1u, 3u, 7u})
  {
    const BeamParameters     p = scene_beam(n);
    const EulerBernoulliBeam b(p, TipBody{}, MassMatrix::consistent);
    const double             force = 0.5;
    const Eigen::VectorXd    u     = b.stiffness().ldlt().solve(force * b.point_load(p.length));
    const double             ei    = b.flexural_rigidity();
    const double             l     = p.length;
    EXPECT_NEAR(u[2 * n - 2] / (force * l * l * l / (3.0 * ei)), 1.0, 1e-10) << n;
    EXPECT_NEAR(u[2 * n - 1] / (force * l * l / (2.0 * ei)), 1.0, 1e-10) << n;
    // A load at node 1 (x = a): tip deflection P a^2 (3 L - a) / (6 EI), also exact.
    if (n > 1)
    {
      const double          a  = l / n;
      const Eigen::VectorXd u1 = b.stiffness().ldlt().solve(force * b.point_load(a));
      EXPECT_NEAR(u1[2 * n - 2] / (force * a * a * (3.0 * l - a) / (6.0 * ei)), 1.0, 1e-10) << n;
    }
  }
}
