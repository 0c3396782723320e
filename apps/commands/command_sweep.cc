// `pdamp sweep`: stepped sine over sweep/frequencies (coupling/sweep_plan.h). Fresh points (the
// paper), each frequency from every start of sweep/starts, or continuation up / down / both (the
// test's increasing and decreasing sweeps). The sweep runs in rounds: the grid, then the points
// coupling/sweep_rounds.h adds (other starts where outcomes differ, refinement where a curve
// bends), until a round adds none or sweep/refine_rounds is reached.
//
// Under `mpirun -np N` the fresh points of a round are a work queue (apps/session/work_queue.h):
// whichever rank is free takes the next, rank 0 included. Continuation branches stay with one
// rank (branch b with rank b mod N) for every round, because a branch's later points continue
// from the states its earlier ones left, which that rank keeps. Each rank builds its structure +
// fill once and sends each point it finishes to rank 0, which rewrites the results file whenever
// it has new points, so an interrupted sweep keeps every point finished; rank 0 plans each round
// and sends the plan to the others. A rank with nothing left to do waits by polling and
// sleeping, not in a spinning MPI call.
#include "apps/session/checkpointing.h"
#include "apps/commands/commands.h"
#include "apps/setup/damped_structure.h"
#include "apps/session/mpi_session.h"
#include "apps/session/progress.h"
#include "apps/session/run_context.h"
#include "apps/output/sweep_results.h"
#include "apps/output/uff_export.h"
#include "apps/session/work_queue.h"

