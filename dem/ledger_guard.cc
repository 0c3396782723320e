#include "dem/ledger_guard.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace pdamp::dem
{
  double relative_ledger_error(const double error, const double turnover)
  {
    if (!std::isfinite(error) || !std::isfinite(turnover))
      return std::numeric_limits<double>::infinity();
    if (error == 0.0)
      return 0.0;
    return turnover > 0.0 ? std::abs(error) / turnover : std::numeric_limits<double>::infinity();
  }

  double turnover(const EnergyLedger& l)
  {
    return std::abs(l.work_walls) + std::abs(l.mechanical() - l.initial_mechanical) + std::abs(l.dissipated());
  }

  void check_ledger(const EnergyLedger& l, const double time_s)
  {
    // What velocity Verlet may leave besides round-off is its end terms (energy_ledger.h);
    // twice them is allowed on top of the tolerance.
    const double error    = l.residual();
    const double excess   = std::abs(error) <= 2.0 * l.verlet_end_terms ? 0.0 : std::abs(error) - 2.0 * l.verlet_end_terms;
    const double relative = relative_ledger_error(std::isfinite(error) ? excess : error, turnover(l));
    if (relative <= ledger_tolerance)
      return;
    std::ostringstream why;
    why << "energy ledger at t = " << time_s << " s: residual " << error << " J, beyond twice the integrator's end terms ("
        << l.verlet_end_terms << " J) by " << relative << " of the " << turnover(l)
        << " J the particles turned over (limit " << ledger_tolerance << "): the run went unstable (reduce time/dt)";
    throw std::runtime_error(why.str());
  }

  DissipationMark dissipation_mark(const EnergyLedger& l, const double time_s)
  {
    return {l.dissipated_normal, l.dissipated_friction_pp, l.dissipated_friction_pw, l.verlet_end_terms, time_s};
  }

  void check_dissipation(const EnergyLedger& now, const DissipationMark& before, const double time_s)
  {
    const double allowed = 2.0 * (before.end_terms + now.verlet_end_terms) + ledger_tolerance * turnover(now);
    struct Mechanism
    {
      const char* name;
      double      then, now;
    };
    for (const Mechanism& m : {Mechanism{"normal", before.normal, now.dissipated_normal},
                               Mechanism{"friction particle-particle", before.friction_pp, now.dissipated_friction_pp},
                               Mechanism{"friction particle-wall", before.friction_pw, now.dissipated_friction_pw}})
    {
      const double fell = m.then - m.now;
      if (fell <= allowed) // a NaN anywhere fails
        continue;
      std::ostringstream why;
      why << "energy ledger at t = " << time_s << " s: " << m.name << " dissipation fell by " << fell << " J since t = "
          << before.time_s << " s (allowed " << allowed << " J: twice the integrator's end terms and "
          << ledger_tolerance << " of the " << turnover(now)
          << " J the particles turned over): the contact law created energy (reduce time/dt)";
      throw std::runtime_error(why.str());
    }
  }
} // namespace pdamp::dem
