#include "apps/session/job_runner.h"

#include "apps/session/mpi_session.h"
#include "apps/session/run_context.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace pdamp
{
  namespace
  {
    using Clock = std::chrono::steady_clock;

    double seconds_since(const Clock::time_point start)
    {
      return std::chrono::duration<double>(Clock::now() - start).count();
    }

    /** @brief User + system CPU time of this process so far [s]. */
    double process_cpu_seconds()
    {
      rusage usage{};
      getrusage(RUSAGE_SELF, &usage);
      const auto seconds = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
      };
      return seconds(usage.ru_utime) + seconds(usage.ru_stime);
    }

    /** @brief What each rank reports for the summary, in the order of the gathered numbers. */
    constexpr const char* account_keys[] = {"rank_points", "rank_busy_s", "rank_cpu_s", "rank_wall_s"};
    constexpr std::size_t n_account_fields = std::size(account_keys);
  } // namespace

  CommonOptions study_options(const CommonOptions& given)
  {
    if (launched_as_several_ranks())
      require_mpi();
    CommonOptions mine = given;
    if (mpi_rank() != 0)
      mine.quiet = true;
    return mine;
  }

  JobRunner::BusyClock::BusyClock(JobRunner& r)
    : runner(r)
    , started(Clock::now())
  {
  }

  JobRunner::BusyClock::~BusyClock() { runner.busy_s_ += seconds_since(started); }

  JobRunner::JobRunner(JobStudy& study, Checkpointer& checkpointer, std::string unit_name)
    // The rank's accounts cover the command from here: the CPU the program spent loading its
    // libraries before (~0.4 s) is not the study's.
    : started_(Clock::now())
    , cpu_at_start_(process_cpu_seconds())
    , study_(study)
    , checkpointer_(checkpointer)
    , unit_name_(std::move(unit_name))
    , rank_(mpi_rank())
    , n_ranks_(mpi_size())
    , received_(n_ranks_, 0)
  {
  }

  std::optional<StudyCheckpoint> JobRunner::restored() const
  {
    if (!checkpointer_.restarting())
      return std::nullopt;
    StateArchive    a = checkpointer_.restored();
    StudyCheckpoint c;
    a(c.plan, c.finished);
    a.expect_end();
    return c;
  }

  std::string JobRunner::unit_checkpoint_path(const std::size_t unit) const
  {
    return checkpointer_.path() + "." + unit_name_ + std::to_string(unit);
  }

  void JobRunner::warn_if_ranks_idle(const std::size_t n_units, const std::string& units_name) const
  {
    // The extra ranks would only build their structure and fill, then wait.
    if (rank_ == 0 && n_ranks_ > n_units)
      std::cerr << "pdamp: warning: " << n_ranks_ << " MPI ranks for " << n_units << " " << units_name << ": "
                << n_ranks_ - n_units << " of them will have nothing to do\n";
  }

  void JobRunner::write(const bool plan_changed)
  {
    if (rank_ != 0 || (study_.n_finished() == n_written_ && !plan_changed))
      return;
    study_.write_results_file();
    // A signal writes the study's checkpoint whatever the interval, as Checkpointer::poll()
    // does a computation's: the message that ends the run names it.
    if (checkpointing() || ending_ == Ending::interrupted)
      checkpointer_.write([&](StateArchive& a) {
        std::vector<double>              plan     = study_.packed_plan();
        std::vector<std::vector<double>> finished = study_.packed_finished();
        a(plan, finished);
      });
    n_written_ = study_.n_finished();
  }

  void JobRunner::receive()
  {
    messages_.receive([&](const unsigned int source, std::vector<double>&& numbers) {
      study_.accept(std::move(numbers));
      ++received_[source];
    });
  }

  void JobRunner::keep_receiving()
  {
    if (rank_ == 0)
      receive();
  }

  void JobRunner::while_waiting()
  {
    if (rank_ != 0)
      return;
    try
    {
      receive();
      write();
    }
    catch (...)
    {
      if (!error_ && failure_.empty())
      {
        error_  = std::current_exception();
        ending_ = Ending::error;
      }
    }
  }

  void JobRunner::deliver(std::vector<double> packed)
  {
    if (rank_ == 0)
    {
      receive();
      write();
    }
    else
      messages_.send(std::move(packed));
    ++n_mine_;
  }

  std::vector<double> JobRunner::share_from_root(const std::vector<double>& root_values) const
  {
    return broadcast_from_root_idly(root_values);
  }

  bool JobRunner::run_round(const std::size_t n_units, const std::function<void(std::size_t)>& run_unit,
                            const std::function<unsigned int(std::size_t)>& owner)
  {
    Ending ending = Ending::done;
    {
      WorkQueue   queue(owner ? 0 : n_units);
      std::size_t next_owned = 0;
      const auto  take       = [&]() -> std::optional<std::size_t> {
        if (!owner)
          return queue.take();
        for (; next_owned < n_units; ++next_owned)
          if (owner(next_owned) % n_ranks_ == rank_)
            return next_owned++;
        return std::nullopt;
      };
      try
      {
        while (const std::optional<std::size_t> unit = take())
          run_unit(*unit);
      }
      catch (const Interrupted&)
      {
        ending = Ending::interrupted; // the unit's file is written; rank 0 writes the rest below
      }
      catch (const RunFailure& e)
      {
        failure_ = e.what();
        ending   = Ending::unstable;
      }
      catch (...)
      {
        error_ = std::current_exception();
        ending = Ending::error;
      }
      if (ending != Ending::done)
        queue.close(); // the others take no more work
      // Every rank has stopped taking work once this returns; rank 0 then waits for every
      // result the others delivered (a small message may complete before it is received).
      const std::vector<double> counts = gather_from_ranks_idly({static_cast<double>(n_mine_)}, [&] { while_waiting(); });
      if (rank_ == 0)
        wait_idly([&] {
          while_waiting();
          for (unsigned int r = 1; r < n_ranks_; ++r)
            if (static_cast<double>(received_[r]) < counts[r])
              return false;
          return true;
        });
      else
        wait_idly([&] { return messages_.all_sent(); });
      barrier_idly([&] { while_waiting(); }); // freeing the queue's window is collective
    }
    // The worse of the round's ending and an error rank 0 met while it waited (its file).
    ending_          = std::max(ending_, ending);
    const auto worst = static_cast<Ending>(max_over_ranks_idly(static_cast<int>(ending_), [&] { while_waiting(); }));
    if (ending_ == Ending::done && worst != Ending::done && worst != Ending::interrupted)
      failure_ = worst == Ending::unstable ? "another rank's point went unstable" : "another rank stopped with an error";
    if (worst == Ending::done)
      return true;
    if (ending_ == Ending::done)
      ending_ = worst == Ending::interrupted ? Ending::interrupted : Ending::error;
    return false;
  }

  void JobRunner::finish()
  {
    accounts_ = gather_from_ranks_idly({static_cast<double>(n_mine_), busy_s_, process_cpu_seconds() - cpu_at_start_,
                                        seconds_since(started_)},
                                       [&] { while_waiting(); });
    barrier_idly(); // so that freeing the queue's window (collective) finds everyone there
    write(ending_ == Ending::interrupted);
  }

  std::size_t JobRunner::jobs_done() const
  {
    std::size_t n = 0;
    for (unsigned int r = 0; r < n_ranks_; ++r)
      n += static_cast<std::size_t>(accounts_[r * n_account_fields]);
    return n;
  }

  void JobRunner::add_accounts(JsonObject& summary) const
  {
    for (std::size_t field = 0; field < n_account_fields; ++field)
    {
      std::vector<double> per_rank(n_ranks_);
      for (unsigned int r = 0; r < n_ranks_; ++r)
        per_rank[r] = accounts_[r * n_account_fields + field];
      summary.add(account_keys[field], per_rank);
    }
  }

  void JobRunner::rethrow_error() const
  {
    if (error_)
      std::rethrow_exception(error_);
  }

  void JobRunner::throw_if_stopped(const std::string& jobs_name) const
  {
    if (!failure_.empty())
      throw RunFailure(failure_ + " (the results file keeps the " + std::to_string(jobs_done()) + " " + jobs_name +
                       " finished)");
    if (ending_ == Ending::interrupted)
      checkpointer_.throw_interrupted();
  }

  void JobRunner::remove_checkpoint_if_complete(const bool complete) const
  {
    // Complete: the results file supersedes the checkpoint.
    if (rank_ == 0 && checkpointing() && complete)
      std::remove(checkpointer_.path().c_str());
  }
} // namespace pdamp
