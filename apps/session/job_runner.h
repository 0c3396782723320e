#pragma once
/**
 * @file job_runner.h
 * @brief A study made of independent jobs (a sweep's points and branches, a grid's cells), run
 * over the MPI ranks: the jobs of a round handed out as a work queue or to fixed ranks, every
 * finished job's result sent to rank 0, which rewrites the results file and the study's
 * checkpoint as results arrive, the stop of any rank (a point gone unstable, a signal, an
 * error) agreed by all, and each rank's accounts.
 *
 * What a job is and what its result means is the study's (JobStudy); the runner moves packed
 * results (vectors of numbers) and never looks inside them. With one rank (no mpirun) nothing
 * here calls MPI (apps/session/work_queue.h).
 *
 * The study's checkpoint (docs/reference/checkpoint.md) is its plan and its finished results,
 * both packed: written with the results file, read back by restored() when the study is started
 * again with the same command. What a unit of work keeps while it runs (a branch's state between
 * its points) is the study's, in the file unit_checkpoint_path() names.
 */
#include "apps/output/json.h"
#include "apps/session/checkpointing.h"
#include "apps/session/work_queue.h"

#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace pdamp
{
  /**
   * @brief A study command's options as this rank uses them: MPI started when the program was
   * launched as several ranks, and one voice (rank 0 prints and writes, the others are quiet).
   */
  CommonOptions study_options(const CommonOptions& given);

  /** @brief What the runner needs of a study, on rank 0. */
  class JobStudy
  {
  public:
    virtual ~JobStudy() = default;
    /** @brief Results held so far (the results file is rewritten only when this grows). */
    virtual std::size_t n_finished() const = 0;
    /** @brief A packed result another rank finished: store it. */
    virtual void accept(std::vector<double>&& packed) = 0;
    /** @brief Rewrite the results file with what is held (nothing to do without -o). */
    virtual void write_results_file() = 0;
    /** @brief The plan, packed, for the study's checkpoint. */
    virtual std::vector<double> packed_plan() const = 0;
    /** @brief Every finished result, packed, for the study's checkpoint. */
    virtual std::vector<std::vector<double>> packed_finished() const = 0;
  };

  /** @brief The study's checkpoint as restored() reads it. */
  struct StudyCheckpoint
  {
    std::vector<double>              plan;
    std::vector<std::vector<double>> finished;
  };

  class JobRunner
  {
  public:
    /**
     * @brief The accounts start here: construct the runner before the study builds its
     * structures, so that their cost is the study's. `study` and `checkpointer` are only
     * referred to until run_round(), and may still be under construction.
     * @param[in] study        what the results are and where they go
     * @param[in] checkpointer the command's checkpoints
     * @param[in] unit_name    what a unit of work is called in file names and messages
     *                         ("branch": `<checkpoint>.branch<b>`)
     */
    JobRunner(JobStudy& study, Checkpointer& checkpointer, std::string unit_name);

    unsigned int rank() const { return rank_; }
    unsigned int n_ranks() const { return n_ranks_; }

    /** @brief Whether checkpoints are written (`--checkpoint-every`, or continuing from one). */
    bool checkpointing() const { return checkpointer_.periodic() || checkpointer_.restarting(); }
    /** @brief The study's checkpoint when this run continues from one. */
    std::optional<StudyCheckpoint> restored() const;
    /** @brief The file a unit's own checkpoint goes to: `<checkpoint>.<unit_name><unit>`. */
    std::string unit_checkpoint_path(std::size_t unit) const;

    /** @brief Rank 0, once: a warning when there are more ranks than units of work. */
    void warn_if_ranks_idle(std::size_t n_units, const std::string& units_name) const;

    /**
     * @brief One round: units 0..n_units-1, each run by `run_unit(u)` on one rank, from the
     * work queue, or on rank `owner(u)` when `owner` is given (a unit that must stay where its
     * earlier rounds' state is). Returns after every rank has finished its share and rank 0 has
     * every result delivered in it.
     * @return false when a rank stopped (a failure, a signal, an error): no further round
     */
    bool run_round(std::size_t n_units, const std::function<void(std::size_t)>& run_unit,
                   const std::function<unsigned int(std::size_t)>& owner = {});

    /** @brief A job finished here, its result stored in the study: to rank 0, which writes it. */
    void deliver(std::vector<double> packed);
    /** @brief During a long job: rank 0 takes in the others' results, so that their sends
     * always make progress (it writes after the job). */
    void keep_receiving();

    /** @brief Run `job` and count its seconds as busy, also when it throws. */
    template <class Job>
    auto timed(Job&& job)
    {
      const BusyClock clock(*this);
      return job();
    }

    /** @brief Rank 0's values on every rank (the next round's plan). */
    std::vector<double> share_from_root(const std::vector<double>& root_values) const;
    /** @brief Rank 0: rewrite the results file and the checkpoint when there are new results, or
     * always when `plan_changed`. */
    void write(bool plan_changed = false);

    /** @brief After the last round: the accounts of every rank gathered, the files written (after
     * a signal the study's checkpoint too, with or without `--checkpoint-every`). */
    void finish();

    /** @brief Jobs finished over all ranks (after finish()). */
    std::size_t jobs_done() const;
    /** @brief The JSON keys rank_points, rank_busy_s, rank_cpu_s and rank_wall_s: each rank's
     * jobs, seconds in them, CPU and wall seconds of the command (after finish()). */
    void add_accounts(JsonObject& summary) const;

    /** @brief After finish(): an error met on this rank, rethrown. */
    void rethrow_error() const;
    /**
     * @brief After finish(): a point gone unstable (here or elsewhere) as RunFailure naming
     * what the results file keeps, a signal as Interrupted; nothing when the rounds completed.
     */
    void throw_if_stopped(const std::string& jobs_name) const;
    /** @brief After finish() and every result written: the study's checkpoint removed. */
    void remove_checkpoint_if_complete(bool complete) const;

  private:
    /** @brief How a rank's share ended, ordered so that the worst wins a max over ranks. */
    enum class Ending : int
    {
      done        = 0,
      interrupted = 1, ///< SIGINT or SIGTERM: the checkpoints are written
      unstable    = 2, ///< a job threw RunFailure
      error       = 3, ///< anything else (a results file that cannot be written, bad input)
    };

    struct BusyClock
    {
      explicit BusyClock(JobRunner& r);
      ~BusyClock();
      BusyClock(const BusyClock&)            = delete;
      BusyClock& operator=(const BusyClock&) = delete;
      JobRunner&                            runner;
      std::chrono::steady_clock::time_point started;
    };

    void receive();
    /// What rank 0 does while it waits: take in the others' results and keep the files
    /// current. An error here must not leave the wait, or the others would wait for ever.
    void while_waiting();

    const std::chrono::steady_clock::time_point started_;
    const double                                cpu_at_start_;
    JobStudy&                                   study_;
    Checkpointer&                               checkpointer_;
    const std::string                           unit_name_;
    const unsigned int                          rank_, n_ranks_;
    MessagesToRoot                              messages_;
    std::vector<std::size_t>                    received_; ///< rank 0: results that came from each rank
    std::size_t                                 n_written_ = 0;
    std::size_t                                 n_mine_    = 0; ///< jobs this rank finished
    double                                      busy_s_    = 0.0;
    std::string                                 failure_; ///< a RunFailure (this rank's or another's)
    std::exception_ptr                          error_;   ///< this rank's other error
    Ending                                      ending_ = Ending::done;
    std::vector<double>                         accounts_; ///< every rank's numbers, rank by rank
  };
} // namespace pdamp
