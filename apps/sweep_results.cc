#include "apps/sweep_results.h"

#include "apps/point_summary.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace pdamp
{
  namespace
  {
    // The numbers of a PointResult in a fixed order; slot 0 is 1, a mark that the numbers are a
    // packed point.
    constexpr std::size_t n_energy_fields = 8;
    constexpr std::size_t n_head          = 18; // slots before the energies
    constexpr std::size_t n_fields        = n_head + 2 * n_energy_fields;

    void pack_energies(const coupling::CoupledEnergies& e, double* out)
    {
      const double v[n_energy_fields] = {e.drive_work,         e.structure_stored,       e.particles_stored,
                                         e.structural_damping, e.dissipated_normal,      e.dissipated_friction_pp,
                                         e.dissipated_friction_pw, e.coupling_mismatch};
      std::copy(v, v + n_energy_fields, out);
    }

    coupling::CoupledEnergies unpack_energies(const double* in)
    {
      coupling::CoupledEnergies e;
      e.drive_work             = in[0];
      e.structure_stored       = in[1];
      e.particles_stored       = in[2];
      e.structural_damping     = in[3];
      e.dissipated_normal      = in[4];
      e.dissipated_friction_pp = in[5];
      e.dissipated_friction_pw = in[6];
      e.coupling_mismatch      = in[7];
      return e;
    }

    void pack(const coupling::PointResult& r, double* out)
    {
      const double v[n_head] = {1.0,
                            r.frequency_hz,
                            r.tip_amplitude_m,
                            r.tip_phase_rad,
                            r.tip_amplitude_accel_m,
                            r.converged ? 1.0 : 0.0,
                            r.simulated_time_s,
                            static_cast<double>(r.steps), // exact below 2^53
                            r.wall_time_s,
                            static_cast<double>(r.substeps),
                            r.tip_amplitude_stderr_m,
                            static_cast<double>(r.n_batches),
                            static_cast<double>(r.batch_cycles),
                            r.averaged_time_s,
                            r.settle_time_s,
                            r.settle_kinetic_energy_j,
                            static_cast<double>(r.start),
                            0.0};
      std::copy(v, v + n_head, out);
      pack_energies(r.per_cycle, out + n_head);
      pack_energies(r.total, out + n_head + n_energy_fields);
    }

    coupling::PointResult unpack(const double* in)
    {
      coupling::PointResult r;
      r.frequency_hz          = in[1];
      r.tip_amplitude_m       = in[2];
      r.tip_phase_rad         = in[3];
      r.tip_amplitude_accel_m = in[4];
      r.converged             = in[5] > 0.5;
      r.simulated_time_s      = in[6];
      r.steps                 = static_cast<std::uint64_t>(in[7]);
      r.wall_time_s           = in[8];
      r.substeps              = static_cast<unsigned int>(in[9]);
      r.tip_amplitude_stderr_m  = in[10];
      r.n_batches               = static_cast<unsigned int>(in[11]);
      r.batch_cycles            = static_cast<unsigned int>(in[12]);
      r.averaged_time_s         = in[13];
      r.settle_time_s           = in[14];
      r.settle_kinetic_energy_j = in[15];
      r.start                   = static_cast<coupling::PointStart>(static_cast<int>(in[16]));
      r.per_cycle             = unpack_energies(in + n_head);
      r.total                 = unpack_energies(in + n_head + n_energy_fields);
      return r;
    }

    /// The finished points as columns, in plan order: what write() and summary() report.
    struct Columns
    {
      std::vector<double> freq, amp, stderr_amp, phase, accel, sim, averaged, wall, steps, dis_s, dis_n, dis_pp, dis_pw,
        residual, work, settle_time, settle_kinetic;
      std::vector<int> converged, direction, branch, n_batches;
    };

    Columns gather(const std::vector<coupling::SweepPoint>& plan,
                   const std::vector<std::optional<coupling::PointResult>>& done)
    {
      Columns c;
      for (std::size_t k = 0; k < plan.size(); ++k)
      {
        if (!done[k])
          continue;
        const auto& r = *done[k];
        c.freq.push_back(r.frequency_hz);
        c.amp.push_back(r.tip_amplitude_m);
        c.stderr_amp.push_back(r.tip_amplitude_stderr_m);
        c.n_batches.push_back(static_cast<int>(r.n_batches));
        c.averaged.push_back(r.averaged_time_s);
        c.settle_time.push_back(r.settle_time_s);
        c.settle_kinetic.push_back(r.settle_kinetic_energy_j);
        c.phase.push_back(r.tip_phase_rad);
        c.accel.push_back(r.tip_amplitude_accel_m);
        c.sim.push_back(r.simulated_time_s);
        c.wall.push_back(r.wall_time_s);
        c.steps.push_back(static_cast<double>(r.steps));
        c.dis_s.push_back(r.per_cycle.structural_damping);
        c.dis_n.push_back(r.per_cycle.dissipated_normal);
        c.dis_pp.push_back(r.per_cycle.dissipated_friction_pp);
        c.dis_pw.push_back(r.per_cycle.dissipated_friction_pw);
        c.residual.push_back(r.total.residual());
        c.work.push_back(r.total.drive_work);
        c.converged.push_back(r.converged ? 1 : 0);
        c.direction.push_back(plan[k].direction);
        c.branch.push_back(static_cast<int>(plan[k].branch));
      }
      return c;
    }

    std::vector<double> as_doubles(const std::vector<int>& v) { return {v.begin(), v.end()}; }
  } // namespace

  SweepResults::SweepResults(std::vector<coupling::SweepPoint> plan)
    : plan_(std::move(plan))
    , done_(plan_.size())
  {}

  std::size_t SweepResults::n_done() const
  {
    std::size_t n = 0;
    for (const auto& d : done_)
      n += d.has_value();
    return n;
  }

  void SweepResults::set(const std::size_t k, const coupling::PointResult& r) { done_.at(k) = r; }

  std::vector<double> SweepResults::packed(const std::size_t k) const
  {
    const auto& r = done_.at(k);
    if (!r)
      throw std::logic_error("SweepResults::packed: point " + std::to_string(k) + " has not finished");
    std::vector<double> numbers(1 + n_fields);
    numbers[0] = static_cast<double>(k); // exact: a plan is far shorter than 2^53
    pack(*r, &numbers[1]);
    return numbers;
  }

  std::size_t SweepResults::set_packed(const std::vector<double>& numbers)
  {
    if (numbers.size() != 1 + n_fields || numbers[1] != 1.0 || !(numbers[0] >= 0.0) ||
        numbers[0] >= static_cast<double>(plan_.size()))
      throw std::invalid_argument("a packed sweep point of " + std::to_string(numbers.size()) +
                                  " numbers does not fit this sweep's plan");
    const auto k = static_cast<std::size_t>(numbers[0]);
    done_[k]     = unpack(&numbers[1]);
    return k;
  }

  void SweepResults::write(const std::string& path, const RunRecord& record, const std::string& model,
                           const double tip_force) const
  {
    const std::string part = path + ".part";
    {
      ResultsFile   f(part, record);
      const Columns c = gather(plan_, done_);
      f.set_attribute("sweep", "model", model);
      f.set_attribute("sweep", "points_planned", std::to_string(plan_.size()));
      f.set_attribute("sweep", "points_done", std::to_string(c.freq.size()));
      f.write_scalar("sweep/tip_force", tip_force, "N");
      f.write("sweep/frequency", c.freq, "Hz");
      f.write("sweep/tip_amplitude", c.amp, "m");
      f.write("sweep/tip_amplitude_stderr", c.stderr_amp, "m");
      f.write_integers("sweep/n_batches", c.n_batches, "1");
      f.write("sweep/averaged_time", c.averaged, "s");
      f.write("sweep/settle_time", c.settle_time, "s");
      f.write("sweep/settle_kinetic_energy", c.settle_kinetic, "J");
      f.write("sweep/tip_phase", c.phase, "rad");
      f.write("sweep/tip_amplitude_accel", c.accel, "m");
      f.write_integers("sweep/converged", c.converged, "1");
      f.write_integers("sweep/direction", c.direction, "1");
      f.write_integers("sweep/branch", c.branch, "1");
      f.write("sweep/simulated_time", c.sim, "s");
      f.write("sweep/wall_time", c.wall, "s");
      f.write("sweep/steps", c.steps, "1");
      f.write("sweep/dissipated_per_cycle_structural", c.dis_s, "J");
      f.write("sweep/dissipated_per_cycle_normal", c.dis_n, "J");
      f.write("sweep/dissipated_per_cycle_friction_pp", c.dis_pp, "J");
      f.write("sweep/dissipated_per_cycle_friction_pw", c.dis_pw, "J");
      f.write("sweep/energy_residual", c.residual, "J");
      f.write("sweep/drive_work", c.work, "J");
    }
    if (std::rename(part.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename " + part + " to " + path);
  }

  void SweepResults::print_table(std::ostream& out) const
  {
    out << "  frequency [Hz]  dir  tip amplitude [m]  std. error [m]  phase [rad]  accel. amplitude [m]  steady  drive time [s]  wall [s]\n";
    for (std::size_t k = 0; k < plan_.size(); ++k)
    {
      if (!done_[k])
        continue;
      const auto& r = *done_[k];
      char        line[200];
      std::snprintf(line, sizeof line, "  %14.4f  %3s  %17.6e  %14.3e  %11.4f  %20.6e  %6s  %14.3f  %8.2f\n",
                    r.frequency_hz, plan_[k].direction == 0 ? "-" : (plan_[k].direction > 0 ? "up" : "dn"),
                    r.tip_amplitude_m, r.tip_amplitude_stderr_m, r.tip_phase_rad, r.tip_amplitude_accel_m, r.converged ? "yes" : "no", r.simulated_time_s,
                    r.wall_time_s);
      out << line;
    }
  }

  JsonObject SweepResults::summary() const
  {
    const Columns c         = gather(plan_, done_);
    double        peak_f[3] = {0, 0, 0}, peak_a[3] = {-1, -1, -1}; // by direction -1, 0, +1
    for (std::size_t q = 0; q < c.freq.size(); ++q)
    {
      const int d = c.direction[q] + 1;
      if (c.amp[q] > peak_a[d])
      {
        peak_a[d] = c.amp[q];
        peak_f[d] = c.freq[q];
      }
    }
    JsonObject j;
    j.add("points", static_cast<unsigned long long>(c.freq.size()))
      .add("frequency_hz", c.freq)
      .add("tip_amplitude_m", c.amp)
      .add("tip_amplitude_stderr_m", c.stderr_amp)
      .add("n_batches", as_doubles(c.n_batches))
      .add("averaged_time_s", c.averaged)
      .add("tip_phase_rad", c.phase)
      .add("tip_amplitude_accel_m", c.accel)
      .add("converged", as_doubles(c.converged))
      .add("direction", as_doubles(c.direction))
      .add("simulated_time_s", c.sim)
      .add("wall_time_s", c.wall)
      .add("settle_time_s", c.settle_time)
      .add("settle_kinetic_energy_j", c.settle_kinetic);
    // The largest sampled amplitude per direction (the fresh or the increasing branch first).
    for (const int d : {0, 1, -1})
      if (peak_a[d + 1] >= 0.0)
      {
        const std::string suffix = d == 0 ? "" : (d > 0 ? "_up" : "_down");
        j.add("peak_frequency_hz" + suffix, peak_f[d + 1]).add("peak_amplitude_m" + suffix, peak_a[d + 1]);
      }
    return j;
  }
} // namespace pdamp
