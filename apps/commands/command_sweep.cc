// `pdamp sweep`: stepped sine over sweep/frequencies (coupling/sweep_plan.h). Fresh points (the
// paper), each frequency from every start of sweep/starts, or continuation up / down / both (the
// test's increasing and decreasing sweeps). The sweep runs in rounds: the grid, then the points
// coupling/sweep_rounds.h adds (other starts where outcomes differ, refinement where a curve
// bends), until a round adds none or sweep/refine_rounds is reached.
//
// Under `mpirun -np N` the rounds go through the job runner (apps/session/job_runner.h): the
// fresh points of a round are a work queue, whichever rank is free takes the next, rank 0
// included. Continuation branches stay with one rank (branch b with rank b mod N) for every
// round, because a branch's later points continue from the states its earlier ones left, which
// that rank keeps. Each rank builds its structure + fill once; rank 0 holds every point, rewrites
// the results file whenever it has new ones (an interrupted sweep keeps every point finished),
// plans each round and sends the plan to the others.
//
// `--check-step` (coupling/step_check.h): after the rounds, each curve's peak and flank point run
// again, an ensemble of fills at the sweep's step and at half of it; the runs are one more round
// of the work queue, each rank building the structures + fills it needs (one per step and fill,
// kept for the round). The check is not checkpointed: a sweep restarted in it runs it again.
#include "apps/output/case_resolution.h"
#include "apps/commands/commands.h"
#include "apps/output/sweep_results.h"
#include "apps/output/uff_export.h"
#include "apps/session/checkpointing.h"
#include "apps/session/job_runner.h"
#include "apps/session/mpi_session.h"
#include "apps/session/progress.h"
#include "apps/session/run_context.h"
#include "apps/setup/structure_builder.h"
#include "coupling/damped_structure.h"
#include "coupling/step_check.h"
#include "fem/steady_state.h"
#include "fem/structure_model.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <tuple>

namespace pdamp
{
  namespace
  {
    /** @brief One sweep on one rank: its structure, its points, its share of the work. */
    class Sweep : public JobStudy
    {
    public:
      Sweep(RunContext& run, const CheckpointOptions& checkpoint_options, const bool check_step)
        // First, so that the rank's accounts include building the structure (checkpointer_ is
        // only referred to until the first round).
        : runner_(*this, checkpointer_, "branch")
        , run_(run)
        , p_(run.parameters())
        , continuation_(coupling::is_continuation(p_.sweep.mode))
        // One structure + fill per rank for the whole sweep (for the solid, its modes are ~2 s),
        // built before any point so that a bad case fails at once, on every rank alike. A fresh
        // point resets its whole state, so the points a rank takes do not see each other.
        , structure_(p_, p_.sweep.frequency_list(), case_structure_factory(p_), case_reference_modes(p_))
        , starts_(effective_starts())
        , results_(coupling::plan_sweep(p_.sweep.frequency_list(), p_.sweep.mode,
                                        continuation_ ? std::vector<coupling::PointStart>{p_.time.start} : starts_))
        // Checkpoints (docs/reference/checkpoint.md): the sweep's file holds the plan and the
        // finished points (rank 0 writes it with the results file); a branch's round in progress
        // has its own file, written by the rank that runs it at its cycle ends and between its
        // points. Started again with the same command, the sweep takes the plan and the finished
        // points from the sweep's file and continues each branch from its file.
        , checkpointer_(checkpoint_options, run, true)
        , check_step_(check_step)
      {
        if (const std::optional<StudyCheckpoint> c = runner_.restored())
        {
          results_ = SweepResults({});
          results_.extend_packed(c->plan);
          for (const auto& numbers : c->finished)
            (void)results_.set_packed(numbers);
          n_resumed_ = c->finished.size();
        }
      }

