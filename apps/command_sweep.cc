// `pdamp sweep`: stepped sine over sweep/frequencies (coupling/sweep_plan.h). Fresh points (the
// paper) or continuation up / down / both (the test's increasing and decreasing sweeps). Under
// `mpirun -np N` the branches (a fresh point, or a whole up or down run) are a work queue
// (apps/work_queue.h): whichever rank is free takes the next branch, rank 0 included. Each rank
// builds its structure + fill once and sends each point it finishes to rank 0, which rewrites the
// results file whenever it has new points, so an interrupted sweep keeps every point finished. A
// rank with nothing left to do waits by polling and sleeping, not in a spinning MPI call.
#include "apps/checkpointing.h"
#include "apps/commands.h"
#include "apps/damped_structure.h"
#include "apps/mpi_session.h"
#include "apps/progress.h"
#include "apps/run_context.h"
#include "apps/sweep_results.h"
#include "apps/uff_export.h"
#include "apps/work_queue.h"

#include <CLI/CLI.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>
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

    /// A branch's checkpoint file: the sweep's checkpoint path + `.branch<b>`.
    std::string branch_path(const Checkpointer& c, const std::size_t branch)
    {
      return c.path() + ".branch" + std::to_string(branch);
    }

    /** @brief What each rank reports for the summary, in the order of the gathered numbers. */
    constexpr std::size_t n_account_fields = 4; // points, busy, cpu, wall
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
      // The rank's accounts cover the command, from here: the CPU the program spent loading its
      // libraries before (~0.4 s) is not the sweep's.
      const Clock::time_point started      = Clock::now();
      const double            cpu_at_start = process_cpu_seconds();
      if (launched_as_several_ranks())
        require_mpi();
      const unsigned int rank = mpi_rank(), n_ranks = mpi_size();
      CommonOptions      mine = *options;
      if (rank != 0) // one voice: rank 0 prints and writes
        mine.quiet = true;
      RunContext            run(mine, "sweep", command_line);
      const CaseParameters& p = run.parameters();

      SweepResults                                results(coupling::plan_sweep(p.sweep.frequency_list(), p.sweep.mode));
      const std::vector<std::vector<std::size_t>> branches = coupling::points_by_branch(results.plan());
      // More ranks than units of work (points of a fresh sweep, branches of a continuation): the
      // extra ranks would only build their structure and fill, then wait. Said before any work
      // (a warning, not progress: printed under --quiet too).
      if (rank == 0 && n_ranks > branches.size())
        std::cerr << "pdamp: warning: " << n_ranks << " MPI ranks for " << branches.size()
                  << (p.sweep.mode == "fresh" ? " points" : " branches") << ": "
                  << n_ranks - branches.size() << " of them will have nothing to do\n";
      // One structure + fill per rank for the whole sweep (for the solid, its modes are ~2 s), built
      // before any point so that a bad case fails at once, on every rank alike. A fresh point
      // resets its whole state, so the branches a rank takes do not see each other.
      DampedStructure       structure(p, p.sweep.frequency_list());
      if (rank == 0 && !run.quiet())
        warn_if_coarse(structure.step_choice(), p);
      const double          tip_force   = structure.tip_force();
      const Eigen::Vector3d cavity_rest = structure.structure().attachment_motion().position_world;

      // Checkpoints (README "Checkpoint and restart"): the sweep's file holds the finished
      // points (rank 0 writes it with the results file); a branch in progress has its own file,
      // written by the rank that runs it at its cycle ends and between its points. Started again
      // with the same command, the sweep takes the finished points from the sweep's file and
      // continues each branch from its file.
      Checkpointer checkpointer(*checkpoint_options, run, true);
      const bool   checkpointing = checkpointer.periodic() || checkpointer.restarting();
      std::size_t  n_resumed     = 0; // points taken from the sweep's checkpoint
      if (checkpointer.restarting())
      {
        StateArchive                     a = checkpointer.restored();
        std::vector<std::vector<double>> finished;
        a(finished);
        a.expect_end();
        for (const auto& numbers : finished)
          (void)results.set_packed(numbers);
        n_resumed = finished.size();
      }
      const auto save_finished = [&](StateArchive& a) {
        std::vector<std::vector<double>> finished;
        for (std::size_t k = 0; k < results.plan().size(); ++k)
          if (results.result(k))
            finished.push_back(results.packed(k));
        a(finished);
      };

      Progress progress("sweep " + p.structure.model + " (" + std::to_string(results.plan().size()) + " points" +
                          (n_ranks > 1 ? ", " + std::to_string(n_ranks) + " ranks" : "") + ")",
                        run.quiet() || run.json() || rank != 0);

      // Rank 0's file: rewritten whenever it holds points it has not written yet.
      std::size_t n_written     = 0;
      const auto  write_results = [&] {
        if (rank != 0 || results.n_done() == n_written)
          return;
        if (!run.output_path().empty())
          results.write(run.output_path(), run.record(), p.structure.model, tip_force);
        if (checkpointing)
          checkpointer.write(save_finished);
        n_written = results.n_done();
      };

      std::string        failure; // this rank's RunFailure
      std::exception_ptr error;   // this rank's other error, rethrown once the ranks have stopped
      Ending             ending = Ending::done;
      std::size_t        n_mine = 0; // points this rank computed
      double             busy_s = 0.0;
      std::vector<double> accounts; // every rank's n_account_fields numbers, rank by rank
      {
        WorkQueue      queue(branches.size());
        MessagesToRoot messages;
        std::vector<std::size_t> received(n_ranks, 0); // rank 0: points that came from each rank

        const auto receive_points = [&] {
          messages.receive([&](const unsigned int source, std::vector<double>&& numbers) {
            (void)results.set_packed(numbers);
            ++received[source];
          });
        };
        // What rank 0 does while it waits: take in the others' points and keep the file current.
        // An error here (the file) must not leave the wait, or the others would wait for ever.
        const auto while_waiting = [&] {
          if (rank != 0)
            return;
          try
          {
            receive_points();
            write_results();
          }
          catch (...)
          {
            if (!error && failure.empty())
            {
              error  = std::current_exception();
              ending = Ending::error;
            }
          }
        };
        const auto on_progress = [&](const double f) {
          // Rank 0 receives during its own points too, so that the others' sends and their
          // atomics on rank 0's counter always make progress; it writes after the point.
          if (rank == 0)
            receive_points();
          progress.update((static_cast<double>(results.n_done()) + f) / static_cast<double>(results.plan().size()));
        };

        // A point finished here (or found in its branch's file): to rank 0, which writes it.
        const auto deliver = [&](const std::size_t k) {
          if (rank == 0)
          {
            receive_points();
            write_results();
          }
          else
            messages.send(results.packed(k));
          ++n_mine; // counted once sent: rank 0 waits for this many of this rank's points
        };
        std::optional<Clock::time_point> point_started;
        try
        {
          while (const std::optional<std::size_t> branch = queue.take())
          {
            const std::vector<std::size_t>& points = branches[*branch];
            const std::string               path   = branch_path(checkpointer, *branch);
            // The branch's file: the points of the branch finished (packed), the next one, and
            // the state, inside that point (in_point) or before it.
            std::uint64_t                    next     = 0;
            bool                             in_point = false;
            std::vector<std::vector<double>> branch_done;
            std::optional<StateArchive>      resume;
            if (const auto bytes = checkpointing ? checkpointer.read_if_present(path) : std::nullopt)
            {
              resume.emplace(StateArchive::for_loading(*bytes));
              (*resume)(next, in_point, branch_done);
              for (const auto& numbers : branch_done) // finished, perhaps not yet written by rank 0
                deliver(results.set_packed(numbers));
              if (!in_point)
              {
                structure.checkpoint(*resume);
                resume->expect_end();
              }
            }
            else
            {
              bool all_done = true;
              for (const std::size_t k : points)
                all_done = all_done && results.result(k).has_value();
              if (all_done)
                continue; // finished before the sweep was stopped
            }
            const auto save_branch = [&](StateArchive& a, const std::uint64_t j, const bool inside) {
              std::uint64_t at = j;
              bool          in = inside;
              a(at, in, branch_done);
            };
            for (std::uint64_t j = next; j < points.size(); ++j)
            {
              const std::size_t k = points[j];
              point_started       = Clock::now();
              const coupling::SweepPoint& s = results.plan()[k];
              PointCheckpoint             checkpoint;
              if (resume && in_point && j == next)
                checkpoint.restore = &*resume;
              if (checkpointing)
                checkpoint.at_cycle_end = [&](const std::function<void(StateArchive&)>& save_point) {
                  checkpointer.poll(
                    [&](StateArchive& a) {
                      save_branch(a, j, true);
                      save_point(a);
                    },
                    {}, path);
                };
              const coupling::PointResult r = structure.run(s.frequency, s.fresh_start, on_progress, {}, checkpoint);
              busy_s += seconds_since(*point_started);
              point_started.reset();
              results.set(k, r);
              branch_done.push_back(results.packed(k));
              // Between the points of a continuation: the state the next one starts from.
              if (checkpointing && j + 1 < points.size())
                checkpointer.write(
                  [&](StateArchive& a) {
                    save_branch(a, j + 1, false);
                    structure.checkpoint(a);
                  },
                  path);
              deliver(k);
            }
            if (checkpointing)
              std::remove(path.c_str()); // its points are delivered
          }
        }
        catch (const Interrupted&)
        {
          ending = Ending::interrupted; // its branch's file is written; rank 0 writes the rest below
        }
        catch (const RunFailure& e)
        {
          failure = e.what();
          ending  = Ending::unstable;
        }
        catch (...)
        {
          error  = std::current_exception();
          ending = Ending::error;
        }
        if (point_started)
          busy_s += seconds_since(*point_started);
        if (ending != Ending::done)
          queue.close(); // the others take no more work

        // Every rank has stopped taking work once this returns (it is the end of the slowest).
        const auto worst = static_cast<Ending>(max_over_ranks_idly(static_cast<int>(ending), while_waiting));
        if (ending == Ending::done && worst != Ending::done && worst != Ending::interrupted)
          failure =
            worst == Ending::unstable ? "another rank's point went unstable" : "another rank stopped with an error";
        accounts = gather_from_ranks_idly(
          {static_cast<double>(n_mine), busy_s, process_cpu_seconds() - cpu_at_start, seconds_since(started)},
          while_waiting);
        if (rank == 0)
          wait_idly(
            [&] {
              while_waiting();
              for (unsigned int r = 1; r < n_ranks; ++r)
                if (static_cast<double>(received[r]) < accounts[r * n_account_fields])
                  return false;
              return true;
            },
            {});
        else
          wait_idly([&] { return messages.all_sent(); });
        barrier_idly(); // so that freeing the queue's window (collective) finds everyone there
      }
      write_results();
      progress.finish();

      std::size_t n_done = 0;
      for (unsigned int r = 0; r < n_ranks; ++r)
        n_done += static_cast<std::size_t>(accounts[r * n_account_fields]);
      if (rank == 0)
        write_sweep_uff(*uff, results, tip_force, cavity_rest, p.structure.model);
      if (error)
        std::rethrow_exception(error);
      if (!failure.empty())
        throw RunFailure(failure + " (the results file keeps the " + std::to_string(n_done) + " points finished)");
      if (ending == Ending::interrupted)
        checkpointer.throw_interrupted();
      // Complete: the results file supersedes the checkpoint.
      if (rank == 0 && checkpointing && results.n_done() == results.plan().size())
        std::remove(checkpointer.path().c_str());

      JsonObject summary = results.summary();
      structure.add_resolution(summary);
      summary.add("model", p.structure.model)
        .add("mode", p.sweep.mode)
        .add("tip_force_n", tip_force)
        .add("ranks", static_cast<unsigned long long>(n_ranks))
        .add("resumed_points", static_cast<unsigned long long>(n_resumed));
      // Each rank's share: points computed, seconds in them, and the process's CPU seconds and
      // the wall seconds of the command (both up to the end of its wait for the others' work).
      const char* account_keys[n_account_fields] = {"rank_points", "rank_busy_s", "rank_cpu_s", "rank_wall_s"};
      for (std::size_t field = 0; field < n_account_fields; ++field)
      {
        std::vector<double> per_rank(n_ranks);
        for (unsigned int r = 0; r < n_ranks; ++r)
          per_rank[r] = accounts[r * n_account_fields + field];
        summary.add(account_keys[field], per_rank);
      }
      if (rank == 0)
        run.print_summary(summary);
      if (rank == 0 && !run.json() && !run.quiet())
        results.print_table(std::cout);
    });
  }
} // namespace pdamp
