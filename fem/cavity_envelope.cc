#include "fem/cavity_envelope.h"

#include "core/constants.h"
#include "core/invalid_parameter.h"

#include <Eigen/LU>

#include <cmath>

namespace pdamp::fem
{
  CavityEnvelope cavity_motion_envelope(const AttachmentReceptance& r, const double frequency, const double force,
                                        const double max_carried_mass, const double lever, const double inertia_per_mass)
  {
    if (!(frequency > 0.0) || !std::isfinite(frequency))
      reject_parameter("drive/frequency", frequency, "must be positive");
    if (!(force >= 0.0) || !(max_carried_mass >= 0.0) || !(lever >= 0.0) || !(inertia_per_mass >= 0.0))
      reject_parameter("cavity envelope", force, "needs a force, carried mass, lever and inertia not negative");
    using Complex      = std::complex<double>;
    using Matrix4c     = Eigen::Matrix<Complex, 4, 4>;
    using Vector4c     = Eigen::Matrix<Complex, 4, 1>;
    const double omega = two_pi * frequency;
    // The carried body's unknowns q = (x, y, z, theta_y): rows and columns 0, 1, 2, 4.
    constexpr int q_of[4] = {0, 1, 2, 4};
    Matrix4c      TD;
    Vector4c      g;
    Eigen::Matrix<Complex, 3, 4> W_rq;
    for (int a = 0; a < 4; ++a)
    {
      const double d = a == 3 ? inertia_per_mass : 1.0;
      g(a)           = r.drive(q_of[a]);
      for (int b = 0; b < 4; ++b)
        TD(a, b) = r.wrench(q_of[a], q_of[b]) * (b == 3 ? inertia_per_mass : 1.0);
      for (int k = 0; k < 3; ++k)
        W_rq(k, a) = r.wrench(3 + k, q_of[a]) * d;
    }
    const Eigen::Matrix<Complex, 3, 1> g_r = r.drive.tail<3>();
    const auto speed = [&](const double mu) {
      const Matrix4c                     a = Matrix4c::Identity() - (omega * omega * mu) * TD;
      const Vector4c                     q = a.partialPivLu().solve(g);
      const Eigen::Matrix<Complex, 3, 1> R = g_r + (omega * omega * mu) * (W_rq * q);
      return omega * force * (q.head<3>().norm() + lever * R.norm());
    };
    constexpr int n = 256;
    int           best = 0;
    double        top  = speed(0.0);
    for (int k = 1; k <= n; ++k)
    {
      const double s = speed(max_carried_mass * k / n);
      if (s > top)
      {
        top  = s;
        best = k;
      }
    }
    // Golden section on the cells beside the best step: the peak is smooth and single there.
    double       lo = max_carried_mass * std::max(0, best - 1) / n, hi = max_carried_mass * std::min(n, best + 1) / n;
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    double       a = hi - phi * (hi - lo), b = lo + phi * (hi - lo), sa = speed(a), sb = speed(b);
    for (int it = 0; it < 60 && hi - lo > 1e-12 * (max_carried_mass + 1e-30); ++it)
    {
      if (sa > sb)
      {
        hi = b;
        b  = a;
        sb = sa;
        a  = hi - phi * (hi - lo);
        sa = speed(a);
      }
      else
      {
        lo = a;
        a  = b;
        sa = sb;
        b  = lo + phi * (hi - lo);
        sb = speed(b);
      }
    }
    CavityEnvelope e;
    e.carried_mass = max_carried_mass * best / n;
    e.speed        = top;
    for (const auto& [mu, s] : {std::pair<double, double>{a, sa}, std::pair<double, double>{b, sb}})
      if (s > e.speed)
      {
        e.speed        = s;
        e.carried_mass = mu;
      }
    e.amplitude = e.speed / omega;
    return e;
  }
} // namespace pdamp::fem
