#include "apps/output/predicted_sweep.h"

#include "coupling/sweep_refinement.h"

namespace pdamp
{
  void write_predicted_sweep(ResultsFile& f, const std::vector<PredictedCurve>& curves, const double tip_force,
                             const std::string& model)
  {
    std::vector<double> freq, amp, se, low, high, gamma, phase;
    std::vector<int>    direction, ones, zeros;
    std::vector<double> peak_f, peak_a, peak_se, peak_bracket, peak_width;
    std::vector<int>    peak_interior, peak_direction, peak_start, peak_points;
    std::string         labels;
    for (const PredictedCurve& c : curves)
    {
      std::vector<coupling::CurvePoint> points;
      for (std::size_t k = 0; k < c.frequency.size(); ++k)
      {
        const double half_band = 0.5 * (c.high[k] - c.low[k]);
        freq.push_back(c.frequency[k]);
        amp.push_back(c.amplitude[k]);
        se.push_back(half_band);
        low.push_back(c.low[k]);
        high.push_back(c.high[k]);
        gamma.push_back(c.gamma[k]);
        phase.push_back(c.phase[k]);
        direction.push_back(c.direction);
        ones.push_back(1);
        zeros.push_back(0);
        points.push_back({c.frequency[k], c.amplitude[k], half_band});
      }
      if (points.empty())
        continue;
      const coupling::CurvePeak p = coupling::curve_peak(points);
      labels += std::string(labels.empty() ? "" : ", ") + (c.direction > 0 ? "increasing" : "decreasing");
      peak_f.push_back(p.frequency);
      peak_a.push_back(p.amplitude);
      peak_se.push_back(p.amplitude_stderr);
      peak_bracket.push_back(p.frequency_bracket);
      peak_width.push_back(p.half_power_width);
      peak_interior.push_back(p.interior ? 1 : 0);
      peak_direction.push_back(c.direction);
      peak_start.push_back(0);
      peak_points.push_back(static_cast<int>(points.size()));
    }
    f.set_attribute("sweep", "model", model);
    f.set_attribute("sweep", "method", "predict");
    f.write_scalar("sweep/tip_force", tip_force, "N");
    f.write("sweep/frequency", freq, "Hz");
    f.write("sweep/tip_amplitude", amp, "m");
    f.write("sweep/tip_amplitude_stderr", se, "m");
    f.write("sweep/tip_amplitude_low", low, "m");
    f.write("sweep/tip_amplitude_high", high, "m");
    f.write("sweep/tip_amplitude_accel", amp, "m");
    f.write("sweep/tip_phase", phase, "rad");
    f.write("sweep/gamma", gamma, "1");
    f.write_integers("sweep/converged", ones, "1");
    f.write_integers("sweep/direction", direction, "1");
    f.write_integers("sweep/start", zeros, "1");
    f.set_attribute("sweep/peaks", "curves", labels);
    f.write("sweep/peaks/frequency", peak_f, "Hz");
    f.write("sweep/peaks/tip_amplitude", peak_a, "m");
    f.write("sweep/peaks/tip_amplitude_stderr", peak_se, "m");
    f.write("sweep/peaks/frequency_bracket", peak_bracket, "Hz");
    f.write("sweep/peaks/half_power_width", peak_width, "Hz");
    f.write_integers("sweep/peaks/interior", peak_interior, "1");
    f.write_integers("sweep/peaks/direction", peak_direction, "1");
    f.write_integers("sweep/peaks/start", peak_start, "1");
    f.write_integers("sweep/peaks/points", peak_points, "1");
  }
} // namespace pdamp
