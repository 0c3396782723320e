#include "coupling/sweep_rounds.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace pdamp::coupling
{
  namespace
  {
    /// The curve's points as the refinement sees them.
    std::vector<CurvePoint> as_curve(const std::vector<std::size_t>& indices, const std::vector<PointOutcome>& outcomes,
                                     const std::vector<SweepPoint>& plan)
    {
      std::vector<CurvePoint> c;
      for (const std::size_t k : indices)
        c.push_back({plan[k].frequency, outcomes[k].amplitude, outcomes[k].error});
      return c;
    }
  } // namespace

  bool same_outcome(const PointOutcome& a, const PointOutcome& b)
  {
    return a.regime == b.regime && std::abs(a.amplitude - b.amplitude) <=
                                     std::max(3.0 * std::hypot(a.error, b.error), 1e-3 * std::max(a.amplitude, b.amplitude));
  }

  std::vector<std::vector<std::size_t>> sweep_curves(const std::vector<SweepPoint>& plan)
  {
    // Key: fresh points by start (0, 1, ...), continued by branch (after every start).
    std::map<std::pair<int, unsigned int>, std::vector<std::size_t>> by_key;
    for (std::size_t k = 0; k < plan.size(); ++k)
    {
      const SweepPoint& s = plan[k];
      const auto key = s.direction == 0 ? std::make_pair(0, static_cast<unsigned int>(s.start)) : std::make_pair(1, s.branch);
      by_key[key].push_back(k);
    }
    std::vector<std::vector<std::size_t>> curves;
    for (auto& [key, indices] : by_key)
    {
      std::stable_sort(indices.begin(), indices.end(),
                       [&](const std::size_t a, const std::size_t b) { return plan[a].frequency < plan[b].frequency; });
      curves.push_back(indices);
    }
    return curves;
  }

  std::vector<SweepPoint> next_round(const std::vector<SweepPoint>& plan, const std::vector<PointOutcome>& outcomes,
                                     const std::vector<PointStart>& starts, const RefinementRules& rules,
                                     const unsigned int round)
  {
    std::vector<SweepPoint> added;
    unsigned int            next_branch = 0;
    for (const SweepPoint& s : plan)
      next_branch = std::max(next_branch, s.branch + 1);
    const auto add_fresh = [&](const double f, const PointStart start) {
      added.push_back({f, 0, next_branch++, true, start, round, -1});
    };

    // Fresh: a thrown start where the first two starts disagree (once per frequency).
    if (starts.size() >= 2)
    {
      std::map<double, std::vector<std::size_t>> at;
      for (std::size_t k = 0; k < plan.size(); ++k)
        if (plan[k].direction == 0)
          at[plan[k].frequency].push_back(k);
      for (const auto& [f, ks] : at)
      {
        const auto of = [&](const PointStart s) -> const PointOutcome* {
          for (const std::size_t k : ks)
            if (plan[k].start == s)
              return &outcomes[k];
          return nullptr;
        };
        const PointOutcome *first = of(starts[0]), *second = of(starts[1]);
        if (first != nullptr && second != nullptr && of(PointStart::thrown) == nullptr && !same_outcome(*first, *second))
          add_fresh(f, PointStart::thrown);
      }
    }

    // Refinement of each curve: a fresh start's, or a continuation branch's.
    std::vector<double> fresh_frequencies;
    for (const std::vector<std::size_t>& curve : sweep_curves(plan))
    {
      const SweepPoint& first = plan[curve.front()];
      if (first.direction == 0 && std::find(starts.begin(), starts.end(), first.start) == starts.end())
        continue; // the thrown points: a few frequencies, not a curve
      const std::vector<double> f = refinement_frequencies(as_curve(curve, outcomes, plan), rules);
      if (first.direction == 0)
        fresh_frequencies.insert(fresh_frequencies.end(), f.begin(), f.end());
      else
        for (const double g : f)
        {
          // The branch's point just before g in its direction (the curve is sorted up).
          std::int64_t predecessor = -1;
          for (const std::size_t k : curve)
            if (first.direction > 0 ? plan[k].frequency < g : (predecessor < 0 && plan[k].frequency > g))
              predecessor = static_cast<std::int64_t>(k);
          if (predecessor >= 0)
            added.push_back({g, first.direction, first.branch, false, first.start, round, predecessor});
        }
    }
    // Fresh frequencies from several curves: once each, every start.
    std::sort(fresh_frequencies.begin(), fresh_frequencies.end());
    double last = -1e300;
    for (const double f : fresh_frequencies)
    {
      if (f - last < rules.min_step)
        continue;
      last = f;
      for (const PointStart s : starts)
        add_fresh(f, s);
    }
    return added;
  }

  std::vector<unsigned int> outcome_indices(const std::vector<SweepPoint>& plan, const std::vector<PointOutcome>& outcomes)
  {
    std::vector<unsigned int> index(plan.size(), 0);
    std::map<std::pair<int, double>, std::vector<std::size_t>> groups; // (direction, frequency) -> distinct outcomes' first points
    for (std::size_t k = 0; k < plan.size(); ++k)
    {
      auto& firsts = groups[{plan[k].direction, plan[k].frequency}];
      std::size_t j = 0;
      while (j < firsts.size() && !same_outcome(outcomes[firsts[j]], outcomes[k]))
        ++j;
      if (j == firsts.size())
        firsts.push_back(k);
      index[k] = static_cast<unsigned int>(j);
    }
    return index;
  }
} // namespace pdamp::coupling
