#include "coupling/fill_characterization.h"

#include "core/constants.h"
#include "core/errors.h"
#include "coupling/shaken_cavity.h"
#include "dem/contact_law_registry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

namespace pdamp::coupling
{
  namespace
  {
    constexpr unsigned int n_batches = 8;

    struct MeanAndError
    {
      double mean, stderr_;
    };

    MeanAndError batch_means(const std::vector<double>& values)
    {
      double sum = 0.0;
      for (const double v : values)
        sum += v;
      const double mean = sum / static_cast<double>(values.size());
      double       ss   = 0.0;
      for (const double v : values)
        ss += (v - mean) * (v - mean);
      const double n = static_cast<double>(values.size());
      return {mean, values.size() > 1 ? std::sqrt(ss / (n - 1.0) / n) : std::numeric_limits<double>::quiet_NaN()};
    }
  } // namespace

  double CellEstimate::apparent_mass_magnitude() const { return std::hypot(apparent_mass_re, apparent_mass_im); }

  double CellEstimate::apparent_mass_phase_rad() const { return std::atan2(apparent_mass_im, apparent_mass_re); }

  double CellEstimate::power_identity_gap() const
  {
    return (power_w - first_harmonic_power_w) / std::hypot(power_stderr_w, first_harmonic_power_stderr_w);
  }

  CaseParameters cell_case(const CaseParameters& p, const CharacterizationCell& cell)
  {
    CaseParameters c  = p;
    const double   w  = two_pi * cell.frequency_hz;
    const double   n  = static_cast<double>(p.characterize.ring_in_cycles(cell.frequency_hz) + p.characterize.cycles);
    // From rest: z = A (1 - cos w t) starts with the cavity's velocity zero. A sine starts at
    // velocity A w, which kicks a settled fill off the floor: a single 6.35 mm sphere at
    // Gamma 1.0-1.05 then bounces on an orbit (M*/m 0.5-3.7 - 0.4-1.6i) instead of resting
    // (M*/m = 1), and the 200mV prediction from such a map is 25 % below the coupled sweeps
    // (docs/predict/README.md). The beam rings its cavity up gradually; a fill at rest on a
    // cavity started at rest is the nearer start.
    c.shake.form      = dem::ShakeForm::one_minus_cos;
    c.shake.frequency = cell.frequency_hz;
    c.shake.amplitude = cell.gamma * gravity / (w * w);
    c.shake.duration  = (n + 0.25) / cell.frequency_hz;
    c.shake.window    = (static_cast<double>(p.characterize.cycles) + 0.5) / cell.frequency_hz;
    c.particles.seed  = p.particles.seed + cell.seed;
    return c;
  }

