#include "coupling/parameters.h"

#include "core/invalid_parameter.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace pdamp::coupling
{
  void DriveParameters::validate() const
  {
    if (!(frequency > 0.0))
      reject_parameter("drive/frequency", frequency, "must be positive");
    if (level != "200mV" && level != "400mV" && level != "force")
      reject_parameter("drive/level", level, "must be 200mV, 400mV or force");
    if (level == "force" && !(force > 0.0))
      reject_parameter("drive/force", force, "must be positive when drive/level = force");
    if (!(location >= 0.0))
      reject_parameter("drive/location", location, "must not be negative");
  }

  void TimeParameters::validate() const
  {
    if (!(dt > 0.0))
      reject_parameter("time/dt", dt, "must be positive");
    if (!(settle >= 0.0) || !std::isfinite(settle))
      reject_parameter("time/settle", settle, "must be finite and not negative");
    if (!(settle_max >= settle) || !std::isfinite(settle_max))
      reject_parameter("time/settle_max", settle_max, "must be finite and not below time/settle");
    if (!(settle_kinetic > 0.0) || !std::isfinite(settle_kinetic))
      reject_parameter("time/settle_kinetic", settle_kinetic, "must be positive and finite");
    if (start == PointStart::continued)
      reject_parameter("time/start", "continued", "must be steady or rest (up/down sweeps continue by themselves)");
    if (!(min >= 0.0))
      reject_parameter("time/min", min, "must not be negative");
    if (!(max >= min && max > 0.0))
      reject_parameter("time/max", max, "must be positive and at least time/min");
  }

  void SteadyParameters::validate() const
  {
    if (batch_cycles < 1)
      reject_parameter("steady/batch_cycles", batch_cycles, "must be at least 1");
    if (!(tolerance > 0.0))
      reject_parameter("steady/tolerance", tolerance, "must be positive");
  }

  namespace
  {
    /// Parse one number of the frequency list in full, or reject the whole list.
    double parse_frequency(const std::string& token, const std::string& list)
    {
      char*        end   = nullptr;
      const double value = std::strtod(token.c_str(), &end);
      while (end != nullptr && (*end == ' ' || *end == '\t'))
        ++end;
      if (token.empty() || end == token.c_str() || *end != '\0' || !std::isfinite(value) || !(value > 0.0))
        reject_parameter("sweep/frequencies", list, "must be positive numbers and `start:stop:step` ranges, comma-separated");
      return value;
    }
  } // namespace

  std::vector<double> SweepParameters::frequency_list() const
  {
    // A comma-separated list whose items are frequencies or start:stop:step ranges, so that a
    // grid can be refined around a sharp resonance ("34:37:0.5, 37.9:38.2:0.02, 38.5:42:0.5").
    std::vector<double> list;
    std::istringstream  items(frequencies);
    for (std::string item; std::getline(items, item, ',');)
    {
      if (item.find(':') == std::string::npos)
      {
        list.push_back(parse_frequency(item, frequencies));
        continue;
      }
      std::vector<double> parts;
      std::istringstream  in(item);
      for (std::string token; std::getline(in, token, ':');)
        parts.push_back(parse_frequency(token, frequencies));
      if (parts.size() != 3 || parts[1] < parts[0])
        reject_parameter("sweep/frequencies", frequencies, "range must be start:stop:step with stop >= start");
      // Points are start + k step up to stop, never past it; a slack of 1e-6 step keeps a stop
      // that is on the grid up to rounding (37.3:37.6:0.025 gives 11.99999999999997 steps).
      const double n = std::floor((parts[1] - parts[0]) / parts[2] + 1e-6);
      if (n + static_cast<double>(list.size()) > 1e5)
        reject_parameter("sweep/frequencies", frequencies, "more than 100000 points");
      for (double k = 0; k <= n; ++k)
        list.push_back(parts[0] + k * parts[2]);
    }
    if (list.empty())
      reject_parameter("sweep/frequencies", frequencies, "is empty");
    return list;
  }

  void SweepParameters::validate() const
  {
    (void)frequency_list();
    if (mode != "fresh" && mode != "up" && mode != "down" && mode != "both")
      reject_parameter("sweep/mode", mode, "must be fresh, up, down or both");
  }
} // namespace pdamp::coupling
