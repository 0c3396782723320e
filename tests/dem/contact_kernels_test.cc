// The vectorised contact kernels (dem/contact_kernels.h) against the per-contact laws: every lane
// of a chunk must give the bits ContactLaw::force gives for that contact, through both sides of
// every choice a law makes (stick and slip, a spring with and without a normal part, a zero
// spring, v_t = 0, the tensile clamp, both Olson increments), in the clone the CPU runs.
#include "dem/contact_chunk.h"
#include "dem/contact_kernels.h"
#include "dem/contact_laws.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace pdamp::dem;

namespace
{
  /// Random contacts of sphere-scale geometry; every fourth has a special case of the laws.
  struct RandomContacts
  {
    std::mt19937_64                        rng{20261215};
    std::uniform_real_distribution<double> u{-1.0, 1.0};

    double log_uniform(const double lo, const double hi)
    {
      return lo * std::pow(hi / lo, 0.5 * (u(rng) + 1.0));
    }
    Eigen::Vector3d unit()
    {
      Eigen::Vector3d v(u(rng), u(rng), u(rng));
      return v.normalized();
    }
    PairKinematics kinematics(const int k)
    {
      PairKinematics c;
      c.overlap = log_uniform(1e-10, 1e-6);
      c.R_star  = log_uniform(2e-4, 3e-3);
      c.m_star  = log_uniform(1e-6, 1e-3);
      c.v_n     = 0.5 * u(rng);
      c.normal  = unit();
      const Eigen::Vector3d t = unit().cross(c.normal);
      c.v_t = (k % 4 == 1) ? Eigen::Vector3d::Zero().eval() : (log_uniform(1e-9, 1.0) * t).eval();
      return c;
    }
    MindlinHistory spring(const int k, const Eigen::Vector3d& normal)
    {
      MindlinHistory h;
      if (k % 4 == 2)
        return h; // no spring yet (a new contact)
      // Tangential, or with a normal part to project away (k % 4 == 3).
      const Eigen::Vector3d t = unit().cross(normal).normalized();
      h.spring = log_uniform(1e-12, 1e-6) * (k % 4 == 3 ? (t + 0.3 * normal).eval() : t);
      return h;
    }
    OlsonNormalHistory branches(const double overlap)
    {
      OlsonNormalHistory h;
      h.alpha_prev = overlap * (1.0 + 0.2 * u(rng));
      h.F0         = log_uniform(1e-6, 10.0);
      h.F1         = (u(rng) > -0.3 ? 1.0 : -30.0) * log_uniform(1e-6, 1.0); // some clamp to zero
      return h;
    }
  };

  void load(ContactChunk& c, const std::size_t m, const PairKinematics& k)
  {
    c.overlap[m] = k.overlap;
    c.v_n[m]     = k.v_n;
    c.R_star[m]  = k.R_star;
    c.m_star[m]  = k.m_star;
    for (int a = 0; a < 3; ++a)
    {
      c.normal[a][m] = k.normal[a];
      c.v_t[a][m]    = k.v_t[a];
    }
  }