  CellEstimate estimate_cell(const CharacterizationCell& cell, const double fill_mass_kg, const double amplitude_m,
                             const std::vector<dem::ShakeCycle>& cycles)
  {
    if (cycles.size() < n_batches)
      throw std::invalid_argument("estimate_cell: " + std::to_string(cycles.size()) + " cycles, fewer than " +
                                  std::to_string(n_batches) + " batches");
    const double w = two_pi * cell.frequency_hz, T = 1.0 / cell.frequency_hz;
    // Batches of b whole cycles, the last 8 b of them (the earliest left over are the ring-in's).
    const std::size_t b     = cycles.size() / n_batches;
    const std::size_t first = cycles.size() - b * n_batches;
    std::vector<double> re, im, eta, power, harmonic, released, normal, pp, pw, floor, lid, lid_impacts;
    double              lift_sin = 0.0, lift_cos = 0.0; // the lift-off phases as unit vectors
    for (unsigned int q = 0; q < n_batches; ++q)
    {
      std::complex<double> force, accel;
      double               d_normal = 0.0, d_pp = 0.0, d_pw = 0.0, d_mechanical = 0.0;
      double               d_floor = 0.0, d_lid = 0.0, d_lid_impacts = 0.0;
      for (std::size_t c = first + q * b; c < first + (q + 1) * b; ++c)
      {
        force += cycles[c].wall_force_n;
        accel += cycles[c].cavity_accel_m_s2;
        d_normal += cycles[c].dissipated_normal_j;
        d_pp += cycles[c].dissipated_friction_pp_j;
        d_pw += cycles[c].dissipated_friction_pw_j;
        d_mechanical += cycles[c].mechanical_change_j;
        d_floor += cycles[c].floor_contact_fraction;
        d_lid += cycles[c].lid_contact_fraction;
        d_lid_impacts += cycles[c].lid_impacts;
        if (!std::isnan(cycles[c].lift_off_phase_rad))
        {
          lift_sin += std::sin(cycles[c].lift_off_phase_rad);
          lift_cos += std::cos(cycles[c].lift_off_phase_rad);
        }
      }
      const double               n  = static_cast<double>(b);
      const std::complex<double> m  = force / accel / fill_mass_kg;
      const std::complex<double> v1 = accel / n / std::complex<double>(0.0, w);
      re.push_back(m.real());
      im.push_back(m.imag());
      eta.push_back(-m.imag() / m.real());
      normal.push_back(d_normal / (n * T));
      pp.push_back(d_pp / (n * T));
      pw.push_back(d_pw / (n * T));
      power.push_back((d_normal + d_pp + d_pw) / (n * T));
      released.push_back(-d_mechanical / (n * T));
      floor.push_back(d_floor / n);
      lid.push_back(d_lid / n);
      lid_impacts.push_back(d_lid_impacts / n);
      // Over whole cycles only the first harmonic works against the sinusoidal wall velocity.
      harmonic.push_back(0.5 * (force / n * std::conj(v1)).real());
    }
    CellEstimate e;
    e.gamma        = cell.gamma;
    e.frequency_hz = cell.frequency_hz;
    e.thrown       = cell.thrown;
    e.fills        = 1;
    e.fill_mass_kg = fill_mass_kg;
    e.amplitude_m  = amplitude_m;
    e.cycles       = static_cast<unsigned int>(b * n_batches);
    double     unused = 0.0;
    const auto put    = [](const std::vector<double>& v, double& mean, double& error) {
      const MeanAndError m = batch_means(v);
      mean                 = m.mean;
      error                = m.stderr_;
    };
    put(re, e.apparent_mass_re, e.apparent_mass_re_stderr);
    put(im, e.apparent_mass_im, e.apparent_mass_im_stderr);
    put(eta, e.loss_factor, e.loss_factor_stderr);
    put(power, e.power_w, e.power_stderr_w);
    put(harmonic, e.first_harmonic_power_w, e.first_harmonic_power_stderr_w);
    put(released, e.released_power_w, e.released_power_stderr_w);
    put(floor, e.floor_contact_fraction, e.floor_contact_fraction_stderr);
    put(lid, e.lid_contact_fraction, unused);
    put(lid_impacts, e.lid_impacts_per_cycle, unused);
    e.lift_off_phase_rad = lift_sin == 0.0 && lift_cos == 0.0 ? std::numeric_limits<double>::quiet_NaN()
                                                              : std::atan2(lift_sin, lift_cos);
    put(normal, e.power_normal_w, unused);
    put(pp, e.power_friction_pp_w, unused);
    put(pw, e.power_friction_pw_w, unused);
    return e;
  }

  const SettledFills::Settled& SettledFills::of(const CaseParameters& case_of_cell, ShakenCavity& cavity)
  {
    const std::pair<unsigned int, double> key{case_of_cell.particles.seed, cavity.setup.stepper.dt};
    if (const auto found = fills_.find(key); found != fills_.end())
      return found->second;
    const FillSettling rules  = settling_rules(case_of_cell.time);
    dem::StepperSetup at_rest = cavity.setup.stepper;
    at_rest.motion            = CavityMotion{};
    Settled s;
    s.fill   = dem::make_stepper(std::move(cavity.fill), at_rest);
    s.report = settle_fill(CavityMotion{}, *s.fill, rules);
    return fills_.emplace(key, std::move(s)).first->second;
  }