#include <CLI/CLI.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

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

    /** @brief How a rank's share of the sweep ended, ordered so that the worst wins a max over ranks. */
    enum class Ending : int
    {
      done        = 0,
      interrupted = 1, ///< SIGINT or SIGTERM: the checkpoints are written
      unstable    = 2, ///< a point threw RunFailure
      error       = 3, ///< anything else (a results file that cannot be written, bad input)
    };

    /** @brief What each rank reports for the summary, in the order of the gathered numbers. */
    constexpr std::size_t n_account_fields = 4; // points, busy, cpu, wall

    /** @brief One sweep on one rank: its structure, its share of the points, the accounts. */
    class Sweep
    {
    public:
      Sweep(RunContext& run, const CheckpointOptions& checkpoint_options)
        // The rank's accounts cover the command from here: the CPU the program spent loading its
        // libraries before (~0.4 s) is not the sweep's.
        : started_(Clock::now())
        , cpu_at_start_(process_cpu_seconds())
        , run_(run)
        , p_(run.parameters())
        , rank_(mpi_rank())
        , n_ranks_(mpi_size())
        , continuation_(coupling::is_continuation(p_.sweep.mode))
        // One structure + fill per rank for the whole sweep (for the solid, its modes are ~2 s),
        // built before any point so that a bad case fails at once, on every rank alike. A fresh
        // point resets its whole state, so the points a rank takes do not see each other.
        , structure_(p_, p_.sweep.frequency_list())
        , starts_(effective_starts())
        , results_(coupling::plan_sweep(p_.sweep.frequency_list(), p_.sweep.mode,
                                        continuation_ ? std::vector<coupling::PointStart>{p_.time.start} : starts_))
        // Checkpoints (docs/reference/checkpoint.md): the sweep's file holds the plan and the
        // finished points (rank 0 writes it with the results file); a branch's round in progress
        // has its own file, written by the rank that runs it at its cycle ends and between its
        // points. Started again with the same command, the sweep takes the plan and the finished
        // points from the sweep's file and continues each branch from its file.
        , checkpointer_(checkpoint_options, run, true)
        , checkpointing_(checkpointer_.periodic() || checkpointer_.restarting())
        , received_(n_ranks_, 0)
      {
        if (checkpointer_.restarting())
        {
          StateArchive        a = checkpointer_.restored();
          std::vector<double> plan;
          std::vector<std::vector<double>> finished;
          a(plan, finished);
          a.expect_end();
          results_ = SweepResults({});
          results_.extend_packed(plan);
          for (const auto& numbers : finished)
            (void)results_.set_packed(numbers);
          n_resumed_ = finished.size();
        }
      }

      /** @brief The rounds, then the wait for the others and the accounts. */
      void run_all()
      {
        // More ranks than units of work of the grid (points of a fresh sweep, branches of a
        // continuation): the extra ranks would only build their structure and fill, then wait.
        const std::size_t units = coupling::points_by_branch(results_.plan()).size();
        if (rank_ == 0 && n_ranks_ > units)
          std::cerr << "pdamp: warning: " << n_ranks_ << " MPI ranks for " << units
                    << (continuation_ ? " branches" : " points") << ": " << n_ranks_ - units
                    << " of them will have nothing to do\n";
        if (rank_ == 0 && !run_.quiet())
          warn_if_coarse(structure_.step_choice(), p_);
        progress_.emplace("sweep " + std::string(option_keyword(p_.structure.model)) + (n_ranks_ > 1 ? " (" + std::to_string(n_ranks_) + " ranks)" : ""),
                          run_.quiet() || run_.json() || rank_ != 0);

        unsigned int round = 0;
        for (const auto& s : results_.plan())
          round = std::max(round, s.round);
        for (;; ++round)
        {
          // The worse of the round's ending and an error rank 0 met while it waited (its file).
          ending_ = std::max(ending_, run_round(round));
          const auto worst = static_cast<Ending>(max_over_ranks_idly(static_cast<int>(ending_), [&] { while_waiting(); }));
          if (ending_ == Ending::done && worst != Ending::done && worst != Ending::interrupted)
            failure_ = worst == Ending::unstable ? "another rank's point went unstable" : "another rank stopped with an error";
          if (worst != Ending::done)
          {
            if (ending_ == Ending::done)
              ending_ = worst == Ending::interrupted ? Ending::interrupted : Ending::error;
            break;
          }
          if (round >= p_.sweep.refine_rounds)
            break;
          // Rank 0 holds every point: it plans the next round, the others take its plan.
          std::vector<double> added;
          if (rank_ == 0)
          {
            const std::size_t before = results_.plan().size();
            results_.extend(coupling::next_round(results_.plan(), results_.outcomes(), starts_, {}, round + 1));
            added = results_.packed_plan(before);
          }
          added = broadcast_from_root_idly(added);
          if (rank_ != 0)
            results_.extend_packed(added);
          if (added.empty())
            break;
          write_results(true);
        }
        accounts_ = gather_from_ranks_idly({static_cast<double>(n_mine_), busy_s_, process_cpu_seconds() - cpu_at_start_,
                                            seconds_since(started_)},
                                           [&] { while_waiting(); });
        barrier_idly(); // so that freeing the queue's window (collective) finds everyone there
        write_results();
        progress_->finish();
      }

      /** @brief After run_all(): the errors, the files and the summary. */
      void finish(const std::string& uff)
      {
        std::size_t n_done = 0;
        for (unsigned int r = 0; r < n_ranks_; ++r)
          n_done += static_cast<std::size_t>(accounts_[r * n_account_fields]);
        const double          tip_force   = structure_.tip_force();
        const Eigen::Vector3d cavity_rest = structure_.structure().attachment_motion().position_world;
        if (rank_ == 0)
          write_sweep_uff(uff, results_, tip_force, cavity_rest, option_keyword(p_.structure.model));
        if (error_)
          std::rethrow_exception(error_);
        // As `run` does: the points' fast closings are in the file per point; the warning once.
        if (rank_ == 0)
          warn_if_under_resolved(results_.under_resolved_contacts(), structure_.step_choice().dt, run_.quiet());
        if (!failure_.empty())
          throw RunFailure(failure_ + " (the results file keeps the " + std::to_string(n_done) + " points finished)");
        if (ending_ == Ending::interrupted)
          checkpointer_.throw_interrupted();
        // Complete: the results file supersedes the checkpoint.
        if (rank_ == 0 && checkpointing_ && results_.n_done() == results_.plan().size())
          std::remove(checkpointer_.path().c_str());

        JsonObject summary = results_.summary();
        structure_.add_resolution(summary);
        summary.add("model", option_keyword(p_.structure.model))
          .add("mode", option_keyword(p_.sweep.mode))
          .add("tip_force_n", tip_force)
          .add("ranks", static_cast<unsigned long long>(n_ranks_))
          .add("resumed_points", static_cast<unsigned long long>(n_resumed_));
        // Each rank's share: points computed, seconds in them, and the process's CPU seconds and
        // the wall seconds of the command (both up to the end of its wait for the others' work).
        const char* account_keys[n_account_fields] = {"rank_points", "rank_busy_s", "rank_cpu_s", "rank_wall_s"};
        for (std::size_t field = 0; field < n_account_fields; ++field)
        {
          std::vector<double> per_rank(n_ranks_);
          for (unsigned int r = 0; r < n_ranks_; ++r)
            per_rank[r] = accounts_[r * n_account_fields + field];
          summary.add(account_keys[field], per_rank);
        }
        if (rank_ == 0)
          run_.print_summary(summary);
        if (rank_ == 0 && !run_.json() && !run_.quiet())
          results_.print_table(std::cout);
      }

    private:
      /// sweep/starts, or its first only where nothing but the linear structure is simulated.
      std::vector<coupling::PointStart> effective_starts() const
      {
        std::vector<coupling::PointStart> s = p_.sweep.start_list();
        if (!structure_.has_particles())
          s.resize(1);
        return s;
      }

      /// A branch's checkpoint file: the sweep's checkpoint path + `.branch<b>`.
      std::string branch_path(const std::size_t branch) const
      {
        return checkpointer_.path() + ".branch" + std::to_string(branch);
      }

      /// Rank 0's file (and the sweep's checkpoint): rewritten whenever it holds points it has
      /// not written yet, or when `plan_changed`.
      void write_results(const bool plan_changed = false)
      {
        if (rank_ != 0 || (results_.n_done() == n_written_ && !plan_changed))
          return;
        if (!run_.output_path().empty())
          results_.write(run_.output_path(), run_.record(), option_keyword(p_.structure.model), structure_.tip_force());
        if (checkpointing_)
          checkpointer_.write([&](StateArchive& a) {
            std::vector<double>              plan = results_.packed_plan();
            std::vector<std::vector<double>> finished;
            for (std::size_t k = 0; k < results_.plan().size(); ++k)
              if (results_.result(k))
                finished.push_back(results_.packed(k));
            a(plan, finished);
          });
        n_written_ = results_.n_done();
      }

      void receive_points()
      {
        messages_.receive([&](const unsigned int source, std::vector<double>&& numbers) {
          (void)results_.set_packed(numbers);
          ++received_[source];
        });
      }

      /// What rank 0 does while it waits: take in the others' points and keep the file current.
      /// An error here (the file) must not leave the wait, or the others would wait for ever.
      void while_waiting()
      {
        if (rank_ != 0)
          return;
        try
        {
          receive_points();
          write_results();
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

      /// A point finished here: to rank 0, which writes it.
      void deliver(const std::size_t k)
      {
        if (rank_ == 0)
        {
          receive_points();
          write_results();
        }
        else
          messages_.send(results_.packed(k));
        ++n_mine_;
      }

      /// The structure in the state point k left, from this rank's memory, else computed again
      /// along its chain of predecessors (a restarted sweep has lost them; the points are
      /// deterministic, so the states are those of the first run).
      void restore_state_after(const std::size_t k)
      {
        if (const auto found = states_.find(k); found != states_.end())
        {
          StateArchive a = StateArchive::for_loading(found->second);
          structure_.checkpoint(a);
          return;
        }
        const coupling::SweepPoint& s = results_.plan()[k];
        if (s.predecessor >= 0)
          restore_state_after(static_cast<std::size_t>(s.predecessor));
        (void)structure_.run(s.frequency, s.predecessor >= 0 ? coupling::PointStart::continued : s.start);
        keep_state(k);
      }

      void keep_state(const std::size_t k)
      {
        StateArchive a = StateArchive::for_saving();
        structure_.checkpoint(a);
        states_[k] = a.bytes();
      }

      /// This rank's share of the round's points: fresh ones by the queue, the continuation
      /// branches by rank. A unit is a branch's points of this round, finished ones included
      /// (they are skipped), so that a branch's file counts its points as the first run did.
      Ending run_round(const unsigned int round)
      {
        std::vector<std::vector<std::size_t>> units;
        for (const std::vector<std::size_t>& branch : coupling::points_by_branch(results_.plan()))
        {
          std::vector<std::size_t> of_round;
          bool                     pending = false;
          for (const std::size_t k : branch)
            if (results_.plan()[k].round == round)
            {
              of_round.push_back(k);
              pending = pending || !results_.result(k);
            }
          if (pending)
            units.push_back(of_round);
        }
        std::optional<Clock::time_point> point_started;
        Ending                           ending = Ending::done;
        {
          WorkQueue queue(continuation_ ? 0 : units.size());
          std::size_t next_static = 0;
          const auto  take        = [&]() -> std::optional<std::size_t> {
            if (!continuation_)
              return queue.take();
            for (; next_static < units.size(); ++next_static)
              if (results_.plan()[units[next_static].front()].branch % n_ranks_ == rank_)
                return next_static++;
            return std::nullopt;
          };
          try
          {
            while (const std::optional<std::size_t> unit = take())
              run_unit(units[*unit], point_started);
          }
          catch (const Interrupted&)
          {
            ending = Ending::interrupted; // its branch's file is written; rank 0 writes the rest below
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
          if (point_started)
            busy_s_ += seconds_since(*point_started);
          if (ending != Ending::done)
            queue.close(); // the others take no more work
          // Every rank has stopped taking work once this returns; rank 0 then waits for every
          // point the others computed (a small message may complete before it is received).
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
        return ending;
      }

      /// One branch's pending points of this round, in order.
      void run_unit(const std::vector<std::size_t>& points, std::optional<Clock::time_point>& point_started)
      {
        const std::size_t branch = results_.plan()[points.front()].branch;
        const std::string path   = branch_path(branch);
        // The branch's file: the points of this round finished (packed), the next one, and the
        // state, inside that point (in_point) or before it.
        std::uint64_t                    next     = 0;
        bool                             in_point = false;
        std::vector<std::vector<double>> done_here;
        std::optional<StateArchive>      resume;
        if (const auto bytes = checkpointing_ ? checkpointer_.read_if_present(path) : std::nullopt)
        {
          resume.emplace(StateArchive::for_loading(*bytes));
          (*resume)(next, in_point, done_here);
          for (const auto& numbers : done_here) // finished, perhaps not yet written by rank 0
            deliver(results_.set_packed(numbers));
          if (!in_point)
          {
            structure_.checkpoint(*resume);
            resume->expect_end();
          }
        }
        const auto save_branch = [&](StateArchive& a, const std::uint64_t j, const bool inside) {
          std::uint64_t at = j;
          bool          in = inside;
          a(at, in, done_here);
        };
        std::int64_t last_run = next > 0 ? static_cast<std::int64_t>(points[next - 1]) : -1;
        for (std::uint64_t j = next; j < points.size(); ++j)
        {
          const std::size_t           k = points[j];
          const coupling::SweepPoint& s = results_.plan()[k];
          if (results_.result(k))
            continue; // delivered from the branch's file
          const bool resuming_inside = resume && in_point && j == next;
          // A continued point starts from its predecessor's state: the structure has it when the
          // predecessor ran just before (a grid branch), else it is restored.
          if (!s.fresh_start && !resuming_inside && s.predecessor != last_run)
            restore_state_after(static_cast<std::size_t>(s.predecessor));
          point_started = Clock::now();
          PointCheckpoint checkpoint;
          if (resuming_inside)
            checkpoint.restore = &*resume;
          if (checkpointing_)
            checkpoint.at_cycle_end = [&](const std::function<void(StateArchive&)>& save_point) {
              checkpointer_.poll(
                [&](StateArchive& a) {
                  save_branch(a, j, true);
                  save_point(a);
                },
                {}, path);
            };
          const coupling::PointResult r =
            structure_.run(s.frequency, s.fresh_start ? s.start : coupling::PointStart::continued,
                           [&](const double f) { on_progress(f); }, {}, checkpoint);
          busy_s_ += seconds_since(*point_started);
          point_started.reset();
          results_.set(k, r);
          done_here.push_back(results_.packed(k));
          if (continuation_)
            keep_state(k);
          last_run = static_cast<std::int64_t>(k);
          // Between the points of a continuation: the state the next one starts from.
          if (checkpointing_ && j + 1 < points.size())
            checkpointer_.write(
              [&](StateArchive& a) {
                save_branch(a, j + 1, false);
                structure_.checkpoint(a);
              },
              path);
          deliver(k);
        }
        if (checkpointing_)
          std::remove(path.c_str()); // its points are delivered
      }

      void on_progress(const double f)
      {
        // Rank 0 receives during its own points too, so that the others' sends and their
        // atomics on rank 0's counter always make progress; it writes after the point.
        if (rank_ == 0)
          receive_points();
        progress_->update((static_cast<double>(results_.n_done()) + f) / static_cast<double>(results_.plan().size()));
      }

      const Clock::time_point           started_;
      const double                      cpu_at_start_;
      RunContext&                       run_;
      const CaseParameters&             p_;
      const unsigned int                rank_, n_ranks_;
      const bool                        continuation_;
      DampedStructure                   structure_;
      std::vector<coupling::PointStart> starts_;
      SweepResults                      results_;
      Checkpointer                      checkpointer_;
      const bool                        checkpointing_;
      MessagesToRoot                    messages_;
      std::vector<std::size_t>          received_; ///< rank 0: points that came from each rank
      std::optional<Progress>           progress_;
      std::map<std::size_t, std::string> states_; ///< continuation: the state each point left
      std::size_t                       n_resumed_ = 0; ///< points taken from the sweep's checkpoint
      std::size_t                       n_written_ = 0;
      std::size_t                       n_mine_    = 0; ///< points this rank computed
      double                            busy_s_    = 0.0;
      std::string                       failure_; ///< this rank's RunFailure
      std::exception_ptr                error_;   ///< this rank's other error, rethrown once the ranks have stopped
      Ending                            ending_ = Ending::done;
      std::vector<double>               accounts_; ///< every rank's n_account_fields numbers, rank by rank
    };
  } // namespace

  void register_sweep_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("sweep", "Stepped-sine sweep of the structure and damper over sweep/frequencies");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    auto uff = std::make_shared<std::string>();
    add_uff_option(*command, *uff);
    auto checkpoint_options = std::make_shared<CheckpointOptions>();
    add_checkpoint_options(*command, *checkpoint_options);
    command->callback([options, command_line, uff, checkpoint_options] {
      if (launched_as_several_ranks())
        require_mpi();
      CommonOptions mine = *options;
      if (mpi_rank() != 0) // one voice: rank 0 prints and writes
        mine.quiet = true;
      RunContext run(mine, "sweep", command_line);
      Sweep      sweep(run, *checkpoint_options);
      sweep.run_all();
      sweep.finish(*uff);
    });
  }
} // namespace pdamp