      /** @brief The rounds, then the wait for the others and the accounts. */
      void run_all()
      {
        // A unit of the grid is a point of a fresh sweep, a branch of a continuation.
        runner_.warn_if_ranks_idle(coupling::points_by_branch(results_.plan()).size(),
                                   continuation_ ? "branches" : "points");
        if (runner_.rank() == 0 && !run_.quiet())
          coupling::warn_if_coarse(structure_.step_choice(), p_);
        progress_.emplace("sweep " + std::string(option_keyword(p_.structure.model)) +
                            (runner_.n_ranks() > 1 ? " (" + std::to_string(runner_.n_ranks()) + " ranks)" : ""),
                          run_.quiet() || run_.json() || runner_.rank() != 0);

        unsigned int round = 0;
        for (const auto& s : results_.plan())
          round = std::max(round, s.round);
        bool completed = true;
        for (;; ++round)
        {
          completed = run_round(round);
          if (!completed || round >= p_.sweep.refine_rounds)
            break;
          // Rank 0 holds every point: it plans the next round, the others take its plan.
          std::vector<double> added;
          if (runner_.rank() == 0)
          {
            const std::size_t before = results_.plan().size();
            results_.extend(coupling::next_round(results_.plan(), results_.outcomes(), starts_, {}, round + 1));
            added = results_.packed_plan(before);
          }
          added = runner_.share_from_root(added);
          if (runner_.rank() != 0)
            results_.extend_packed(added);
          if (added.empty())
            break;
          runner_.write(true);
        }
        if (completed && check_step_)
          run_step_check();
        runner_.finish();
        progress_->finish();
      }

      /** @brief After run_all(): the errors, the files and the summary. */
      void finish(const std::string& uff)
      {
        const double          tip_force   = structure_.tip_force();
        const Eigen::Vector3d cavity_rest = structure_.structure().attachment_motion().position_world;
        if (runner_.rank() == 0)
          write_sweep_uff(uff, results_, tip_force, cavity_rest, option_keyword(p_.structure.model));
        runner_.rethrow_error();
        // As `run` does: the points' fast closings are in the file per point; the warning once.
        if (runner_.rank() == 0)
          coupling::warn_if_under_resolved(results_.under_resolved_contacts(), structure_.step_choice().dt, run_.quiet());
        runner_.throw_if_stopped("points");
        runner_.remove_checkpoint_if_complete(results_.n_done() == results_.plan().size());

        JsonObject summary = results_.summary();
        add_resolution(summary, structure_);
        summary.add("model", option_keyword(p_.structure.model))
          .add("mode", option_keyword(p_.sweep.mode))
          .add("tip_force_n", tip_force)
          .add("ranks", static_cast<unsigned long long>(runner_.n_ranks()))
          .add("resumed_points", static_cast<unsigned long long>(n_resumed_));
        // Each rank's share: points computed, seconds in them, and the process's CPU seconds and
        // the wall seconds of the command (both up to the end of its wait for the others' work).
        runner_.add_accounts(summary);
        if (runner_.rank() == 0)
          run_.print_summary(summary);
        if (runner_.rank() == 0 && !run_.json() && !run_.quiet())
          results_.print_table(std::cout);
      }

      // JobStudy: what rank 0 keeps and writes.
      std::size_t n_finished() const override { return results_.n_done() + results_.step_checks().n_done(); }
      void        accept(std::vector<double>&& packed) override
      {
        if (StepCheckResults::is_packed_run(packed))
          results_.step_checks().set_packed(packed);
        else
          (void)results_.set_packed(packed);
      }
      void        write_results_file() override
      {
        if (!run_.output_path().empty())
          results_.write(run_.output_path(), run_.record(), option_keyword(p_.structure.model), structure_.tip_force(),
                         structure_.step_choice(),
                         fem::traits(structure_.model()).modal ? std::optional(structure_.mode_choice()) : std::nullopt);
      }
      std::vector<double>              packed_plan() const override { return results_.packed_plan(); }
      std::vector<std::vector<double>> packed_finished() const override
      {
        std::vector<std::vector<double>> finished;
        for (std::size_t k = 0; k < results_.plan().size(); ++k)
          if (results_.result(k))
            finished.push_back(results_.packed(k));
        return finished;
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

      /// The round's units: a branch's points of this round, finished ones included (they are
      /// skipped), so that a branch's file counts its points as the first run did. Fresh points
      /// go by the queue; a continuation branch stays with rank b mod N, which keeps its states.
      bool run_round(const unsigned int round)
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
        const auto branch_of = [&](const std::size_t u) {
          return static_cast<unsigned int>(results_.plan()[units[u].front()].branch);
        };
        return runner_.run_round(
          units.size(), [&](const std::size_t u) { run_unit(units[u]); },
          continuation_ ? std::function<unsigned int(std::size_t)>(branch_of) : std::function<unsigned int(std::size_t)>());
      }

