#include "apps/output/characterization_results.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pdamp
{
  using coupling::CellEstimate;

#define PD_CELL(member) [](const CellEstimate& e) { return static_cast<double>(e.member); }, \
                        [](CellEstimate& e, const double v) { e.member = v; }
#define PD_CELL_WHOLE(member, type) [](const CellEstimate& e) { return static_cast<double>(e.member); }, \
                                    [](CellEstimate& e, const double v) { e.member = static_cast<type>(v); }
  const std::vector<CellField>& cell_fields()
  {
    static const std::vector<CellField> fields = {
      {"gamma", "1", "the cavity's acceleration amplitude A w^2 / g", PD_CELL(gamma)},
      {"frequency", "Hz", "drive frequency", PD_CELL(frequency_hz)},
      {"thrown", "1", "1: from the thrown start, 0: from the settled fill", PD_CELL_WHOLE(thrown, bool)},
      {"fills", "1", "fills in the ensemble", PD_CELL_WHOLE(fills, unsigned int)},
      {"fill_mass", "kg", "the fill's mass m", PD_CELL(fill_mass_kg)},
      {"amplitude", "m", "the cavity's displacement amplitude A", PD_CELL(amplitude_m)},
      {"apparent_mass_re", "1", "Re M* / m", PD_CELL(apparent_mass_re)},
      {"apparent_mass_re_stderr", "1", "its standard error", PD_CELL(apparent_mass_re_stderr)},
      {"apparent_mass_im", "1", "Im M* / m (negative: dissipation)", PD_CELL(apparent_mass_im)},
      {"apparent_mass_im_stderr", "1", "its standard error", PD_CELL(apparent_mass_im_stderr)},
      {"apparent_mass_magnitude", "1", "|M*| / m", [](const CellEstimate& e) { return e.apparent_mass_magnitude(); },
       nullptr},
      {"apparent_mass_phase", "rad", "arg M*", [](const CellEstimate& e) { return e.apparent_mass_phase_rad(); },
       nullptr},
      {"loss_factor", "1", "-Im M* / Re M*", PD_CELL(loss_factor)},
      {"loss_factor_stderr", "1", "its standard error", PD_CELL(loss_factor_stderr)},
      {"power", "W", "dissipated power, every mechanism", PD_CELL(power_w)},
      {"power_stderr", "W", "its standard error", PD_CELL(power_stderr_w)},
      {"power_normal", "W", "by normal contact", PD_CELL(power_normal_w)},
      {"power_friction_pp", "W", "by particle-particle friction", PD_CELL(power_friction_pp_w)},
      {"power_friction_pw", "W", "by particle-wall friction", PD_CELL(power_friction_pw_w)},
      {"first_harmonic_power", "W", "-1/2 w^3 A^2 m Im M*: what the walls put in over whole cycles",
       PD_CELL(first_harmonic_power_w)},
      {"first_harmonic_power_stderr", "W", "its standard error", PD_CELL(first_harmonic_power_stderr_w)},
      {"released_power", "W", "minus the change of the fill's kinetic, gravitational and elastic energy per second",
       PD_CELL(released_power_w)},
      {"released_power_stderr", "W", "its standard error", PD_CELL(released_power_stderr_w)},
      {"floor_contact_fraction", "1", "fraction of the cycle with a sphere on the floor", PD_CELL(floor_contact_fraction)},
      {"floor_contact_fraction_stderr", "1", "its standard error", PD_CELL(floor_contact_fraction_stderr)},
      {"lid_contact_fraction", "1", "fraction of the cycle with a sphere on the lid", PD_CELL(lid_contact_fraction)},
      {"lid_impacts_per_cycle", "1", "times per cycle the lid went from no sphere to one or more",
       PD_CELL(lid_impacts_per_cycle)},
      {"lift_off_phase", "rad", "theta (mod 2 pi) of z = z0 + A sin(theta) where the floor's contact ends: circular mean; NaN if it never did",
       PD_CELL(lift_off_phase_rad)},
      {"power_identity_gap", "1", "(power - first_harmonic_power) in combined standard errors: the cell's check",
       [](const CellEstimate& e) { return e.power_identity_gap(); }, nullptr},
      {"cycles", "1", "whole cycles measured per fill", PD_CELL_WHOLE(cycles, unsigned int)},
      {"under_resolved_contacts", "1", "contacts closed in fewer than 5 steps (dem/step_accuracy.h)",
       PD_CELL_WHOLE(under_resolved_contacts, std::uint64_t)},
      {"settle_time", "s", "settling of the fill the cell started from, at rest by time/settle_kinetic",
       PD_CELL(settle_time_s)},
      {"settle_kinetic_ratio", "1", "its kinetic energy then over the at-rest limit (below 1: at rest)",
       PD_CELL(settle_kinetic_ratio)},
      {"dt", "s", "DEM step", PD_CELL(dt_s)},
      {"wall_time", "s", "wall time, over the fills", PD_CELL(wall_time_s)},
    };
    return fields;
  }
#undef PD_CELL
#undef PD_CELL_WHOLE

  CharacterizationResults::CharacterizationResults(std::vector<coupling::CharacterizationCell> plan)
    : plan_(std::move(plan))
    , done_(plan_.size())
  {
  }

  std::vector<coupling::CharacterizationCell> CharacterizationResults::plan_of(const coupling::CharacterizeParameters& c)
  {
    std::vector<coupling::CharacterizationCell> plan;
    for (const double f : c.frequency_list())
      for (const double g : c.gamma_list())
        for (const bool thrown : {false, true})
          if (!thrown || c.thrown)
            for (unsigned int s = 0; s < c.seeds; ++s)
              plan.push_back({g, f, thrown, s});
    return plan;
  }

  std::size_t CharacterizationResults::n_done() const
  {
    std::size_t n = 0;
    for (const auto& d : done_)
      n += d.has_value() ? 1 : 0;
    return n;
  }

  void CharacterizationResults::set(const std::size_t k, const CellEstimate& e) { done_.at(k) = e; }

  std::vector<double> CharacterizationResults::packed(const std::size_t k) const
  {
    std::vector<double> numbers{static_cast<double>(k)};
    for (const CellField& f : cell_fields())
      if (f.set != nullptr)
        numbers.push_back(f.get(*done_.at(k)));
    return numbers;
  }

  std::size_t CharacterizationResults::set_packed(const std::vector<double>& numbers)
  {
    std::size_t n_packed = 0;
    for (const CellField& f : cell_fields())
      n_packed += f.set != nullptr ? 1 : 0;
    if (numbers.size() != n_packed + 1 || !(numbers[0] >= 0.0) || numbers[0] >= static_cast<double>(plan_.size()))
      throw std::invalid_argument("characterize: a packed cell of another plan");
    const auto   k = static_cast<std::size_t>(numbers[0]);
    CellEstimate e;
    std::size_t  i = 1;
    for (const CellField& f : cell_fields())
      if (f.set != nullptr)
        f.set(e, numbers[i++]);
    done_[k] = e;
    return k;
  }

  std::vector<double> CharacterizationResults::packed_plan() const
  {
    std::vector<double> numbers;
    for (const auto& c : plan_)
      numbers.insert(numbers.end(), {c.gamma, c.frequency_hz, c.thrown ? 1.0 : 0.0, static_cast<double>(c.seed)});
    return numbers;
  }

  std::vector<coupling::CharacterizationCell> CharacterizationResults::unpack_plan(const std::vector<double>& numbers)
  {
    if (numbers.size() % 4 != 0)
      throw std::invalid_argument("characterize: a packed plan of another kind");
    std::vector<coupling::CharacterizationCell> plan;
    for (std::size_t i = 0; i < numbers.size(); i += 4)
      plan.push_back({numbers[i], numbers[i + 1], numbers[i + 2] > 0.5, static_cast<unsigned int>(numbers[i + 3])});
    return plan;
  }

  std::vector<CellEstimate> CharacterizationResults::cells() const
  {
    // The fills of a cell are consecutive in the plan (plan_of).
    std::vector<CellEstimate> out;
    std::vector<CellEstimate> fills;
    for (std::size_t k = 0; k < plan_.size(); ++k)
    {
      if (done_[k])
        fills.push_back(*done_[k]);
      const bool last = k + 1 == plan_.size() || plan_[k + 1].seed == 0;
      if (last && !fills.empty())
      {
        out.push_back(coupling::combine_fills(fills));
        fills.clear();
      }
    }
    return out;
  }

  std::uint64_t CharacterizationResults::under_resolved_contacts() const
  {
    std::uint64_t n = 0;
    for (const auto& d : done_)
      n += d ? d->under_resolved_contacts : 0;
    return n;
  }

  void CharacterizationResults::write(const std::string& path, const RunRecord& record) const
  {
    const std::string part = path + ".part";
    {
      ResultsFile                     f(part, record);
      const std::vector<CellEstimate> c = cells();
      f.set_attribute("characterize", "jobs_planned", std::to_string(plan_.size()));
      f.set_attribute("characterize", "jobs_done", std::to_string(n_done()));
      f.set_attribute("characterize", "convention",
                      "x(t) = Re(X exp(i w t)); M* = F1 / a1, F1 the walls' force on the fill without its weight; "
                      "loss factor -Im M* / Re M*");
      for (const CellField& field : cell_fields())
      {
        std::vector<double> values;
        for (const CellEstimate& e : c)
          values.push_back(field.get(e));
        f.write(std::string("characterize/") + field.name, values, field.unit);
      }
    }
    if (std::rename(part.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename " + part + " to " + path);
  }

  JsonObject CharacterizationResults::summary() const
  {
    const std::vector<CellEstimate> c = cells();
    JsonObject                      j;
    j.add("cells", static_cast<unsigned long long>(c.size()))
      .add("jobs", static_cast<unsigned long long>(plan_.size()))
      .add("jobs_done", static_cast<unsigned long long>(n_done()));
    for (const CellField& field : cell_fields())
    {
      std::vector<double> values;
      for (const CellEstimate& e : c)
        values.push_back(field.get(e));
      j.add(field.name, values);
    }
    return j;
  }

  void CharacterizationResults::print_table(std::ostream& out) const
  {
    out << "   Gamma  frequency [Hz]  start    |M*|/m  phase [rad]  loss factor  +- s.e.     power [W]  "
           "1st harmonic [W]  wall [s]\n";
    for (const CellEstimate& e : cells())
    {
      char line[256];
      std::snprintf(line, sizeof line, "  %6.3f  %14.3f  %-7s  %7.4f  %11.4f  %11.4e  %8.1e  %12.4e  %16.4e  %8.2f\n",
                    e.gamma, e.frequency_hz, e.thrown ? "thrown" : "settled", e.apparent_mass_magnitude(),
                    e.apparent_mass_phase_rad(), e.loss_factor, e.loss_factor_stderr, e.power_w,
                    e.first_harmonic_power_w, e.wall_time_s);
      out << line;
    }
  }
} // namespace pdamp
