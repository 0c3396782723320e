#pragma once
/**
 * @file errors.h
 * @brief How a run ends other than by finishing, as main() answers each (docs/reference/commands.md):
 * bad input (UsageError: one line naming the entry, exit 2, before any work), a run gone
 * unstable (RunFailure: message, exit 1, the results so far kept) and a signal (Interrupted:
 * the checkpoint written, exit 128 + the signal's number). A module's validate() throws
 * std::invalid_argument (core/invalid_parameter.h); the case's assembly turns that into
 * UsageError. Std-only, so that every module can throw them.
 */
#include <stdexcept>
#include <string>

namespace pdamp
{
  /** @brief Bad input: one-line message naming the parameter and its value, exit code 2. */
  class UsageError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /** @brief A run that went unstable or diverged: message on stderr, exit code 1, results kept. */
  class RunFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /** @brief A command stopped by SIGINT or SIGTERM after writing its checkpoint; exit 128 + signal. */
  class Interrupted : public std::runtime_error
  {
  public:
    Interrupted(const std::string& what, int number)
      : std::runtime_error(what)
      , signal_number(number)
    {
    }
    int signal_number; ///< SIGINT or SIGTERM
  };
} // namespace pdamp