      /// One branch's pending points of this round, in order.
      void run_unit(const std::vector<std::size_t>& points)
      {
        const bool        checkpointing = runner_.checkpointing();
        const std::string path          = runner_.unit_checkpoint_path(results_.plan()[points.front()].branch);
        // The branch's file: the points of this round finished (packed), the next one, and the
        // state, inside that point (in_point) or before it.
        std::uint64_t                    next     = 0;
        bool                             in_point = false;
        std::vector<std::vector<double>> done_here;
        std::optional<StateArchive>      resume;
        if (const auto bytes = checkpointing ? checkpointer_.read_if_present(path) : std::nullopt)
        {
          resume.emplace(StateArchive::for_loading(*bytes));
          (*resume)(next, in_point, done_here);
          for (const auto& numbers : done_here) // finished, perhaps not yet written by rank 0
            runner_.deliver(results_.packed(results_.set_packed(numbers)));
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
          coupling::PointCheckpoint checkpoint;
          if (resuming_inside)
            checkpoint.restore = &*resume;
          if (checkpointing)
            checkpoint.at_cycle_end = [&](const std::function<void(StateArchive&)>& save_point) {
              checkpointer_.poll(
                [&](StateArchive& a) {
                  save_branch(a, j, true);
                  save_point(a);
                },
                {}, path);
            };
          const coupling::PointResult r = runner_.timed([&] {
            return structure_.run(s.frequency, s.fresh_start ? s.start : coupling::PointStart::continued,
                                  [&](const double f) { on_progress(f); }, {}, checkpoint);
          });
          results_.set(k, r);
          done_here.push_back(results_.packed(k));
          if (continuation_)
            keep_state(k);
          last_run = static_cast<std::int64_t>(k);
          // Between the points of a continuation: the state the next one starts from.
          if (checkpointing && j + 1 < points.size())
            checkpointer_.write(
              [&](StateArchive& a) {
                save_branch(a, j + 1, false);
                structure_.checkpoint(a);
              },
              path);
          runner_.deliver(results_.packed(k));
        }
        if (checkpointing)
          std::remove(path.c_str()); // its points are delivered
      }

      /// The step check's round: rank 0 picks the points from the finished sweep, every rank
      /// plans the same runs, the queue hands them out.
      void run_step_check()
      {
        std::vector<double> targets;
        if (runner_.rank() == 0)
        {
          std::vector<coupling::PointResult> points;
          for (std::size_t k = 0; k < results_.plan().size(); ++k)
            points.push_back(*results_.result(k));
          targets = StepCheckResults::pack_targets(coupling::step_check_targets(results_.plan(), points, starts_));
        }
        targets = runner_.share_from_root(targets);
        std::vector<std::optional<coupling::PointResult>> points;
        for (std::size_t k = 0; k < results_.plan().size(); ++k)
          points.push_back(results_.result(k));
        const double dt = structure_.step_choice().dt;
        std::vector<coupling::StepCheckTarget> planned = StepCheckResults::unpack_targets(targets);
        const double length = coupling::step_check_run_length(planned, p_.sweep.check_time, p_.steady.batch_cycles,
                                                              fem::SteadyOptions{}.min_batches);
        results_.step_checks().plan(std::move(planned), results_.plan(), points, dt, 0.5 * dt, length);
        StepCheckResults& checks = results_.step_checks();
        (void)runner_.run_round(checks.runs().size(), [&](const std::size_t u) {
          const coupling::StepCheckRun&    run    = checks.runs()[u];
          const coupling::StepCheckTarget& target = checks.targets()[run.target];
          coupling::DampedStructure&       s      = check_structure(run.half, run.fill, target.fill_model);
          const coupling::PointResult      r      = runner_.timed([&] {
            return s.run(target.frequency, target.start, [&](const double f) { on_check_progress(u, f); });
          });
          checks.set(u, r);
          runner_.deliver(checks.packed(u));
        });
      }

