// Per-contact state survives a forced neighbour rebuild and a reordering of the particles.
#include "dem/granular_stepper.h"
#include "dem/initial_fill.h"
#include "dem/stepper_inspection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <vector>

using namespace pdamp::dem;

namespace
{
  template <class Law>
  GranularStepper<Law> settled_bed(const char* law)
  {
    // 40 spheres dropped into a small box and left to settle: many lasting contacts.
    MaterialParameters m;
    m.contact_law = law;
    ParticlesParameters pp;
    pp.count    = 40;
    pp.diameter = 1.59e-3;
    pp.seed     = 11;
    StepperSetup s;
    s.material    = m;
    s.inside_size = Eigen::Vector3d(6e-3, 6e-3, 12e-3);
    GranularStepper<Law> st(random_fill(pp, m, s.inside_size), s);
    for (int k = 0; k < 300000; ++k) // 0.15 s: fallen and bouncing no more
      st.step(pdamp::CavityMotion{});
    return st;
  }

  std::vector<double> values(const OlsonLaw::History& h)
  {
    return {h.normal.F0, h.normal.F1, h.normal.alpha_prev};
  }

  std::vector<double> values(const HertzMindlinLaw::History& h)
  {
    return {h.tangential.spring.x(), h.tangential.spring.y(), h.tangential.spring.z()};
  }

  /// Key -> law state and ledger trace of every touching row.
  template <class Table>
  std::map<std::uint64_t, std::vector<double>> snapshot(const Table& t)
  {
    std::map<std::uint64_t, std::vector<double>> out;
    for (std::size_t r = 0; r < t.size(); ++r)
      if (t.touching[r])
      {
        std::vector<double> v = values(t.history[r]);
        for (int d = 0; d < 3; ++d)
          v.push_back(t.trace[r].force_prev[d]);
        out[t.key[r]] = v;
      }
    return out;
  }

  template <class Law>
  void check_history(const char* law)
  {
    GranularStepper<Law> st = settled_bed<Law>(law);
    const auto pairs = snapshot(StepperInspection::pair_table(st));
    const auto walls = snapshot(StepperInspection::wall_table(st));
    ASSERT_GT(pairs.size(), 20u);
    ASSERT_GT(walls.size(), 5u);
    // Forced rebuild: exactly the same state for the same keys (it is only copied).
    GranularStepper<Law> rebuilt = st;
    StepperInspection::rebuild_neighbours(rebuilt);
    EXPECT_EQ(snapshot(StepperInspection::pair_table(rebuilt)), pairs);
    EXPECT_EQ(snapshot(StepperInspection::wall_table(rebuilt)), walls);
    // Reordering: a random permutation; keys are on stable ids, so again exactly equal.
    GranularStepper<Law> reordered = st;
    std::vector<std::uint32_t> perm(st.particles().size());
    std::iota(perm.begin(), perm.end(), 0u);
    std::shuffle(perm.begin(), perm.end(), std::mt19937(5));
    StepperInspection::reorder(reordered, perm);
    EXPECT_EQ(snapshot(StepperInspection::pair_table(reordered)), pairs);
    EXPECT_EQ(snapshot(StepperInspection::wall_table(reordered)), walls);
    // And the runs go on alike: positions by id after 2000 steps agree to 1e-12 m absolute
    // (only the force summation order differs: round-off, growing slowly in a settled bed).
    for (int k = 0; k < 2000; ++k)
    {
      st.step(pdamp::CavityMotion{});
      reordered.step(pdamp::CavityMotion{});
    }
    const Particles& a = st.particles();
    const Particles& b = reordered.particles();
    std::vector<Eigen::Vector3d> xa(a.size()), xb(b.size());
    for (std::uint32_t i = 0; i < a.size(); ++i)
    {
      xa[a.id[i]] = a.position_world[i];
      xb[b.id[i]] = b.position_world[i];
    }
    for (std::uint32_t k = 0; k < a.size(); ++k)
      EXPECT_LT((xa[k] - xb[k]).norm(), 1e-12) << k;
  }
} // namespace

TEST(DemHistory, SurvivesRebuildAndReorderingOlson)
{
  check_history<OlsonLaw>("olson");
}

TEST(DemHistory, SurvivesRebuildAndReorderingHertzMindlin)
{
  check_history<HertzMindlinLaw>("hertz-mindlin");
}
