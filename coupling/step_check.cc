#include "coupling/step_check.h"

#include "coupling/sweep_rounds.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pdamp::coupling
{
  std::vector<StepCheckTarget> step_check_targets(const std::vector<SweepPoint>& plan,
                                                  const std::vector<PointResult>& results,
                                                  const std::vector<PointStart>& starts)
  {
    if (plan.size() != results.size())
      throw std::invalid_argument("step_check_targets: " + std::to_string(plan.size()) + " points planned, " +
                                  std::to_string(results.size()) + " results");
    std::vector<StepCheckTarget> targets;
    const std::vector<std::vector<std::size_t>> curves = sweep_curves(plan);
    for (std::size_t c = 0; c < curves.size(); ++c)
    {
      const std::vector<std::size_t>& curve = curves[c];
      const SweepPoint&               first = plan[curve.front()];
      if (first.direction == 0 && std::find(starts.begin(), starts.end(), first.start) == starts.end())
        continue;
      std::size_t                     peak  = curve.front();
      for (const std::size_t k : curve)
        if (results[k].tip_amplitude_m > results[peak].tip_amplitude_m)
          peak = k;
      // A continued point's start is its branch's state: the check starts it steady.
      const PointStart start = first.direction == 0 ? first.start : PointStart::steady;
      targets.push_back({static_cast<unsigned int>(c), peak, true, plan[peak].frequency, start, results[peak].fill_model});

      // The flank: nearest the half-power level, however it carried the fill.
      const double level = results[peak].tip_amplitude_m / std::sqrt(2.0);
      std::size_t  flank = plan.size();
      const auto   score = [&](const std::size_t k) { return std::abs(results[k].tip_amplitude_m - level); };
      for (const std::size_t k : curve)
        if (k != peak && (flank == plan.size() || score(k) < score(flank)))
          flank = k;
      if (flank != plan.size())
        targets.push_back({static_cast<unsigned int>(c), flank, false, plan[flank].frequency, start,
                           results[flank].fill_model});
    }
    return targets;
  }

  std::size_t step_check_source(const std::vector<StepCheckTarget>& targets, const std::size_t t)
  {
    for (std::size_t u = 0; u < t; ++u)
      if (targets[u].frequency == targets[t].frequency && targets[u].start == targets[t].start &&
          targets[u].fill_model == targets[t].fill_model)
        return u;
    return t;
  }

  std::vector<StepCheckRun> step_check_runs(const std::vector<StepCheckTarget>& targets,
                                            const std::vector<SweepPoint>& plan, const bool runs_as_points)
  {
    std::vector<StepCheckRun> runs;
    for (std::size_t t = 0; t < targets.size(); ++t)
    {
      if (step_check_source(targets, t) != t)
        continue;
      // The curve's own point is the first fill's full-step run when it started as the check does.
      const SweepPoint& s          = plan.at(targets[t].point);
      const bool from_curve = runs_as_points && s.direction == 0 && s.fresh_start && s.start == targets[t].start;
      for (const bool half : {false, true})
        for (unsigned int fill = 0; fill < step_check_fills; ++fill)
          if (half || fill > 0 || !from_curve)
            runs.push_back({t, half, fill});
    }
    return runs;
  }

  double step_check_run_length(const std::vector<StepCheckTarget>& targets, const double check_time,
                               const unsigned int batch_cycles, const unsigned int min_batches)
  {
    if (check_time <= 0.0 || targets.empty())
      return 0.0;
    double lowest = targets.front().frequency;
    for (const StepCheckTarget& t : targets)
      lowest = std::min(lowest, t.frequency);
    // The estimate's batches lie in the last three quarters of the run, plus one cycle of slack
    // for the run's end falling inside a cycle.
    const double cycles = 4.0 / 3.0 * batch_cycles * min_batches + 1.0;
    return std::max(check_time, cycles / lowest);
  }

  StepDifference paired_step_difference(const std::vector<PointResult>& full, const std::vector<PointResult>& half)
  {
    if (full.size() != half.size() || full.size() < 2)
      throw std::invalid_argument("paired_step_difference: ensembles of " + std::to_string(full.size()) + " and " +
                                  std::to_string(half.size()) + " fills (equal, at least 2)");
    const auto   n       = static_cast<double>(full.size());
    double       mean_d  = 0.0, mean_full = 0.0, window_variance = 0.0;
    std::vector<double> d;
    for (std::size_t i = 0; i < full.size(); ++i)
    {
      d.push_back(half[i].tip_amplitude_m - full[i].tip_amplitude_m);
      mean_d += d.back() / n;
      mean_full += full[i].tip_amplitude_m / n;
      window_variance += std::pow(half[i].tip_amplitude_stderr_m, 2) + std::pow(full[i].tip_amplitude_stderr_m, 2);
    }
    double spread = 0.0;
    for (const double x : d)
      spread += (x - mean_d) * (x - mean_d) / (n - 1.0);
    StepDifference r;
    r.difference = mean_d;
    r.spread_error   = std::sqrt(spread / n);
    r.standard_error = std::max(r.spread_error, std::sqrt(window_variance) / n);
    r.relative   = mean_full > 0.0 ? mean_d / mean_full : 0.0;
    return r;
  }
} // namespace pdamp::coupling
