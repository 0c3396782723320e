#pragma once
/**
 * @file number_list.h
 * @brief Lists of positive numbers as users type them: comma-separated values and
 * `start:stop:step` ranges ("34:37:0.5, 37.9:38.2:0.02, 40"), for sweep/frequencies and the
 * step lists of the convergence studies. Header-only, std only.
 */
#include "core/invalid_parameter.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace pdamp
{
  namespace detail
  {
    /// The list as an error message shows it, on one line: a value given with `--set` may hold
    /// line breaks, and the message must stay one line.
    inline std::string shown_list(std::string list)
    {
      for (char& c : list)
        if (c == '\n' || c == '\r')
          c = ' ';
      return list;
    }

    /// One number of the list in full, or reject the whole list.
    inline double parse_list_number(const std::string& token, const std::string& list, const char* entry)
    {
      char*        end   = nullptr;
      const double value = std::strtod(token.c_str(), &end);
      while (end != nullptr && (*end == ' ' || *end == '\t'))
        ++end;
      if (token.empty() || end == token.c_str() || *end != '\0' || !std::isfinite(value) || !(value > 0.0))
        reject_parameter(entry, detail::shown_list(list), "must be positive numbers and `start:stop:step` ranges, comma-separated");
      return value;
    }
  } // namespace detail

  /**
   * @brief The numbers of `list`, in the order written.
   * @param[in] list  e.g. "1e-8, 2e-8" or "30:46:1" (points start + k step up to stop)
   * @param[in] entry the parameter's name for the error message
   * @throws std::invalid_argument (via reject_parameter) for a malformed or empty list, a number
   *         that is not positive, a range with stop < start or more than 100000 points
   */
  inline std::vector<double> parse_number_list(const std::string& list, const char* entry)
  {
    std::vector<double> values;
    std::istringstream  items(list);
    for (std::string item; std::getline(items, item, ',');)
    {
      if (item.find(':') == std::string::npos)
      {
        values.push_back(detail::parse_list_number(item, list, entry));
        continue;
      }
      std::vector<double> parts;
      std::istringstream  in(item);
      for (std::string token; std::getline(in, token, ':');)
        parts.push_back(detail::parse_list_number(token, list, entry));
      if (parts.size() != 3 || parts[1] < parts[0])
        reject_parameter(entry, detail::shown_list(list), "range must be start:stop:step with stop >= start");
      // Points are start + k step up to stop, never past it; a slack of 1e-6 step keeps a stop
      // that is on the grid up to rounding (37.3:37.6:0.025 gives 11.99999999999997 steps).
      const double n = std::floor((parts[1] - parts[0]) / parts[2] + 1e-6);
      if (n + 1.0 + static_cast<double>(values.size()) > 1e5) // the range adds n + 1 points
        reject_parameter(entry, detail::shown_list(list), "more than 100000 points");
      for (double k = 0; k <= n; ++k)
        values.push_back(parts[0] + k * parts[2]);
    }
    if (values.empty())
      reject_parameter(entry, detail::shown_list(list), "is empty");
    if (values.size() > 100000) // single numbers after the ranges (checked before they fill memory)
      reject_parameter(entry, detail::shown_list(list), "more than 100000 points");
    return values;
  }
} // namespace pdamp
