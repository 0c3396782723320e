#include "dem/shake.h"

#include "dem/contact_kinematics.h"
#include "dem/contact_law_registry.h"
#include "dem/settle.h"
#include "dem/thrown_start.h"

#include <chrono>
#include <cmath>
#include <complex>
#include <ctime>
#include <iterator>
#include <limits>
#include <vector>

namespace pdamp::dem
{
  pdamp::CavityMotion shake_motion(const ShakeParameters& s, double t)
  {
    pdamp::CavityMotion m;
    if (t <= 0.0)
      return m;
    const double w = 2.0 * pi * s.frequency;
    if (s.form == ShakeForm::sin)
    {
      m.position_world.z() = s.amplitude * std::sin(w * t);
      m.velocity_world.z() = s.amplitude * w * std::cos(w * t);
    }
    else
    {
      m.position_world.z() = s.amplitude * (1.0 - std::cos(w * t));
      m.velocity_world.z() = s.amplitude * w * std::sin(w * t);
    }
    return m;
  }

  ShakeResult run_shake(const ShakeSetup& setup, Particles particles)
  {
    setup.shake.validate();
    StepperSetup ss = setup.stepper;
    ss.motion       = pdamp::CavityMotion{};
    if (setup.settled != nullptr && setup.settled->dt() != ss.dt)
      throw std::invalid_argument("run_shake: a settled fill stepped at " + std::to_string(setup.settled->dt()) +
                                  " s, not the shake's " + std::to_string(ss.dt) + " s");
    std::unique_ptr<DemStepper> stepper =
      setup.settled != nullptr ? setup.settled->clone() : make_stepper(std::move(particles), ss);
    const std::uint32_t n_particles = stepper->view().size();
    const double        fill_mass   = stepper->view().total_mass();
    const double dt = ss.dt;
    const auto n_settle = setup.settled != nullptr ? std::uint64_t{0}
                                                   : static_cast<std::uint64_t>(std::llround(setup.settle_s / dt));
    const auto n_shake  = static_cast<std::uint64_t>(std::llround(setup.shake.duration / dt));
    const auto n_window = static_cast<std::uint64_t>(std::llround(setup.shake.window / dt));
    const std::uint64_t n_total  = n_settle + n_shake;
    const std::uint64_t window_k = n_total - n_window; // step count where the window opens
    const std::uint64_t sample_every =
      setup.sample_interval_s > 0.0
        ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(setup.sample_interval_s / dt)))
        : 0;
    const std::uint64_t progress_every = std::max<std::uint64_t>(1, n_total / 100);

    auto sample = [&](std::uint64_t k) {
      const double t = static_cast<double>(k) * dt - static_cast<double>(n_settle) * dt;
      const pdamp::CavityMotion& m = stepper->cavity().motion();
      setup.on_sample({t, m.position_world.z(), m.velocity_world.z(), stepper->wrench().force_world,
                       stepper->ledger(), stepper->n_touching_pairs() + stepper->n_touching_walls(),
                       &stepper->particles(), &stepper->cavity()});
    };

    EnergyLedger at_window = stepper->ledger();
    double       f2_sum    = 0.0;
    // The whole drive cycles inside the window (ShakeCycle). Step k covers (t_k - dt, t_k] of
    // shaking time and belongs to the cycle holding its middle; its force is the one at t_k.
    const double f      = setup.shake.frequency;
    const double omega  = 2.0 * pi * f;
    const double t_open = (static_cast<double>(window_k) - static_cast<double>(n_settle)) * dt;
    const double t_end  = static_cast<double>(n_shake) * dt;
    const auto   first_cycle = static_cast<std::int64_t>(std::ceil(t_open * f - 1e-9));
    const auto   end_cycle   = static_cast<std::int64_t>(std::floor(t_end * f + 1e-9)); // one past the last
    const double weight      = -fill_mass * ss.options.gravity_world.z(); // the walls' static force on the fill, up [N]
    std::vector<double>  cycles; // per cycle: F1 (re, im), a1 (re, im), the three dissipations, walls' work, mechanical change, regime (4)
    constexpr std::size_t per_cycle = 13;
    // The regime of the cycle being summed: steps with a sphere on the floor, on the lid, the
    // lid's arrivals, the first lift-off; and whether floor and lid were touched after the step before.
    double n_steps_in = 0.0, n_floor = 0.0, n_lid = 0.0, lid_arrivals = 0.0;
    double lift_off     = std::numeric_limits<double>::quiet_NaN();
    // The lift-off phase is the motion's own: theta with z = z0 + A sin(theta), so that it
    // means the same for both forms (1 - cos(w t) = 1 + sin(w t - pi / 2)).
    const double phase_of_sine = setup.shake.form == ShakeForm::sin ? 0.0 : 0.5 * pi;
    bool   on_floor     = true, on_lid = false;
    const double half_h = 0.5 * ss.inside_size.z();
    std::complex<double> force_sum, accel_sum;
    EnergyLedger         at_cycle; // the ledger where the cycle being summed began
    const auto cycle_of = [&](const std::uint64_t k) {
      const double t_mid = (static_cast<double>(k) - static_cast<double>(n_settle) - 0.5) * dt;
      return static_cast<std::int64_t>(std::floor(t_mid * f));
    };
    const auto recorded_cycles = [&] {
      std::vector<ShakeCycle> out;
      for (std::size_t c = 0; c + per_cycle <= cycles.size(); c += per_cycle)
        out.push_back({{cycles[c], cycles[c + 1]}, {cycles[c + 2], cycles[c + 3]}, cycles[c + 4], cycles[c + 5],
                       cycles[c + 6], cycles[c + 7], cycles[c + 8], cycles[c + 9], cycles[c + 10], cycles[c + 11],
                       cycles[c + 12]});
      return out;
    };
    bool       enough      = false; // setup.enough_cycles said so: the shake ends after this step
    const auto close_cycle = [&] {
      const EnergyLedger now   = stepper->ledger();
      const double       to    = 2.0 * f; // 2 / T
      const double       row[] = {to * force_sum.real(), to * force_sum.imag(), to * accel_sum.real(), to * accel_sum.imag(),
                                  now.dissipated_normal - at_cycle.dissipated_normal,
                                  now.dissipated_friction_pp - at_cycle.dissipated_friction_pp,
                                  now.dissipated_friction_pw - at_cycle.dissipated_friction_pw,
                                  now.work_walls - at_cycle.work_walls, now.mechanical() - at_cycle.mechanical(),
                                  n_floor / n_steps_in, n_lid / n_steps_in, lid_arrivals, lift_off};
      cycles.insert(cycles.end(), std::begin(row), std::end(row));
      at_cycle  = now;
      force_sum = accel_sum = 0.0;
      n_steps_in = n_floor = n_lid = lid_arrivals = 0.0;
      lift_off   = std::numeric_limits<double>::quiet_NaN();
      enough     = setup.enough_cycles && setup.enough_cycles(recorded_cycles());
    };
    // After step k: its share of its cycle's harmonics, the cycle closed after its last step;
    // the first cycle's ledger taken after the step before it.
    const auto add_to_cycle = [&](const std::uint64_t k) {
      const std::int64_t c = cycle_of(k), next = cycle_of(k + 1);
      if (next == first_cycle && c != first_cycle)
        at_cycle = stepper->ledger();
      // Floor and lid: the spheres' heights in the cavity (it translates only), from the
      // window's opening on, so that the first measured step knows the step before.
      const ParticleView v     = stepper->view();
      const double       z_cav = stepper->cavity().motion().position_world.z();
      bool               floor_ = false, lid = false;
      for (std::uint32_t i = 0; i < v.size(); ++i)
      {
        const double z = v.position_world[i].z() - z_cav;
        floor_         = floor_ || z - v.radius[i] <= -half_h;
        lid            = lid || z + v.radius[i] >= half_h;
      }
      const bool was_on_floor = on_floor, was_on_lid = on_lid;
      on_floor                = floor_;
      on_lid                  = lid;
      if (c < first_cycle || c >= end_cycle)
        return;
      const double               t   = (static_cast<double>(k) - static_cast<double>(n_settle)) * dt;
      // One sine and cosine per step: exp(-i w t) gives the cavity's acceleration too.
      const std::complex<double> unit = std::polar(1.0, -omega * t);
      const double               aw2  = setup.shake.amplitude * omega * omega;
      const double               a_z  = setup.shake.form == ShakeForm::sin ? aw2 * unit.imag() : aw2 * unit.real();
      force_sum += (-stepper->wrench().force_world.z() - weight) * dt * unit;
      accel_sum += a_z * dt * unit;
      n_steps_in += 1.0;
      n_floor += floor_ ? 1.0 : 0.0;
      n_lid += lid ? 1.0 : 0.0;
      lid_arrivals += lid && !was_on_lid ? 1.0 : 0.0;
      if (was_on_floor && !floor_ && std::isnan(lift_off))
        lift_off = std::fmod(omega * t - phase_of_sine + 2.0 * pi, 2.0 * pi);
      if (next != c)
        close_cycle();
    };
    // What follows every step k (1-based, settling included): the window's opening ledger, the
    // wall-force sum inside the window, samples and progress.
    auto after_step = [&](const std::uint64_t k) {
      if (k > window_k)
        f2_sum += stepper->wrench().force_world.z() * stepper->wrench().force_world.z();
      if (setup.record_cycles && k >= window_k)
        add_to_cycle(k);
      if (k == window_k)
        at_window = stepper->ledger();
      if (sample_every && setup.on_sample && k % sample_every == 0)
        sample(k);
      if (setup.on_progress && (k % progress_every == 0 || k == n_total))
        setup.on_progress(static_cast<double>(k) / static_cast<double>(n_total));
    };
    // Contacts are counted on every 100th step: a count walks every candidate row, as long as a
    // step of a gas takes (the mean of a bed's contacts varies slowly).
    double        contacts_sum = 0.0;
    std::uint64_t n_counted    = 0;
    std::uint64_t k_first      = n_settle + 1; // the first shaking step to take
    // Everything the loop below carries from step to step, for checkpoint and restart.
    const auto checkpoint = [&](StateArchive& a) {
      stepper->checkpoint(a);
      double fr = force_sum.real(), fi = force_sum.imag(), ar = accel_sum.real(), ai = accel_sum.imag();
      a(k_first, at_window, f2_sum, contacts_sum, n_counted, cycles, fr, fi, ar, ai, at_cycle, n_steps_in, n_floor, n_lid,
        lid_arrivals, lift_off, on_floor, on_lid);
      force_sum = {fr, fi};
      accel_sum = {ar, ai};
    };
    if (setup.restore != nullptr)
    {
      checkpoint(*setup.restore);
      setup.restore->expect_end();
    }
    else
    {
      if (sample_every && setup.on_sample)
        sample(0);
      // The cavity at rest (shake_motion is the rest pose for t <= 0) while the fill settles.
      SettleOptions settling;
      settling.duration   = setup.settle_s;
      settling.after_step = [&]() { after_step(stepper->n_steps()); };
      if (setup.settled == nullptr)
        settle(*stepper, settling);
      if (setup.thrown)
        stepper->throw_fill(thrown_start_velocity(*stepper));
    }

    // Timing covers the shaking phase only, as LAMMPS' loop time of its shaking run.
    const auto         start     = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    const std::uint64_t k_start = k_first; // this process's first step
    std::uint64_t       k_end   = n_total; // the last step taken
    for (std::uint64_t k = k_first; k <= n_total; ++k)
    {
      stepper->step(shake_motion(setup.shake, (static_cast<double>(k) - static_cast<double>(n_settle)) * dt));
      after_step(k);
      if (enough)
      {
        stepper->check_ledger(stepper->time());
        k_end = k;
        break;
      }
      // The ledger, every 10000 steps (a ledger sums over every sphere and contact) and at the
      // end; a checkpoint may be written there too (never on a contact-counting step, % 100 == 1).
      if ((k - n_settle) % 10000 == 0 || k == n_total)
      {
        stepper->check_ledger(stepper->time());
        if (setup.at_checkpoint && k < n_total)
        {
          k_first = k + 1;
          setup.at_checkpoint(checkpoint);
        }
      }
      if ((k - n_settle) % 100 == 1)
      {
        contacts_sum += static_cast<double>(stepper->n_touching_pairs() + stepper->n_touching_walls());
        ++n_counted;
      }
    }
    const auto         stop     = std::chrono::steady_clock::now();
    const std::clock_t cpu_stop = std::clock();
    const EnergyLedger end = stepper->ledger();

    ShakeResult r{};
    const std::uint64_t n_measured = k_end - window_k; // the window's steps taken
    const double        T          = static_cast<double>(n_measured) * dt;
    r.dissipated_j = end.dissipated() - at_window.dissipated();
    r.power_w      = r.dissipated_j / T;
    r.power_by_mechanism_w = {(end.dissipated_normal - at_window.dissipated_normal) / T,
                              (end.dissipated_friction_pp - at_window.dissipated_friction_pp) / T,
                              (end.dissipated_friction_pw - at_window.dissipated_friction_pw) / T};
    r.input_power_w     = (end.work_walls - at_window.work_walls) / T;
    r.wall_force_rms_n  = std::sqrt(f2_sum / static_cast<double>(std::max<std::uint64_t>(1, n_measured)));
    r.energy_residual_j = end.residual();
    r.n_particles       = n_particles;
    r.steps             = stepper->n_steps();
    // The steps this process took: a restarted run times only its own share.
    const double n_timed = static_cast<double>(std::max<std::uint64_t>(1, k_end + 1 - k_start));
    r.us_per_step = std::chrono::duration<double, std::micro>(stop - start).count() / n_timed;
    r.cpu_us_per_step = 1e6 * static_cast<double>(cpu_stop - cpu_start) / CLOCKS_PER_SEC / n_timed;
    r.n_rebuilds = stepper->n_rebuilds();
    r.n_fast_closings = stepper->n_fast_closings();
    r.largest_closing = stepper->largest_closing_speeds();
    r.mean_contacts = n_counted > 0 ? contacts_sum / static_cast<double>(n_counted) : 0.0;
    r.cycles = recorded_cycles();
    return r;
  }
} // namespace pdamp::dem
