#include "coupling/start_reach.h"

#include "core/constants.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pdamp::coupling
{
  double drive_step_reach(const std::complex<double> a_from, const double f_from, const std::complex<double> a_to,
                          const double f_to, const double f_n)
  {
    if (!(f_from > 0.0) || !(f_to > 0.0) || !(f_n > 0.0))
      throw std::invalid_argument("drive_step_reach: frequencies must be positive, got " + std::to_string(f_from) +
                                  ", " + std::to_string(f_to) + ", " + std::to_string(f_n) + " Hz");
    const double w_from = two_pi * f_from, w_to = two_pi * f_to, w_n = two_pi * f_n;
    const std::complex<double> i(0.0, 1.0);
    // Displacement and velocity phasors, x = -a / omega^2 and v = i omega x, and what the start
    // leaves of each: the state it starts from less the steady state it goes to.
    const std::complex<double> dx = -a_from / (w_from * w_from) + a_to / (w_to * w_to);
    const std::complex<double> dv = -i * a_from / w_from + i * a_to / w_to;
    // At a switch at drive phase theta, x0 = Re(dx e^{i theta}) = (Re dx, -Im dx) . (cos, sin),
    // and v0 / omega_n likewise: the largest x0^2 + (v0 / omega_n)^2 over theta is the larger
    // eigenvalue of p p^T + q q^T with p, q those two vectors.
    const double px = dx.real(), py = -dx.imag();
    const double qx = dv.real() / w_n, qy = -dv.imag() / w_n;
    const double m11 = px * px + qx * qx, m22 = py * py + qy * qy, m12 = px * py + qx * qy;
    const double largest = 0.5 * (m11 + m22) + std::sqrt(0.25 * (m11 - m22) * (m11 - m22) + m12 * m12);
    return std::abs(a_to) + w_n * w_n * std::sqrt(largest);
  }
} // namespace pdamp::coupling