      /// The structure + fill of a step-check run: the case at that step, particles/seed +
      /// fill and the checked point's fill model, built on first use; the sweep's own where it
      /// is that (a fresh start resets its state).
      coupling::DampedStructure& check_structure(const bool half, const unsigned int fill, const coupling::PointFill model)
      {
        const dem::FillModel fixed = model == coupling::PointFill::rigid ? dem::FillModel::rigid : dem::FillModel::dem;
        const double         length = results_.step_checks().run_length();
        if (!half && fill == 0 && length <= 0.0 && (model == coupling::PointFill::none || p_.particles.model == fixed))
          return structure_;
        auto& built = check_structures_[{half, fill, model}];
        if (!built)
        {
          // The sweep's step as chosen (auto chooses it from the case, not the seed), fixed.
          coupling::CaseParameters q = p_;
          q.particles.seed += fill;
          if (model != coupling::PointFill::none)
            q.particles.model = fixed;
          q.time.dt_auto = false;
          q.time.dt      = (half ? 0.5 : 1.0) * structure_.step_choice().dt;
          if (length > 0.0) // every run of a pair ends at the same time, on the same window
          {
            q.time.min = length;
            q.time.max = length;
          }
          built = std::make_unique<coupling::DampedStructure>(q, q.sweep.frequency_list(), case_structure_factory(q),
                                                              case_reference_modes(q));
        }
        return *built;
      }

      void on_check_progress(const std::size_t u, const double f)
      {
        runner_.keep_receiving();
        progress_->update((static_cast<double>(u) + f) / static_cast<double>(results_.step_checks().runs().size()));
      }

      void on_progress(const double f)
      {
        runner_.keep_receiving();
        progress_->update((static_cast<double>(results_.n_done()) + f) / static_cast<double>(results_.plan().size()));
      }

      JobRunner                          runner_;
      RunContext&                        run_;
      const coupling::CaseParameters&              p_;
      const bool                         continuation_;
      coupling::DampedStructure                    structure_;
      std::vector<coupling::PointStart>  starts_;
      SweepResults                       results_;
      Checkpointer                       checkpointer_;
      std::optional<Progress>            progress_;
      const bool                         check_step_;
      /// --check-step: the structures + fills of the other steps, fills and models, by (half, fill, model)
      std::map<std::tuple<bool, unsigned int, coupling::PointFill>, std::unique_ptr<coupling::DampedStructure>>
        check_structures_;
      std::map<std::size_t, std::string> states_;        ///< continuation: the state each point left
      std::size_t                        n_resumed_ = 0; ///< points taken from the sweep's checkpoint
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
    auto check_step = std::make_shared<bool>(false);
    command->add_flag("--check-step", *check_step,
                      "after the sweep, run each curve's peak and flank point again, 3 fills (particles/seed, +1, +2) "
                      "at the sweep's step and at half of it, and record the tip amplitude's change with its "
                      "standard error (sweep/step_check/ in the results file; not checkpointed)");
    command->callback([options, command_line, uff, checkpoint_options, check_step] {
      RunContext run(study_options(*options), "sweep", command_line);
      Sweep      sweep(run, *checkpoint_options, *check_step);
      sweep.run_all();
      sweep.finish(*uff);
    });
  }
} // namespace pdamp