  CellEstimate run_cell(const CaseParameters& p, const CharacterizationCell& cell, SettledFills& settled,
                        const std::function<void()>& at_safe_point)
  {
    const auto           started = std::chrono::steady_clock::now();
    const CaseParameters c       = cell_case(p, cell);
    ShakenCavity         cavity  = assemble_shaken_cavity(c);
    const double         A       = cavity.setup.shake.amplitude;
    const SettledFills::Settled* bed = nullptr;
    try
    {
      bed = &settled.of(c, cavity);
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
    const double mass          = bed->fill->view().total_mass();
    cavity.setup.settled       = bed->fill.get();
    cavity.setup.thrown        = cell.thrown;
    cavity.setup.record_cycles = true;
    // Checked at whole batches of 8 (so that every batch holds as many cycles). The error of
    // 8 batches is itself uncertain by about 1 / sqrt(2 x 7) = 27 %: a cell that stops has a
    // standard error up to about 1.3 x the target, which its reported error shows.
    const double target = p.characterize.target_error;
    if (target > 0.0)
      cavity.setup.enough_cycles = [&](const std::vector<dem::ShakeCycle>& cycles) {
        if (cycles.size() % n_batches != 0 || cycles.size() >= p.characterize.cycles)
          return false;
        const CellEstimate e = estimate_cell(cell, mass, A, cycles);
        return std::hypot(e.apparent_mass_re_stderr, e.apparent_mass_im_stderr) <=
               target * e.apparent_mass_magnitude();
      };
    if (at_safe_point)
      cavity.setup.at_checkpoint = [&](const std::function<void(StateArchive&)>&) { at_safe_point(); };
    dem::ShakeResult r;
    try
    {
      r = dem::run_shake(cavity.setup, std::move(cavity.fill));
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
    catch (const Interrupted&)
    {
      throw;
    }
    catch (const std::runtime_error& e)
    {
      throw RunFailure("characterize: Gamma = " + std::to_string(cell.gamma) + " at " +
                       std::to_string(cell.frequency_hz) + " Hz: " + e.what());
    }
    if (r.cycles.size() > p.characterize.cycles || r.cycles.size() < n_batches ||
        (r.cycles.size() < p.characterize.cycles && r.cycles.size() % n_batches != 0))
      throw std::logic_error("run_cell: " + std::to_string(r.cycles.size()) + " whole cycles measured of " +
                             std::to_string(p.characterize.cycles));
    CellEstimate e            = estimate_cell(cell, mass, A, r.cycles);
    e.settle_time_s           = bed->report.time_s;
    e.settle_kinetic_ratio    = bed->report.kinetic_energy_j / bed->report.kinetic_limit_j;
    e.under_resolved_contacts = r.n_fast_closings;
    e.dt_s                    = cavity.step.dt;
    e.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return e;
  }

  CellEstimate combine_fills(const std::vector<CellEstimate>& fills)
  {
    if (fills.empty())
      throw std::invalid_argument("combine_fills: no fill");
    if (fills.size() == 1)
      return fills.front();
    CellEstimate e = fills.front();
    const double n = static_cast<double>(fills.size());
    e.fills        = static_cast<unsigned int>(fills.size());
    e.under_resolved_contacts = 0;
    e.wall_time_s             = 0.0;
    for (const CellEstimate& f : fills)
    {
      e.settle_kinetic_ratio = std::max(e.settle_kinetic_ratio, f.settle_kinetic_ratio);
      e.under_resolved_contacts += f.under_resolved_contacts;
      e.wall_time_s += f.wall_time_s;
    }
    // Each quantity: the fills' mean; its error the larger of their spread's standard error
    // (different orbits of a chaotic fill) and their own errors combined.
    const auto combine = [&](double CellEstimate::*value, double CellEstimate::*error) {
      double sum = 0.0, own = 0.0;
      for (const CellEstimate& f : fills)
        sum += f.*value;
      const double mean = sum / n;
      double       ss   = 0.0;
      for (const CellEstimate& f : fills)
      {
        ss += (f.*value - mean) * (f.*value - mean);
        if (error != nullptr)
          own += (f.*error) * (f.*error);
      }
      e.*value = mean;
      if (error != nullptr)
        e.*error = std::max(std::sqrt(ss / (n - 1.0) / n), std::sqrt(own) / n);
    };
    combine(&CellEstimate::fill_mass_kg, nullptr);
    combine(&CellEstimate::apparent_mass_re, &CellEstimate::apparent_mass_re_stderr);
    combine(&CellEstimate::apparent_mass_im, &CellEstimate::apparent_mass_im_stderr);
    combine(&CellEstimate::loss_factor, &CellEstimate::loss_factor_stderr);
    combine(&CellEstimate::power_w, &CellEstimate::power_stderr_w);
    combine(&CellEstimate::first_harmonic_power_w, &CellEstimate::first_harmonic_power_stderr_w);
    combine(&CellEstimate::released_power_w, &CellEstimate::released_power_stderr_w);
    combine(&CellEstimate::floor_contact_fraction, &CellEstimate::floor_contact_fraction_stderr);
    combine(&CellEstimate::lid_contact_fraction, nullptr);
    combine(&CellEstimate::lid_impacts_per_cycle, nullptr);
    combine(&CellEstimate::lift_off_phase_rad, nullptr); // the fills' phases are close where they are one regime
    combine(&CellEstimate::power_normal_w, nullptr);
    combine(&CellEstimate::power_friction_pp_w, nullptr);
    combine(&CellEstimate::power_friction_pw_w, nullptr);
    combine(&CellEstimate::settle_time_s, nullptr);
    return e;
  }
} // namespace pdamp::coupling
