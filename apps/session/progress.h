#pragma once
/**
 * @file progress.h
 * @brief Progress of a long run on stderr: on a terminal one line rewritten in place with percent
 * and ETA (at most 10 times a second); otherwise (a log file, CI) a plain line every 30 s;
 * nothing at all when quiet. stdout is left to `--json`.
 */
#include <chrono>
#include <string>

namespace pdamp
{
  /** @brief Reports the fraction done of one task. */
  class Progress
  {
  public:
    /**
     * @param[in] label what is running, e.g. "sweep 64 x 1.59 mm"
     * @param[in] quiet print nothing
     */
    Progress(std::string label, bool quiet);
    ~Progress();

    /** @brief Report the fraction done, in [0, 1]; cheap enough to call every few thousand steps. */
    void update(double fraction);

    /** @brief Close the line (terminal) or print the final line; called by the destructor too. */
    void finish();

  private:
    using Clock = std::chrono::steady_clock;
    void print(double fraction, bool final);

    std::string       label_;
    bool              quiet_;
    bool              terminal_;
    bool              finished_ = false;
    double            fraction_ = 0.0;
    Clock::time_point start_;
    Clock::time_point last_print_;
  };

  /** @brief "1h02m", "3m05s" or "12s": a duration as a person reads it. */
  std::string format_duration(double seconds);
} // namespace pdamp
