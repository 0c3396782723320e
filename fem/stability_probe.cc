#include "fem/stability_probe.h"

#include "fem/central_difference_structure.h"

#include <cmath>
#include <random>

namespace pdamp::fem
{
  StableStepMeasurement measure_stable_step(CentralDifferenceStructure& s, const unsigned int n_steps,
                                            const double growth, const double resolution)
  {
    StableStepMeasurement m;
    m.computed_s = s.stable_step();
    // A random displacement holds every mode; a fixed seed makes the measurement repeatable.
    std::mt19937_64                  rng(1);
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::VectorXd                  u0(s.n_unknowns());
    for (Eigen::Index i = 0; i < u0.size(); ++i)
      u0[i] = normal(rng);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(u0.size());
    const HarmonicDrive   drive = s.drive_;
    s.set_drive(HarmonicDrive{0.0, drive.frequency});
    s.apply_wrench(CavityWrench{});
    const double bound = growth * u0.norm();

    auto unstable = [&](const double dt) {
      ++m.trials;
      s.set_state(u0, zero);
      s.checked_dt_ = dt; // past the step check on purpose: this is the experiment
      for (unsigned int k = 0; k < n_steps; ++k)
      {
        s.step(dt);
        if (!(s.u_.norm() <= bound))
          return true;
      }
      return false;
    };

    double lo = 0.5 * m.computed_s, hi = 2.0 * m.computed_s;
    while (unstable(lo) && lo > 1e-6 * m.computed_s)
      lo *= 0.5;
    while (!unstable(hi) && hi < 1e6 * m.computed_s)
      hi *= 2.0;
    while (hi - lo > resolution * lo)
    {
      const double mid = 0.5 * (lo + hi);
      (unstable(mid) ? hi : lo) = mid;
    }
    m.measured_s = lo;
    m.unstable_s = hi;

    s.set_state(zero, zero);
    s.checked_dt_ = std::nan("");
    s.set_drive(drive);
    return m;
  }
} // namespace pdamp::fem
