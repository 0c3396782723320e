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
} // namespace pdamp::dem
