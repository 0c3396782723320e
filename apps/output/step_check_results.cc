#include "apps/output/step_check_results.h"

#include "coupling/point_fields.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace pdamp
{
  namespace
  {
    // A packed run: its index, 2 (the mark; a sweep point's is 1), then coupling::pack_point().
    constexpr double run_mark = 2.0;
    std::size_t      n_fields() { return coupling::pack_point(coupling::PointResult{}).size(); }

    /// A target as numbers: curve, point, peak, frequency, start, fill model.
    constexpr std::size_t n_target_fields = 6;
  } // namespace

  void StepCheckResults::plan(std::vector<coupling::StepCheckTarget> targets, const std::vector<coupling::SweepPoint>& plan,
                              const std::vector<std::optional<coupling::PointResult>>& points, const double dt,
                              const double dt_half, const double run_length)
  {
    targets_    = std::move(targets);
    runs_       = coupling::step_check_runs(targets_, plan, run_length <= 0.0);
    run_length_ = run_length;
    dt_      = dt;
    dt_half_ = dt_half;
    full_.assign(targets_.size(), std::vector<std::optional<coupling::PointResult>>(coupling::step_check_fills));
    half_ = full_;
    from_curve_.assign(targets_.size(), false);
    // Where no run is planned for the first full-step fill, the curve's point is that run.
    for (std::size_t t = 0; t < targets_.size(); ++t)
    {
      if (coupling::step_check_source(targets_, t) != t)
        continue;
      bool planned = false;
      for (const coupling::StepCheckRun& r : runs_)
        planned = planned || (r.target == t && !r.half && r.fill == 0);
      from_curve_[t] = !planned;
      if (!planned && targets_[t].point < points.size())
        full_[t][0] = points[targets_[t].point];
    }
  }

  std::size_t StepCheckResults::n_done() const
  {
    std::size_t n = 0;
    for (std::size_t t = 0; t < targets_.size(); ++t)
      for (unsigned int i = 0; i < coupling::step_check_fills; ++i)
        n += static_cast<std::size_t>(full_[t][i].has_value()) + static_cast<std::size_t>(half_[t][i].has_value());
    return n;
  }

  void StepCheckResults::set(const std::size_t u, const coupling::PointResult& r)
  {
    const coupling::StepCheckRun& run = runs_.at(u);
    (run.half ? half_ : full_)[run.target][run.fill] = r;
  }

  std::vector<double> StepCheckResults::packed(const std::size_t u) const
  {
    const coupling::StepCheckRun& run = runs_.at(u);
    const auto& r = (run.half ? half_ : full_)[run.target][run.fill];
    if (!r)
      throw std::logic_error("StepCheckResults::packed: run " + std::to_string(u) + " has not finished");
    std::vector<double>       numbers = {static_cast<double>(u), run_mark};
    const std::vector<double> fields  = coupling::pack_point(*r);
    numbers.insert(numbers.end(), fields.begin(), fields.end());
    return numbers;
  }

  bool StepCheckResults::is_packed_run(const std::vector<double>& numbers)
  {
    return numbers.size() >= 2 && numbers[1] == run_mark;
  }

  void StepCheckResults::set_packed(const std::vector<double>& numbers)
  {
    if (!is_packed_run(numbers) || numbers.size() != 2 + n_fields() || !(numbers[0] >= 0.0) ||
        numbers[0] >= static_cast<double>(runs_.size()))
      throw std::invalid_argument("a packed step-check run of " + std::to_string(numbers.size()) +
                                  " numbers does not fit this check's plan");
    set(static_cast<std::size_t>(numbers[0]), coupling::unpack_point(std::vector<double>(numbers.begin() + 2, numbers.end())));
  }

  std::vector<double> StepCheckResults::pack_targets(const std::vector<coupling::StepCheckTarget>& t)
  {
    std::vector<double> numbers;
    for (const coupling::StepCheckTarget& x : t)
    {
      const double v[n_target_fields] = {static_cast<double>(x.curve), static_cast<double>(x.point), x.peak ? 1.0 : 0.0,
                                         x.frequency, static_cast<double>(x.start), static_cast<double>(x.fill_model)};
      numbers.insert(numbers.end(), v, v + n_target_fields);
    }
    return numbers;
  }

  std::vector<coupling::StepCheckTarget> StepCheckResults::unpack_targets(const std::vector<double>& numbers)
  {
    if (numbers.size() % n_target_fields != 0)
      throw std::invalid_argument("packed step-check targets of " + std::to_string(numbers.size()) + " numbers");
    std::vector<coupling::StepCheckTarget> t;
    for (std::size_t at = 0; at < numbers.size(); at += n_target_fields)
    {
      const double* v = &numbers[at];
      t.push_back({static_cast<unsigned int>(v[0]), static_cast<std::size_t>(v[1]), v[2] > 0.5, v[3],
                   static_cast<coupling::PointStart>(static_cast<int>(v[4])),
                   static_cast<coupling::PointFill>(static_cast<int>(v[5]))});
    }
    return t;
  }

  std::optional<coupling::StepCheck> StepCheckResults::check(const std::size_t t) const
  {
    coupling::StepCheck c;
    c.target             = targets_[t];
    c.dt                 = dt_;
    c.dt_half            = dt_half_;
    const std::size_t at = coupling::step_check_source(targets_, t); // whose runs these are
    for (unsigned int i = 0; i < coupling::step_check_fills; ++i)
    {
      if (!full_[at][i] || !half_[at][i])
        return std::nullopt;
      c.full.push_back(*full_[at][i]);
      c.half.push_back(*half_[at][i]);
    }
    c.difference = coupling::paired_step_difference(c.full, c.half);
    return c;
  }

  std::vector<coupling::StepCheck> StepCheckResults::complete() const
  {
    std::vector<coupling::StepCheck> checks;
    for (std::size_t t = 0; t < targets_.size(); ++t)
      if (auto c = check(t))
        checks.push_back(std::move(*c));
    return checks;
  }

  void StepCheckResults::write(ResultsFile& f) const
  {
    const std::size_t m = coupling::step_check_fills;
    std::size_t       n = 0;
    std::vector<double> frequency, full, full_se, half, half_se, difference, difference_se, spread_se, relative, wall;
    std::vector<int>    curve, point, peak, start, fill_model, bouncing;
    for (std::size_t t = 0; t < targets_.size(); ++t)
    {
      const std::optional<coupling::StepCheck> found = check(t);
      if (!found)
        continue;
      const coupling::StepCheck& c = *found;
      ++n;
      frequency.push_back(c.target.frequency);
      curve.push_back(static_cast<int>(c.target.curve));
      point.push_back(static_cast<int>(c.target.point));
      peak.push_back(c.target.peak ? 1 : 0);
      start.push_back(static_cast<int>(c.target.start));
      difference.push_back(c.difference.difference);
      difference_se.push_back(c.difference.standard_error);
      spread_se.push_back(c.difference.spread_error);
      relative.push_back(c.difference.relative);
      // The check's own cost, once per set of runs: not the curve's point standing for a
      // full-step run, nothing for a target that shares another's runs.
      const bool own = coupling::step_check_source(targets_, t) == t;
      double     seconds = 0.0;
      int        bounced = 0;
      for (std::size_t i = 0; i < m; ++i)
      {
        full.push_back(c.full[i].tip_amplitude_m);
        full_se.push_back(c.full[i].tip_amplitude_stderr_m);
        half.push_back(c.half[i].tip_amplitude_m);
        half_se.push_back(c.half[i].tip_amplitude_stderr_m);
        if (own)
          seconds += c.half[i].wall_time_s + (i == 0 && from_curve_[t] ? 0.0 : c.full[i].wall_time_s);
        bounced += (c.full[i].regime == coupling::PointRegime::bouncing) + (c.half[i].regime == coupling::PointRegime::bouncing);
      }
      wall.push_back(seconds);
      fill_model.push_back(static_cast<int>(c.target.fill_model));
      bouncing.push_back(bounced);
    }
    if (n == 0)
      return;
    const std::string g = "sweep/step_check/";
    f.set_attribute("sweep/step_check", "fills", std::to_string(m));
    f.write_scalar(g + "dt", dt_, "s");
    f.write_scalar(g + "dt_half", dt_half_, "s");
    f.write_scalar(g + "run_length", run_length_, "s"); // 0: the points' rule
    f.write(g + "frequency", frequency, "Hz");
    f.write_integers(g + "curve", curve, "1");
    f.write_integers(g + "point", point, "1");
    f.write_integers(g + "peak", peak, "1");
    f.write_integers(g + "start", start, "1");
    f.write_integers(g + "fill_model", fill_model, "1");
    f.write_integers(g + "bouncing_runs", bouncing, "1");
    f.write(g + "tip_amplitude_full", full, n, m, "m");
    f.write(g + "tip_amplitude_full_stderr", full_se, n, m, "m");
    f.write(g + "tip_amplitude_half", half, n, m, "m");
    f.write(g + "tip_amplitude_half_stderr", half_se, n, m, "m");
    f.write(g + "difference", difference, "m");
    f.write(g + "difference_stderr", difference_se, "m");
    f.write(g + "difference_spread_stderr", spread_se, "m");
    f.write(g + "relative_difference", relative, "1");
    f.write(g + "wall_time", wall, "s");
  }

  void StepCheckResults::print(std::ostream& out) const
  {
    for (const coupling::StepCheck& c : complete())
    {
      double mean_full = 0.0;
      for (const coupling::PointResult& r : c.full)
        mean_full += r.tip_amplitude_m / static_cast<double>(c.full.size());
      char line[320];
      std::snprintf(line, sizeof line,
                    "  step check (curve %u, %s, %s start, %s): %.4f Hz, %u fills, dt %.3g -> %.3g s: "
                    "A = %.6e m, half - full = %+.3e +- %.2e m (%+.3f %% +- %.3f %%)\n",
                    c.target.curve, c.target.peak ? "peak" : "flank", option_keyword(c.target.start),
                    option_keyword(c.target.fill_model), c.target.frequency, coupling::step_check_fills, c.dt,
                    c.dt_half, mean_full, c.difference.difference, c.difference.standard_error, 100.0 * c.difference.relative,
                    mean_full > 0.0 ? 100.0 * c.difference.standard_error / mean_full : 0.0);
      out << line;
    }
  }

  void StepCheckResults::add_to(JsonObject& summary) const
  {
    const std::vector<coupling::StepCheck> checks = complete();
    if (checks.empty())
      return;
    std::vector<double> frequency, curve, peak, difference, difference_se, relative;
    for (const coupling::StepCheck& c : checks)
    {
      frequency.push_back(c.target.frequency);
      curve.push_back(c.target.curve);
      peak.push_back(c.target.peak ? 1.0 : 0.0);
      difference.push_back(c.difference.difference);
      difference_se.push_back(c.difference.standard_error);
      relative.push_back(c.difference.relative);
    }
    summary.add("step_check_dt_s", dt_)
      .add("step_check_dt_half_s", dt_half_)
      .add("step_check_run_length_s", run_length_)
      .add("step_check_frequency_hz", frequency)
      .add("step_check_curve", curve)
      .add("step_check_peak", peak)
      .add("step_check_difference_m", difference)
      .add("step_check_difference_stderr_m", difference_se)
      .add("step_check_relative_difference", relative);
  }
} // namespace pdamp
