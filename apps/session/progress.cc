#include "apps/session/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <utility>

namespace pdamp
{
  std::string format_duration(const double seconds)
  {
    if (!std::isfinite(seconds) || seconds < 0.0)
      return "?";
    const long s = std::lround(seconds);
    char       buffer[32];
    if (s >= 3600)
      std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s / 60) % 60);
    else if (s >= 60)
      std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
    else
      std::snprintf(buffer, sizeof buffer, "%lds", s);
    return buffer;
  }

  Progress::Progress(std::string label, const bool quiet)
    : label_(std::move(label))
    , quiet_(quiet)
    , terminal_(isatty(STDERR_FILENO) == 1)
    , start_(Clock::now())
    , last_print_(start_)
  {
  }

  Progress::~Progress() { finish(); }

  void Progress::update(const double fraction)
  {
    fraction_ = std::fmin(std::fmax(fraction, 0.0), 1.0);
    if (quiet_ || finished_)
      return;
    const auto   now     = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - last_print_).count();
    // A terminal line is cheap to rewrite; a log gets one line per 30 s so it stays readable.
    if (elapsed >= (terminal_ ? 0.1 : 30.0))
    {
      last_print_ = now;
      print(fraction_, false);
    }
  }

  void Progress::finish()
  {
    if (finished_)
      return;
    finished_ = true;
    if (quiet_)
      return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    // Short tasks stay silent on a log; a terminal line already shown is closed.
    if (terminal_ || elapsed >= 30.0)
      print(fraction_, true);
  }

  void Progress::print(const double fraction, const bool final)
  {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double eta     = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : NAN;
    const std::string tail =
      final ? "done in " + format_duration(elapsed)
            : "elapsed " + format_duration(elapsed) + ", ETA " + format_duration(eta);
    if (terminal_)
      std::fprintf(stderr, "\r\033[K%s: %5.1f %%  %s%s", label_.c_str(), 100.0 * fraction, tail.c_str(),
                   final ? "\n" : "");
    else
      std::fprintf(stderr, "%s: %5.1f %%  %s\n", label_.c_str(), 100.0 * fraction, tail.c_str());
    std::fflush(stderr);
  }
} // namespace pdamp
