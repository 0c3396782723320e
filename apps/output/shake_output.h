#pragma once
/**
 * @file shake_output.h
 * @brief What `pdamp shake` reports (docs/reference/commands.md and export.md): its time series
 * as columns of the results file, the JSON summary, the line on stdout and the summary datasets.
 */
#include "apps/output/json.h"
#include "apps/output/results_file.h"
#include "core/state_archive.h"
#include "coupling/case_parameters.h"
#include "coupling/step_choice.h"
#include "dem/shake.h"

#include <vector>

namespace pdamp
{
  /// The time series, kept as columns for the results file.
  struct ShakeSeries
  {
    std::vector<double> time, z, vz, fx, fy, fz, work_walls, dissipated_normal, dissipated_pp, dissipated_pw,
      kinetic, residual;
    std::vector<int> n_contacts;

    void add(const dem::ShakeSample& s)
    {
      time.push_back(s.time_s);
      z.push_back(s.cavity_z_m);
      vz.push_back(s.cavity_vz_m_s);
      fx.push_back(s.wall_force_n.x());
      fy.push_back(s.wall_force_n.y());
      fz.push_back(s.wall_force_n.z());
      work_walls.push_back(s.ledger.work_walls);
      dissipated_normal.push_back(s.ledger.dissipated_normal);
      dissipated_pp.push_back(s.ledger.dissipated_friction_pp);
      dissipated_pw.push_back(s.ledger.dissipated_friction_pw);
      kinetic.push_back(s.ledger.kinetic_translational + s.ledger.kinetic_rotational);
      residual.push_back(s.ledger.residual());
      n_contacts.push_back(static_cast<int>(s.n_contacts));
    }

    /** @brief Save or restore the samples so far (core/state_archive.h). */
    void checkpoint(StateArchive& a)
    {
      a(time, z, vz, fx, fy, fz, work_walls, dissipated_normal, dissipated_pp, dissipated_pw, kinetic, residual,
        n_contacts);
    }

    void write(ResultsFile& f) const
    {
      f.write("series/time", time, "s");
      f.write("series/cavity_z", z, "m");
      f.write("series/cavity_vz", vz, "m/s");
      f.write("series/wall_force_x", fx, "N");
      f.write("series/wall_force_y", fy, "N");
      f.write("series/wall_force_z", fz, "N");
      f.write("series/work_walls", work_walls, "J");
      f.write("series/dissipated_normal", dissipated_normal, "J");
      f.write("series/dissipated_friction_pp", dissipated_pp, "J");
      f.write("series/dissipated_friction_pw", dissipated_pw, "J");
      f.write("series/kinetic", kinetic, "J");
      f.write("series/energy_residual", residual, "J");
      f.write_integers("series/n_contacts", n_contacts, "1");
    }
  };

  /** @brief The JSON summary: powers by mechanism, wall force, residual, counts and the step. */
  JsonObject shake_summary(const dem::ShakeResult& r, const coupling::StepChoice& step);

  /** @brief One line on stdout. */
  void print_shake(const dem::ShakeResult& r, const coupling::CaseParameters& p);

  /** @brief The summary's datasets (`summary/...`), with units. */
  void write_shake_summary(ResultsFile& results, const dem::ShakeResult& r);
} // namespace pdamp
