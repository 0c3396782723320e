#include "coupling/step_choice.h"

#include "core/errors.h"
#include "core/scene_defaults.h"
#include "dem/contact_law_registry.h"
#include "dem/impact_bound.h"
#include "dem/step_accuracy.h"
#include "core/constants.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace pdamp::coupling
{
  dem::ImpactSpeeds fastest_impacts(const CaseParameters& p, const dem::Particles& fill,
                                    const std::vector<dem::CavityShaking>& motions)
  {
    if (fill.size() == 0)
      throw UsageError("particles/count = 0: no sphere to bound the impacts of");
    std::vector<double> diameters;
    for (const double r : fill.radius)
      diameters.push_back(2.0 * r);
    const dem::WallRestitution e(p.material, diameters);
    const double               gap = fall_gap(p, fill);
    dem::ImpactSpeeds          worst;
    for (const dem::CavityShaking& m : motions)
    {
      const dem::ImpactSpeeds s = dem::largest_impact_speeds(m, gap, gravity, e);
      worst.wall                = std::max(worst.wall, s.wall);
      worst.pair                = std::max(worst.pair, s.pair);
    }
    return worst;
  }

  StepChoice choose_step(const CaseParameters& p, const dem::Particles& fill, const dem::StepperSetup& setup,
                         const dem::ImpactSpeeds& impacts, const double cavity_speed, const double largest_step,
                         const ReportedAnswer answer)
  {
    StepChoice c;
    c.has_contacts = true;
    c.answer       = answer;
    c.automatic    = p.time.dt_auto;
    c.cavity_speed = cavity_speed;
    c.impacts      = impacts;
    c.impact_speed = impacts.fastest();
    if (!std::isfinite(c.impact_speed))
    {
      std::ostringstream msg;
      msg << "material/contact_law = " << p.material.contact_law
          << ": the fastest impact of this scene cannot be bounded (its wall restitution returns a sphere pumped by "
             "walls moving at "
          << cavity_speed << " m/s faster than 30 m/s, where no restitution is measured)";
      throw UsageError(msg.str());
    }
    // One time for both kinds at the faster speed, the shorter of pair and wall: the error
    // envelope counts a pair impact's steps so (dem/impact.cc, collision_time at the relative speed).
    c.collision_time = dem::smallest_sphere_collision_time(fill, setup, c.impact_speed);
    // The typical impact is far slower than the fastest (the answer's error model, answer_error.h);
    // a fill on walls at rest has none, and its step is the stability margin's alone.
    const double none       = std::numeric_limits<double>::infinity();
    const std::size_t n     = fill.size();
    c.typical_impact_speed  = typical_impact_speed(cavity_speed);
    const double typical_tc = c.typical_impact_speed > 0.0
                                ? dem::smallest_sphere_collision_time(fill, setup, c.typical_impact_speed)
                                : none;
    const double answer_dt  = std::isfinite(typical_tc)
                                ? answer_step(p.material, answer, n, typical_tc, p.time.accuracy)
                                : none;
    const double stable_dt  = c.collision_time / (auto_stability_margin * dem::min_steps_per_contact);
    c.auto_dt               = std::min(answer_dt, stable_dt);
    c.auto_limit            = answer_dt < stable_dt ? "answer" : "stability";
    c.dt                    = c.automatic ? std::min(c.auto_dt, largest_step) : p.time.dt;
    if (c.automatic && largest_step < c.auto_dt)
      c.auto_limit = "structure";
    c.steps_per_contact              = c.collision_time / c.dt;
    c.predicted_error                = dem::predicted_impact_error(p.material, c.steps_per_contact);
    c.typical_steps_per_contact      = typical_tc / c.dt;
    c.predicted_typical_impact_error = dem::predicted_impact_error(p.material, c.typical_steps_per_contact);
    c.predicted_answer_error         = predicted_answer_error(p.material, answer, n, c.typical_steps_per_contact);
    if (c.steps_per_contact < dem::min_steps_per_contact)
    {
      std::ostringstream msg;
      msg << "time/dt = " << c.dt << ": resolves the fastest contact this scene can produce (" << c.impact_speed
          << " m/s; elastic Hertz contact " << c.collision_time << " s) in " << c.steps_per_contact
          << " steps, fewer than " << dem::min_steps_per_contact << " (time/dt = auto picks " << c.auto_dt
          << " s)";
      throw UsageError(msg.str());
    }
    return c;
  }

  StepChoice step_without_contacts(const CaseParameters& p)
  {
    StepChoice c;
    c.automatic = p.time.dt_auto;
    c.dt        = p.time.dt_auto ? scene_defaults::time_step : p.time.dt;
    return c;
  }

  double fall_gap(const CaseParameters& p, const dem::Particles& fill)
  {
    double d = p.cavity.height;
    for (const double r : fill.radius)
      d = std::min(d, 2.0 * r);
    return std::max(0.0, p.cavity.height - d);
  }

  void warn_if_coarse(const StepChoice& c, const CaseParameters& p)
  {
    if (!c.has_contacts || c.predicted_answer_error <= p.time.accuracy)
      return;
    std::cerr << "pdamp: warning: time/dt = " << c.dt << " s resolves the typical impact of this scene ("
              << c.typical_impact_speed << " m/s) in " << c.typical_steps_per_contact << " steps: predicted error of the "
              << answer_name(c.answer) << " " << 100.0 * c.predicted_answer_error << " %, above time/accuracy = "
              << 100.0 * p.time.accuracy << " % (time/dt = auto picks " << c.auto_dt << " s)\n";
  }

  void warn_if_under_resolved(const std::uint64_t n_fast_closings, const double dt, const bool quiet)
  {
    if (n_fast_closings == 0 || quiet)
      return;
    std::cerr << "pdamp: warning: " << n_fast_closings << " contacts closed faster than time/dt = " << dt
              << " s resolves (fewer than " << dem::warn_steps_per_contact
              << " steps by their elastic Hertz time): reduce time/dt, or time/dt = auto\n";
  }
} // namespace pdamp::coupling
