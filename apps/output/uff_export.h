#pragma once
/**
 * @file uff_export.h
 * @brief `--uff FILE.uff` of `modes`, `sweep` and `run`: pdamp's results as Universal File
 * Format datasets (apps/output/uff.h), SI units (dataset 164 first in every file).
 *
 * Nodes (dataset 2411, global frame of fem/structure.h: x along the beam from the root, z up):
 * 1 .. N+1 the beam's nodes on the neutral axis (root = 1; EB models), 1001 the cavity's inside
 * centre (every model; the lumped model has only this node). Directions: 3 = +Z.
 * - `modes`: one dataset 55 per mode, 6 values per node (translations x, y, z; rotations about
 *   x, y, z, the y rotation being -dw/dx), the shape scaled to unit cavity z displacement, so
 *   that the modal mass field is the `modal_masses_kg` of `--json` (a mode whose cavity z
 *   vanishes is written mass-normalised with modal mass 1); viscous damping ratio = the
 *   model's modal ratio.
 * - `sweep` and `predict`: node 1001 and, per sweep direction (fresh, up, down), one dataset 58 of function
 *   type 4 (FRF): the tip receptance H = (tip amplitude / F) exp(i tip phase) [m/N] over the
 *   finished points (ascending frequency, uneven abscissa), response 1001 +Z, reference 1001
 *   +Z (F is the tip-equivalent drive amplitude, docs/design.md section 1). `predict` writes an
 *   up and a down dataset, each over the frequencies where its branch has a stable response.
 * - `run`: node 1001 and three datasets 58 of function type 1 (time response), even abscissa
 *   (the samples of apps/output/run_series.h): tip displacement [m], tip acceleration [m/s^2], drive
 *   force [N].
 */
#include "apps/output/run_series.h"
#include "apps/output/sweep_results.h"
#include "fem/structure_factory.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace CLI
{
  class App;
}

namespace pdamp
{
  /** @brief The UFF node label of the cavity's inside centre. */
  constexpr int uff_cavity_node = 1001;

  /**
   * @brief Register `--uff FILE.uff` on a subcommand; a path whose folder does not exist or
   * cannot be written is refused at parse time (exit 2, naming --uff and the path).
   */
  void add_uff_option(CLI::App& command, std::string& path);

  /** @brief Nodes and one dataset 55 per mode (throws UsageError when the file cannot be written). */
  void write_modes_uff(const std::string& path, const fem::ModesReport& report);

  /** @brief One frequency response: tip amplitude [m] and phase [rad] against frequency [Hz], ascending. */
  struct FrfCurve
  {
    std::string         name; ///< which curve, e.g. "up sweep"
    std::vector<double> frequency, amplitude, phase;
  };

  /**
   * @brief One dataset 58 (FRF, function type 4) per curve, H = (amplitude / F) exp(i phase),
   * response and reference node 1001 +Z; nothing when path is empty or there is no curve.
   * @param[in] source what computed the curves ("sweep", "predict"), in each dataset's title
   */
  void write_frf_uff(const std::string& path, const std::vector<FrfCurve>& curves, const std::string& source,
                     double tip_force, const Eigen::Vector3d& cavity_rest, const std::string& model);

  /**
   * @brief The sweep's FRFs (write_frf_uff()); nothing when path is empty or no point finished.
   * @param[in] tip_force   the drive's tip-equivalent force amplitude F [N]
   * @param[in] cavity_rest the cavity's inside centre with the structure at rest [m]
   */
  void write_sweep_uff(const std::string& path, const SweepResults& results, double tip_force,
                       const Eigen::Vector3d& cavity_rest, const std::string& model);

  /** @brief The run's time series (tip position at rest: `tip_rest` [m]). */
  void write_run_uff(const std::string& path, const RunSeries& series, const Eigen::Vector3d& tip_rest,
                     const std::string& model, double frequency);
} // namespace pdamp
