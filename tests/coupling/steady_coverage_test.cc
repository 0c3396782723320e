// The stopping rule's error bars cover the truth (fem/steady_state.h with the window of
// coupling/transient_window.h): synthetic tip signals with a known long-run amplitude, at the
// damped cases' settings (2 % tolerance, 10-cycle batches, 1-15 s), many runs each.
#include "core/constants.h"
#include "coupling/transient_window.h"
#include "fem/steady_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <string>

using namespace pdamp;

namespace
{
  // The paper's beam at zeta = 0.2 %: decay time 1 / (zeta omega_n) = 2.12 s; natural frequency
  // between the loaded (37.54 Hz) and the empty (38.06 Hz) structure.
  constexpr double f_loaded = 37.54, f_empty = 38.06;
  const double     tau      = 1.0 / (2e-3 * two_pi * f_loaded);

  struct Random
  {
    std::uint64_t state;
    double        uniform()
    {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<double>(state >> 11) * 0x1.0p-53;
    }
    double gaussian() { return std::sqrt(-2.0 * std::log(1.0 - uniform())) * std::cos(two_pi * uniform()); }
  };

  /** A signal x(t) = A(t) sin(2 pi f t + 0.3) + transient + resonant fluctuation; truth 1. */
  struct Scenario
  {
    std::string name;
    double      f;
    double      noise = 0.0, rho = 0.0;        ///< AR(1) cycle-to-cycle amplitude noise
    double      beat = 0.0, beat_f = 0.0;      ///< start transient at beat_f decaying with tau
    double      modulation = 0.0, period = 0.0; ///< slow sinusoidal modulation of A
    double      tail = 0.0;                    ///< relaxation 0.75 e^(-t/0.3 s) + tail e^(-t/tau) of A
    double      resonant = 0.0, detuning = 0.0; ///< narrow-band fluctuation: a complex AR(1) with memory tau
  };

  struct Coverage
  {
    int    covered = 0, converged = 0, runs = 0;
    double time    = 0.0;
  };

  Coverage run(const Scenario& s, const int runs)
  {
    Coverage c;
    for (int r = 0; r < runs; ++r)
    {
      Random            g{12345u + 7919u * static_cast<std::uint64_t>(r)};
      fem::SteadyOptions o;
      o.batch_cycles = 10;
      o.tolerance    = 0.02;
      o.min_time     = 1.0;
      o.max_time     = 15.0;
      o.min_window   = coupling::averaging_window({tau, f_loaded, f_empty}, s.f);
      o.decay_time   = tau;
      fem::SteadyStateDetector d(s.f, o);
      const double            psi = two_pi * g.uniform(), chi = two_pi * g.uniform();
      const std::complex<double> pole = std::exp(std::complex<double>(-1.0 / tau, two_pi * s.detuning) / s.f);
      const double               kick = s.resonant * std::sqrt((1.0 - std::norm(pole)) / 2.0);
      std::complex<double>       z    = 0.0;
      double                     a = 0.0, t = 0.0;
      const double               h = 1.0 / (50.0 * s.f);
      for (long k = 0, cycle = -1;; ++k)
      {
        t              = static_cast<double>(k) * h;
        const long now = static_cast<long>(std::floor(t * s.f));
        if (now != cycle)
        {
          a     = s.rho * a + std::sqrt(1.0 - s.rho * s.rho) * s.noise * g.gaussian();
          z     = pole * z + kick * std::complex<double>(g.gaussian(), g.gaussian());
          cycle = now;
        }
        double A = 1.0 + a;
        if (s.period > 0.0)
          A *= 1.0 + s.modulation * std::sin(two_pi * t / s.period + chi);
        if (s.tail > 0.0)
          A *= 1.0 + 0.75 * std::exp(-t / 0.3) + s.tail * std::exp(-t / tau);
        const double x = A * std::sin(two_pi * s.f * t + 0.3) + s.beat * std::exp(-t / tau) * std::sin(two_pi * s.beat_f * t + psi) +
                         z.real() * std::sin(two_pi * s.f * t) + z.imag() * std::cos(two_pi * s.f * t);
        if (d.add(t, x))
          break;
      }
      const fem::SteadyEstimate e = d.estimate();
      c.covered += std::abs(e.amplitude - 1.0) <= 2.0 * e.amplitude_stderr;
      c.converged += d.converged();
      c.time += t;
      ++c.runs;
    }
    return c;
  }
} // namespace

// The scenarios that defeat a simpler stopping rule (beats, modulation, relaxation), and the fluctuation a resonant
// structure carries: +-2 reported standard errors cover the true amplitude in at least 90 % of
// 60 runs (the binomial spread of 60 runs at 95 % is +-2.8 %: a rule covering 90 % passes with
// probability ~0.9 at 84 %, so 84 % is the line a 90 % rule must clear). Measured with 200 runs
// (docs/point_convergence/README.md): 88.5-100 %, the lowest for the resonant fluctuation
// without detuning (the drive at the free response's frequency), the case the spectral estimate
// with the structure's memory was made for (batch means alone: 77 %).
TEST(SteadyCoverage, ErrorBarsCoverTheTruth)
{
  const Scenario scenarios[] = {
    {"AR(1) amplitude noise 1 %, rho 0.95", 37.5, 0.01, 0.95},
    {"start transient beating at 36.0 Hz", 36.0, 0.01, 0.8, 1.0, f_empty},
    {"start transient beating at 37.3 Hz", 37.3, 0.01, 0.8, 1.0, f_loaded},
    {"27 % transient detuned 0.05 Hz", 37.49, 0.003, 0.8, 0.27, f_loaded},
    {"5 % modulation of 3 s", 37.5, 0.01, 0.8, 0.0, 0.0, 0.05, 3.0},
    {"relaxation with a 1 % tail of tau", 37.5, 0.003, 0.8, 0.0, 0.0, 0.0, 0.0, 0.01},
    {"resonant fluctuation, no detuning", 37.54, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0023, 0.0},
    {"resonant fluctuation, detuned 0.2 Hz", 37.54, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0023, 0.2},
    {"resonant fluctuation, detuned 0.5 Hz", 37.54, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0023, 0.5},
  };
  for (const Scenario& s : scenarios)
  {
    const Coverage c = run(s, 200);
    std::printf("%-40s covered %3d of %d, converged %3d, mean stop %.2f s\n", s.name.c_str(), c.covered, c.runs, c.converged, c.time / c.runs);
    EXPECT_GE(c.covered, static_cast<int>(0.90 * c.runs))
      << s.name << ": " << c.covered << " of " << c.runs << " covered, " << c.converged << " converged, mean stop "
      << c.time / c.runs << " s";
  }
}
