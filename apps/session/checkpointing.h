#pragma once
/**
 * @file checkpointing.h
 * @brief Checkpoint and restart of `run`, `shake` and `sweep` (docs/reference/checkpoint.md).
 *
 * - `--checkpoint-every SECONDS` (wall clock) writes the whole state at the first safe point
 *   (a drive-cycle end of `run` and `sweep`, every 10000 steps of `shake`) after each interval,
 *   to `--checkpoint-file` (default: the results file's path + `.checkpoint`, or
 *   `pdamp_<command>.checkpoint` without `-o`). The file is written to a temporary name beside
 *   it, synced and renamed, so a kill at any instant leaves the previous checkpoint or the new
 *   one, never a torn file.
 * - `--restart FILE` continues from it: the same case (the effective parameters), the same
 *   command and the same build are required (anything else is refused, exit 2); the restarted
 *   run's results are those of the uninterrupted run, bit for bit (tests/apps/restart_test.cc).
 * - SIGINT and SIGTERM are caught where a command checkpoints: at its next safe point it writes
 *   what it has (results file, checkpoint) and exits 130 / 143 (128 + the signal's number).
 */
#include "core/errors.h"
#include "apps/session/run_context.h"
#include "core/state_archive.h"

#include <chrono>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

namespace CLI
{
  class App;
}

namespace pdamp
{
  /** @brief The options as CLI11 fills them. */
  struct CheckpointOptions
  {
    double      every_s = 0.0; ///< `--checkpoint-every`; 0: only on a signal
    std::string file;          ///< `--checkpoint-file`; empty: the default beside -o
    std::string restart;       ///< `--restart FILE`; empty: a fresh run
  };

  /** @brief Register `--checkpoint-every`, `--checkpoint-file` and `--restart` on a subcommand. */
  void add_checkpoint_options(CLI::App& command, CheckpointOptions& options);

  /**
   * @brief One command's checkpoints: where they go, when they are due, what a restart reads.
   * Construction installs the SIGINT / SIGTERM handlers (removed again by the destructor).
   */
  class Checkpointer
  {
  public:
    /**
     * @param[in] options the command's options
     * @param[in] run     the command's context (its parameters make the fingerprint)
     * @param[in] resume_if_present with `--checkpoint-every`, continue from the checkpoint file
     *            if it exists, without `--restart` (a sweep started again with the same command)
     * @throws UsageError for a bad interval, an unreadable restart file or one written for
     *         another case, command or build (before any work)
     */
    Checkpointer(const CheckpointOptions& options, const RunContext& run, bool resume_if_present = false);
    ~Checkpointer();
    Checkpointer(const Checkpointer&)            = delete;
    Checkpointer& operator=(const Checkpointer&) = delete;

    /** @brief Whether this run continues from `--restart`. */
    bool restarting() const { return !restored_.empty(); }
    /** @brief An archive that restores the restart file's state (restarting() only). */
    StateArchive restored() const { return StateArchive::for_loading(restored_); }

    /**
     * @brief At a safe point: when the interval has passed or a signal came, `save` fills an
     * archive and the checkpoint is written; after a signal, `flush` (may be empty) writes the
     * results so far and Interrupted is thrown.
     */
    void poll(const std::function<void(StateArchive&)>& save, const std::function<void()>& flush = {},
              const std::string& path = {});

    /**
     * @brief Restart: an archive of the restart file's state with the command's own part (its
     * series, say) restored by `own`, positioned at the computation's part; nullptr for a fresh
     * run. The archive lives as long as this object.
     */
    StateArchive* restore(const std::function<void(StateArchive&)>& own);

    /**
     * @brief What a computation calls at its safe points (coupling::PointSetup::at_cycle_end,
     * dem::ShakeSetup::at_checkpoint) with its own saver: poll() with the command's part
     * (`own`) first, then the computation's; `flush` as for poll().
     */
    std::function<void(const std::function<void(StateArchive&)>&)>
    at_safe_point(std::function<void(StateArchive&)> own, std::function<void()> flush = {});

    /** @brief Whether checkpoints are written at intervals (`--checkpoint-every`). */
    bool periodic() const { return every_s_ > 0.0; }
    /** @brief Write a checkpoint to `path` now (default: path()). */
    void write(const std::function<void(StateArchive&)>& save, const std::string& path = {});
    /** @brief The payload of a checkpoint file of this run at `path`, if there is one. */
    std::optional<std::string> read_if_present(const std::string& path) const;

    /** @brief Whether SIGINT or SIGTERM has come (the command then stops at its next poll()). */
    static bool interrupted();
    /** @brief Throw Interrupted for the signal that came, naming the checkpoint. */
    [[noreturn]] void throw_interrupted() const;

    /** @brief The run is complete and its results written: a checkpoint it wrote is removed
     * (its results supersede it), the file of `--restart` included when it was written to again. */
    void finished();

    /** @brief The checkpoint file's path. */
    const std::string& path() const { return path_; }
    /** @brief Checkpoints written so far. */
    unsigned int n_written() const { return n_written_; }

  private:
    double                                every_s_;
    bool                                  resume_if_present_;
    std::string                           path_;
    std::string                           fingerprint_;
    std::string                           restored_;
    std::optional<StateArchive>           archive_; ///< of restore()
    std::chrono::steady_clock::time_point last_;
    unsigned int                          n_written_ = 0;
  };

  /**
   * @brief Write `payload` to `path` atomically (temporary file beside it, fsync, rename), with
   * the fingerprint of the run and a checksum.
   * @throws RunFailure when the file cannot be written
   */
  void write_checkpoint_file(const std::string& path, const std::string& fingerprint, const std::string& payload);

  /**
   * @brief The payload of a checkpoint file.
   * @throws UsageError naming `--restart` for a missing, damaged or foreign file (fingerprint
   *         differs: another case, command or build)
   */
  std::string read_checkpoint_file(const std::string& path, const std::string& fingerprint);
} // namespace pdamp
