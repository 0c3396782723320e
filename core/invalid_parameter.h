#pragma once
/**
 * @file invalid_parameter.h
 * @brief The one way a module's `validate()` rejects an entry: std::invalid_argument with the
 * one-line message `section/key = value: why`, which the program prints as
 * `pdamp: error: ...` and answers with exit code 2. Header-only and std-only, so that every
 * module uses it without depending on any other.
 */
#include <sstream>
#include <stdexcept>
#include <string>

namespace pdamp
{
  /**
   * @brief `text` on one line: runs of newlines, tabs and spaces become one space, none at the
   * ends (deal.II's exception texts span several lines; pdamp's messages are one line).
   */
  inline std::string one_line(const std::string& text)
  {
    std::string line;
    for (const char c : text)
      if (c == '\n' || c == '\t' || c == ' ' || c == '\r')
      {
        if (!line.empty() && line.back() != ' ')
          line += ' ';
      }
      else
        line += c;
    while (!line.empty() && line.back() == ' ')
      line.pop_back();
    return line;
  }

  /**
   * @brief Throw std::invalid_argument naming the entry and its value.
   * @param[in] entry `section/key` as in the case file
   * @param[in] value the offending value
   * @param[in] why   the rule it breaks, e.g. "must be positive"
   */
  template <typename T>
  [[noreturn]] void reject_parameter(const char* entry, const T& value, const char* why)
  {
    std::ostringstream msg;
    msg << entry << " = " << value << ": " << why;
    throw std::invalid_argument(msg.str());
  }
} // namespace pdamp
