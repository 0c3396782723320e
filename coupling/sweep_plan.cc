#include "coupling/sweep_plan.h"

#include "core/invalid_parameter.h"

#include <algorithm>

namespace pdamp::coupling
{
  std::vector<SweepPoint> plan_sweep(const std::vector<double>& frequencies, const SweepMode mode,
                                     const std::vector<PointStart>& starts)
  {
    if (frequencies.empty())
      reject_parameter("sweep/frequencies", "", "is empty");
    if (starts.empty())
      reject_parameter("sweep/starts", "", "is empty");
    std::vector<SweepPoint> plan;
    const auto add_branch = [&](std::vector<double> f, const int direction) {
      const unsigned int branch = plan.empty() ? 0 : plan.back().branch + 1;
      if (direction > 0)
        std::sort(f.begin(), f.end());
      else
        std::sort(f.begin(), f.end(), std::greater<>());
      for (std::size_t k = 0; k < f.size(); ++k)
        plan.push_back({f[k], direction, branch, k == 0, starts.front(), 0,
                        k == 0 ? -1 : static_cast<std::int64_t>(plan.size()) - 1});
    };
    switch (mode)
    {
      case SweepMode::fresh:
        for (const double f : frequencies)
          for (const PointStart s : starts)
            plan.push_back({f, 0, static_cast<unsigned int>(plan.size()), true, s, 0, -1});
        break;
      case SweepMode::up: add_branch(frequencies, +1); break;
      case SweepMode::down: add_branch(frequencies, -1); break;
      case SweepMode::both:
        add_branch(frequencies, +1);
        add_branch(frequencies, -1);
        break;
    }
    return plan;
  }

  std::vector<std::vector<std::size_t>> points_by_branch(const std::vector<SweepPoint>& plan)
  {
    std::vector<std::vector<std::size_t>> branches;
    for (std::size_t k = 0; k < plan.size(); ++k)
    {
      if (plan[k].branch >= branches.size())
        branches.resize(plan[k].branch + 1);
      branches[plan[k].branch].push_back(k);
    }
    return branches;
  }
} // namespace pdamp::coupling
