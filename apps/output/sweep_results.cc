#include "apps/output/sweep_results.h"

#include "apps/output/case_resolution.h"
#include "apps/output/point_summary.h"
#include "coupling/point_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdamp
{
  namespace
  {
    // A packed point: its index in the plan, 1 (a mark that the numbers are a packed point),
    // then coupling::pack_point().
    std::size_t n_packed() { return coupling::pack_point(coupling::PointResult{}).size(); }

    /// A SweepPoint as numbers (packed_plan()).
    constexpr std::size_t n_plan_fields = 7;

    const char* curve_label(const coupling::SweepPoint& s)
    {
      if (s.direction > 0)
        return "increasing";
      if (s.direction < 0)
        return "decreasing";
      return option_keyword(s.start);
    }

    /// The finished points in plan order, and their place in the plan: what write() and summary()
    /// report (the point's own fields from coupling/point_fields.h, the plan's beside them).
    struct Columns
    {
      std::vector<coupling::PointResult> points;
      std::vector<int>                   direction, branch, round, outcome, curve;
    };

    /// Each curve's peak, over its finished points (coupling/sweep_refinement.h).
    struct Peaks
    {
      std::vector<std::string> label;
      std::vector<double>      freq, amp, stderr_amp, bracket, width;
      std::vector<int>         interior, direction, start, points;
    };

    /// The finished points' plan entries and outcomes, and their indices in the plan.
    struct Finished
    {
      std::vector<coupling::SweepPoint>   plan;
      std::vector<coupling::PointOutcome> outcomes;
      std::vector<std::size_t>            index;
    };

    Finished finished(const std::vector<coupling::SweepPoint>& plan,
                      const std::vector<std::optional<coupling::PointResult>>& done)
    {
      Finished f;
      for (std::size_t k = 0; k < plan.size(); ++k)
        if (done[k])
        {
          f.plan.push_back(plan[k]);
          f.outcomes.push_back({done[k]->tip_amplitude_m, done[k]->tip_amplitude_stderr_m, done[k]->regime});
          f.index.push_back(k);
        }
      return f;
    }

    Columns gather(const std::vector<coupling::SweepPoint>& plan,
                   const std::vector<std::optional<coupling::PointResult>>& done)
    {
      Columns        c;
      const Finished f        = finished(plan, done);
      const auto     outcome  = coupling::outcome_indices(f.plan, f.outcomes);
      const auto     curves   = coupling::sweep_curves(f.plan);
      std::vector<int> curve_of(f.plan.size(), 0);
      for (std::size_t q = 0; q < curves.size(); ++q)
        for (const std::size_t j : curves[q])
          curve_of[j] = static_cast<int>(q);
      for (std::size_t j = 0; j < f.plan.size(); ++j)
      {
        c.points.push_back(*done[f.index[j]]);
        c.direction.push_back(f.plan[j].direction);
        c.branch.push_back(static_cast<int>(f.plan[j].branch));
        c.round.push_back(static_cast<int>(f.plan[j].round));
        c.outcome.push_back(static_cast<int>(outcome[j]));
        c.curve.push_back(curve_of[j]);
      }
      return c;
    }

    Peaks peaks(const std::vector<coupling::SweepPoint>& plan, const std::vector<std::optional<coupling::PointResult>>& done)
    {
      Peaks          p;
      const Finished f = finished(plan, done);
      for (const std::vector<std::size_t>& curve : coupling::sweep_curves(f.plan))
      {
        std::vector<coupling::CurvePoint> points;
        for (const std::size_t j : curve)
          points.push_back({f.plan[j].frequency, f.outcomes[j].amplitude, f.outcomes[j].error});
        const coupling::CurvePeak peak = coupling::curve_peak(points);
        const coupling::SweepPoint& first = f.plan[curve.front()];
        p.label.push_back(curve_label(first));
        p.freq.push_back(peak.frequency);
        p.amp.push_back(peak.amplitude);
        p.stderr_amp.push_back(peak.amplitude_stderr);
        p.bracket.push_back(peak.frequency_bracket);
        p.width.push_back(peak.half_power_width);
        p.interior.push_back(peak.interior ? 1 : 0);
        p.direction.push_back(first.direction);
        p.start.push_back(static_cast<int>(first.start));
        p.points.push_back(static_cast<int>(curve.size()));
      }
      return p;
    }

    std::vector<double> as_doubles(const std::vector<int>& v) { return {v.begin(), v.end()}; }

    /// "0 steady, 1 rest, ..." for an attribute that says what the integers of a dataset mean.
    template <typename E>
    std::string codes()
    {
      std::string text;
      for (const auto& o : option_names(E{}))
        text += (text.empty() ? "" : ", ") + std::to_string(static_cast<int>(o.value)) + " " + o.keyword;
      return text;
    }
  } // namespace

  SweepResults::SweepResults(std::vector<coupling::SweepPoint> plan)
    : plan_(std::move(plan))
    , done_(plan_.size())
  {}

  std::size_t SweepResults::n_done() const
  {
    std::size_t n = 0;
    for (const auto& d : done_)
      n += d.has_value();
    return n;
  }

  std::uint64_t SweepResults::under_resolved_contacts() const
  {
    std::uint64_t n = 0;
    for (const auto& d : done_)
      if (d)
        n += d->fast_closings;
    return n;
  }

  void SweepResults::extend(const std::vector<coupling::SweepPoint>& added)
  {
    plan_.insert(plan_.end(), added.begin(), added.end());
    done_.resize(plan_.size());
  }

  std::vector<double> SweepResults::packed_plan(const std::size_t from) const
  {
    std::vector<double> numbers;
    for (std::size_t k = from; k < plan_.size(); ++k)
    {
      const coupling::SweepPoint& s = plan_[k];
      const double v[n_plan_fields] = {s.frequency,     static_cast<double>(s.direction), static_cast<double>(s.branch),
                                       s.fresh_start ? 1.0 : 0.0, static_cast<double>(s.start),
                                       static_cast<double>(s.round), static_cast<double>(s.predecessor)};
      numbers.insert(numbers.end(), v, v + n_plan_fields);
    }
    return numbers;
  }

  void SweepResults::extend_packed(const std::vector<double>& numbers)
  {
    if (numbers.size() % n_plan_fields != 0)
      throw std::invalid_argument("packed sweep points of " + std::to_string(numbers.size()) + " numbers");
    std::vector<coupling::SweepPoint> added;
    for (std::size_t at = 0; at < numbers.size(); at += n_plan_fields)
    {
      const double* v = &numbers[at];
      added.push_back({v[0], static_cast<int>(v[1]), static_cast<unsigned int>(v[2]), v[3] > 0.5,
                       static_cast<coupling::PointStart>(static_cast<int>(v[4])), static_cast<unsigned int>(v[5]),
                       static_cast<std::int64_t>(v[6])});
    }
    extend(added);
  }

  std::vector<coupling::PointOutcome> SweepResults::outcomes() const
  {
    std::vector<coupling::PointOutcome> o;
    for (const auto& d : done_)
    {
      if (!d)
        throw std::logic_error("SweepResults::outcomes: a point has not finished");
      o.push_back({d->tip_amplitude_m, d->tip_amplitude_stderr_m, d->regime});
    }
    return o;
  }

  void SweepResults::set(const std::size_t k, const coupling::PointResult& r) { done_.at(k) = r; }

  std::vector<double> SweepResults::packed(const std::size_t k) const
  {
    const auto& r = done_.at(k);
    if (!r)
      throw std::logic_error("SweepResults::packed: point " + std::to_string(k) + " has not finished");
    std::vector<double> numbers = {static_cast<double>(k), 1.0}; // k exact: a plan is far shorter than 2^53
    const std::vector<double> fields = coupling::pack_point(*r);
    numbers.insert(numbers.end(), fields.begin(), fields.end());
    return numbers;
  }

  std::size_t SweepResults::set_packed(const std::vector<double>& numbers)
  {
    if (numbers.size() != 2 + n_packed() || numbers[1] != 1.0 || !(numbers[0] >= 0.0) ||
        numbers[0] >= static_cast<double>(plan_.size()))
      throw std::invalid_argument("a packed sweep point of " + std::to_string(numbers.size()) +
                                  " numbers does not fit this sweep's plan");
    const auto k = static_cast<std::size_t>(numbers[0]);
    done_[k]     = coupling::unpack_point(std::vector<double>(numbers.begin() + 2, numbers.end()));
    return k;
  }

  void SweepResults::write(const std::string& path, const RunRecord& record, const std::string& model,
                           const double tip_force, const coupling::StepChoice& step,
                           const std::optional<fem::ModeChoice>& modes) const
  {
    const std::string part = path + ".part";
    {
      ResultsFile   f(part, record);
      const Columns c = gather(plan_, done_);
      f.set_attribute("sweep", "model", model);
      f.set_attribute("sweep", "points_planned", std::to_string(plan_.size()));
      f.set_attribute("sweep", "points_done", std::to_string(c.points.size()));
      f.set_attribute("sweep", "start_codes", codes<coupling::PointStart>());
      f.set_attribute("sweep", "regime_codes", codes<coupling::PointRegime>());
      f.set_attribute("sweep", "fill_model_codes", codes<coupling::PointFill>());
      f.write_scalar("sweep/tip_force", tip_force, "N");
      write_step_choice(f, "sweep/step", step);
      if (modes)
      {
        f.write_integers("sweep/modes/modes", {static_cast<int>(modes->modes)}, "1");
        if (std::isfinite(modes->truncation_error)) // none for a K the case fixed
          f.write_scalar("sweep/modes/predicted_truncation_error", modes->truncation_error, "1");
      }
      write_point_arrays(f, "sweep", c.points);
      f.write_integers("sweep/direction", c.direction, "1");
      f.write_integers("sweep/branch", c.branch, "1");
      f.write_integers("sweep/round", c.round, "1");
      f.write_integers("sweep/outcome", c.outcome, "1");
      f.write_integers("sweep/curve", c.curve, "1");
      const Peaks p = peaks(plan_, done_);
      std::string labels;
      for (const std::string& l : p.label)
        labels += (labels.empty() ? "" : ", ") + l;
      f.set_attribute("sweep/peaks", "curves", labels);
      f.write("sweep/peaks/frequency", p.freq, "Hz");
      f.write("sweep/peaks/tip_amplitude", p.amp, "m");
      f.write("sweep/peaks/tip_amplitude_stderr", p.stderr_amp, "m");
      f.write("sweep/peaks/frequency_bracket", p.bracket, "Hz");
      f.write("sweep/peaks/half_power_width", p.width, "Hz");
      f.write_integers("sweep/peaks/interior", p.interior, "1");
      f.write_integers("sweep/peaks/direction", p.direction, "1");
      f.write_integers("sweep/peaks/start", p.start, "1");
      f.write_integers("sweep/peaks/points", p.points, "1");
      step_checks_.write(f);
    }
    if (std::rename(part.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename " + part + " to " + path);
  }

  void SweepResults::print_table(std::ostream& out) const
  {
    // The point fields' own columns (coupling/point_fields.h), with the plan's after the first
    // (the frequency leads each row): its direction, start and round.
    struct Column
    {
      std::string                                   heading;
      int                                           width;
      bool                                          left;
      std::function<std::string(std::size_t, const coupling::PointResult&)> cell;
    };
    const auto text = [](const char* format, const double v) {
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, format, v);
      return std::string(buffer);
    };
    std::vector<Column> columns;
    for (const coupling::PointField& f : coupling::point_fields())
    {
      if (f.table.heading == nullptr)
        continue;
      const int  width = std::max(f.table.width, static_cast<int>(std::strlen(f.table.heading)));
      const bool words = f.kind == coupling::FieldKind::start || f.kind == coupling::FieldKind::regime ||
                         f.kind == coupling::FieldKind::fill_model;
      columns.push_back({f.table.heading, width, words, [&f, text](std::size_t, const coupling::PointResult& r) {
                           switch (f.kind)
                           {
                             case coupling::FieldKind::flag: return std::string(f.get(r) > 0.5 ? "yes" : "no");
                             case coupling::FieldKind::start: return std::string(option_keyword(r.start));
                             case coupling::FieldKind::regime: return std::string(option_keyword(r.regime));
                             case coupling::FieldKind::fill_model: return std::string(option_keyword(r.fill_model));
                             default: return text(f.table.format, f.get(r));
                           }
                         }});
      if (columns.size() == 1)
      {
        columns.push_back({"dir", 3, false, [&](std::size_t k, const coupling::PointResult&) {
                             return std::string(plan_[k].direction == 0 ? "-" : (plan_[k].direction > 0 ? "up" : "dn"));
                           }});
        columns.push_back({"start", 6, true, [&](std::size_t k, const coupling::PointResult&) {
                             return std::string(plan_[k].fresh_start ? option_keyword(plan_[k].start) : "cont.");
                           }});
        columns.push_back({"round", 5, false, [&](std::size_t k, const coupling::PointResult&) {
                             return std::to_string(plan_[k].round);
                           }});
      }
    }
    const auto print_line = [&](const std::function<std::string(const Column&)>& cell) {
      std::string line;
      for (const Column& c : columns)
      {
        const std::string s = cell(c);
        const std::string pad(static_cast<std::size_t>(std::max(0, c.width - static_cast<int>(s.size()))), ' ');
        line += "  " + (c.left ? s + pad : pad + s);
      }
      out << line.erase(line.find_last_not_of(' ') + 1) << "\n";
    };
    print_line([](const Column& c) { return c.heading; });
    for (std::size_t k = 0; k < plan_.size(); ++k)
      if (done_[k])
        print_line([&](const Column& c) { return c.cell(k, *done_[k]); });
    const Peaks p = peaks(plan_, done_);
    for (std::size_t q = 0; q < p.label.size(); ++q)
    {
      char line[256];
      std::snprintf(line, sizeof line,
                    "  peak (%s, %d points): %.4f Hz +- %.4f Hz (half-power width %.4f Hz), %.6e +- %.2e m%s\n",
                    p.label[q].c_str(), p.points[q], p.freq[q], p.bracket[q], p.width[q], p.amp[q], p.stderr_amp[q],
                    p.interior[q] ? "" : " (at the end of the grid)");
      out << line;
    }
    step_checks_.print(out);
  }

  JsonObject SweepResults::summary() const
  {
    const Columns c = gather(plan_, done_);
    const Peaks   p = peaks(plan_, done_);
    JsonObject    j;
    j.add("points", static_cast<unsigned long long>(c.points.size()));
    add_point_arrays(j, c.points);
    j.add("direction", as_doubles(c.direction))
      .add("round", as_doubles(c.round))
      .add("outcome", as_doubles(c.outcome))
      .add("peak_curve", p.label)
      .add("peak_frequency_hz", p.freq)
      .add("peak_frequency_bracket_hz", p.bracket)
      .add("peak_half_power_width_hz", p.width)
      .add("peak_amplitude_m", p.amp)
      .add("peak_amplitude_stderr_m", p.stderr_amp)
      .add("peak_interior", as_doubles(p.interior));
    step_checks_.add_to(j);
    return j;
  }
} // namespace pdamp