  /// n contacts through the chunk path and one at a time; every output and state bit compared.
  template <class Law, class MakeHistory>
  void expect_chunk_equals_per_contact(const Law& law, MakeHistory make_history, const std::size_t n)
  {
    RandomContacts                     random;
    ContactChunk                       c{};
    std::vector<typename Law::History> per_contact(n);
    std::vector<ContactForce>          expected(n);
    for (std::size_t m = 0; m < n; ++m)
    {
      const PairKinematics k = random.kinematics(static_cast<int>(m));
      typename Law::History h = make_history(random, static_cast<int>(m), k);
      load(c, m, k);
      Law::load_state(h, c, m);
      expected[m]    = law.force(k, h);
      per_contact[m] = h;
    }
    law.force_chunk(c, n);
    ContactChunk after{};
    std::size_t  n_slipping = 0;
    for (std::size_t m = 0; m < n; ++m)
    {
      EXPECT_EQ(c.f_n[m], expected[m].normal) << "lane " << m;
      for (int a = 0; a < 3; ++a)
        EXPECT_EQ(c.f_t[a][m], expected[m].tangential[a]) << "lane " << m << " component " << a;
      // The updated state, compared slot by slot (unused slots stay zero in both).
      Law::load_state(per_contact[m], after, m);
      for (std::size_t s = 0; s < 6; ++s)
        EXPECT_EQ(c.state[s][m], after.state[s][m]) << "lane " << m << " state slot " << s;
      n_slipping += expected[m].tangential.norm() >= 0.3 * std::abs(expected[m].normal) * (1.0 - 1e-12);
    }
    // Both sides of the Coulomb choice were exercised (else the comparison proves less).
    EXPECT_GT(n_slipping, n / 10);
    EXPECT_LT(n_slipping, n);
  }
} // namespace

TEST(DemContactKernels, HertzMindlinChunkEqualsPerContact)
{
  const MaterialParameters m = [] {
    MaterialParameters p;
    p.contact_law = "hertz-mindlin";
    return p;
  }();
  for (const ContactKind kind : {ContactKind::particle_particle, ContactKind::particle_wall})
  {
    const HertzMindlinLaw law(m, kind, 0.5e-6);
    expect_chunk_equals_per_contact(
      law, [](RandomContacts& r, int k, const PairKinematics& c) { return HertzMindlinLaw::History{{}, r.spring(k, c.normal)}; },
      ContactChunk::N);
  }
}

TEST(DemContactKernels, OlsonChunkEqualsPerContact)
{
  for (const OlsonIncrement increment : {OlsonIncrement::midpoint, OlsonIncrement::exact})
  {
    MaterialParameters m;
    m.olson_increment = increment;
    const OlsonLaw law(m, ContactKind::particle_wall, 0.5e-6);
    // A partial chunk (odd lane count) covers the kernels' scalar tail.
    expect_chunk_equals_per_contact(
      law, [](RandomContacts& r, int, const PairKinematics& c) { return OlsonLaw::History{r.branches(c.overlap), {}}; },
      ContactChunk::N - 5);
  }
}

TEST(DemContactKernels, PairKinematicsEqualsThePerContactFormulas)
{
  // The pair kinematics written per contact, in Eigen: n = d/|d|, overlap, v_n, v_t.
  RandomContacts random;
  ContactChunk   c{};
  const std::size_t n = ContactChunk::N - 1;
  std::vector<Eigen::Vector3d> d(n), vr(n), w(n);
  for (std::size_t m = 0; m < n; ++m)
  {
    d[m]  = random.log_uniform(1e-4, 2e-3) * random.unit();
    vr[m] = random.log_uniform(1e-9, 1.0) * random.unit();
    w[m]  = random.log_uniform(1e-9, 1.0) * random.unit();
    for (int a = 0; a < 3; ++a)
    {
      c.d[a][m]     = d[m][a];
      c.v_rel[a][m] = vr[m][a];
      c.spin[a][m]  = w[m][a];
    }
    c.r2[m]    = d[m].squaredNorm();
    c.reach[m] = d[m].norm() * (1.0 + 1e-4);
  }
  pair_kinematics(c, n);
  for (std::size_t m = 0; m < n; ++m)
  {
    const double          dist = std::sqrt(d[m].squaredNorm());
    const Eigen::Vector3d nrm  = d[m] / dist;
    const double          v_n  = vr[m].dot(nrm);
    const Eigen::Vector3d v_t  = vr[m] - v_n * nrm + cross3(nrm, w[m]);
    EXPECT_EQ(c.overlap[m], c.reach[m] - dist);
    EXPECT_EQ(c.v_n[m], v_n);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(c.normal[a][m], nrm[a]);
      EXPECT_EQ(c.v_t[a][m], v_t[a]);
    }
  }
}
