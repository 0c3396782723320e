#include "dem/contact_kinematics.h"

#include <cmath>

namespace pdamp::dem
{
  double hertz_max_overlap(double E_star, double R_star, double m_star, double speed)
  {
    // Energy balance 1/2 m* v^2 = 8/15 E* sqrt(R*) alpha_max^(5/2) (Johnson 1985, sec. 11.4).
    return std::pow(15.0 * m_star * speed * speed / (16.0 * E_star * std::sqrt(R_star)), 0.4);
  }

  double hertz_contact_time(double E_star, double R_star, double m_star, double speed)
  {
    // int_0^1 (1 - x^(5/2))^(-1/2) dx = (2/5) B(2/5, 1/2) = 1.4716...
    const double integral =
      0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
    return 2.0 * hertz_max_overlap(E_star, R_star, m_star, speed) / speed * integral;
  }
} // namespace pdamp::dem
