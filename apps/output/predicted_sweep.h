#pragma once
/**
 * @file predicted_sweep.h
 * @brief `pdamp predict`'s increasing and decreasing curves in the sweep file's layout
 * (apps/output/sweep_results.h), so that what reads a sweep (apps/plot_sweep.py, scripts that
 * compare curves) reads a prediction: `sweep/frequency`, `tip_amplitude`, `tip_amplitude_stderr`,
 * `tip_phase`, `tip_amplitude_accel`, `converged`, `direction`, `start`, `tip_force` and
 * `sweep/peaks/...`, with the group attribute `method` = `predict` to tell the two apart.
 *
 * A predicted response is a sinusoid, so its accelerometer amplitude is its amplitude; every
 * response is a steady state (converged = 1, start 0). Its "standard error" is half its band
 * (the balance solved with the map moved by one standard error, coupling/fill_prediction.h), so
 * that a sweep's +-2 s.e. error bar is the band doubled on both; `tip_amplitude_low` and
 * `tip_amplitude_high` give the band itself, `gamma` the cavity's level.
 */
#include "apps/output/results_file.h"

#include <string>
#include <vector>

namespace pdamp
{
  /** @brief One predicted sweep over the frequencies where its branch has a stable response. */
  struct PredictedCurve
  {
    int                 direction = 1; ///< +1 increasing, -1 decreasing
    std::vector<double> frequency;     ///< [Hz], ascending
    std::vector<double> amplitude;     ///< tip amplitude [m]
    std::vector<double> low, high;     ///< the band [m]
    std::vector<double> gamma;         ///< the cavity's vertical acceleration amplitude / g
    std::vector<double> phase;         ///< tip phase against the drive [rad]
  };

  /** @brief Write the curves as `sweep/...` (the layout above) to an open results file. */
  void write_predicted_sweep(ResultsFile& f, const std::vector<PredictedCurve>& curves, double tip_force,
                             const std::string& model);
} // namespace pdamp
