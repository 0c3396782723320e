// `pdamp characterize`: the case's fill in the cavity alone, shaken z = A (1 - cos w t) over the grid
// characterize/gamma x characterize/frequencies, each cell from the settled fill and (with
// characterize/thrown) from a thrown one, an ensemble of characterize/seeds fills; its apparent
// mass, loss factor and dissipated power (coupling/fill_characterization.h). The cells are
// independent jobs over the MPI ranks (apps/session/job_runner.h); rank 0 rewrites the results
// file as they finish; --checkpoint-every keeps the finished cells for a restart, and SIGINT or
// SIGTERM stops at the next safe point of the running cells with the finished ones written.
#include "apps/commands/commands.h"
#include "apps/output/characterization_results.h"
#include "apps/session/checkpointing.h"
#include "apps/session/job_runner.h"
#include "apps/session/mpi_session.h"
#include "apps/session/progress.h"
#include "apps/session/run_context.h"
#include "coupling/fill_characterization.h"
#include "coupling/shaken_cavity.h"
#include "coupling/step_choice.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <utility>

namespace pdamp
{
  namespace
  {
    /** @brief The grid on one rank: its share of the cells, rank 0 all the results. */
    class Characterization : public JobStudy
    {
    public:
      Characterization(RunContext& run, const CheckpointOptions& checkpoint_options)
        // First, so that the accounts include the checks below (checkpointer_ is only referred
        // to until the round).
        : runner_(*this, checkpointer_, "cell")
        , run_(run)
        , p_(run.parameters())
        , results_(CharacterizationResults::plan_of(p_.characterize))
        , checkpointer_(checkpoint_options, run, true)
      {
        if (p_.particles.count == 0 || p_.particles.model == dem::FillModel::rigid)
          throw UsageError("particles/count = " + std::to_string(p_.particles.count) +
                           (p_.particles.model == dem::FillModel::rigid ? " with particles/model = rigid" : "") +
                           ": characterize needs a simulated fill");
        // Every cell's step is checked before any work: the fastest impact grows with the
        // cavity's speed A w = Gamma g / w, so a grid can be fine at one corner and refused at another.
        try
        {
          (void)coupling::settling_rules(p_.time);
        }
        catch (const std::invalid_argument& e)
        {
          throw UsageError(e.what());
        }
        std::set<std::pair<double, double>> checked;
        double                              finest = std::numeric_limits<double>::infinity();
        for (const coupling::CharacterizationCell& c : results_.plan())
          if (checked.insert({c.gamma, c.frequency_hz}).second)
            finest = std::min(finest, coupling::assemble_shaken_cavity(coupling::cell_case(p_, c)).step.dt);
        // One step for the whole map, with time/dt = auto the finest any cell needs: a fill
        // settles once per seed and step (coupling::SettledFills) and every cell shakes a copy;
        // with a step per cell it would settle again for each. Settling is what small spheres
        // cost: 64 x 0.79 mm on the floor roll on and settle for time/settle_max, 2 s, longer
        // than a cell shakes (docs/design-chart/README.md, Cost).
        if (p_.time.dt_auto)
        {
          p_.time.dt      = finest;
          p_.time.dt_auto = false;
        }
        if (const std::optional<StudyCheckpoint> c = runner_.restored())
        {
          results_ = CharacterizationResults(CharacterizationResults::unpack_plan(c->plan));
          for (const auto& numbers : c->finished)
            (void)results_.set_packed(numbers);
          n_resumed_ = c->finished.size();
        }
      }

      void run_all()
      {
        runner_.warn_if_ranks_idle(results_.plan().size(), "cells");
        progress_.emplace("characterize " + std::to_string(p_.particles.count) + " spheres" +
                            (runner_.n_ranks() > 1 ? " (" + std::to_string(runner_.n_ranks()) + " ranks)" : ""),
                          run_.quiet() || run_.json() || runner_.rank() != 0);
        std::vector<std::size_t> pending;
        for (std::size_t k = 0; k < results_.plan().size(); ++k)
          if (!results_.result(k))
            pending.push_back(k);
        (void)runner_.run_round(pending.size(), [&](const std::size_t u) { run_job(pending[u]); });
        runner_.finish();
        progress_->finish();
      }

      void finish()
      {
        runner_.rethrow_error();
        const std::vector<coupling::CellEstimate> cells = results_.cells();
        if (runner_.rank() == 0 && !cells.empty())
          coupling::warn_if_under_resolved(results_.under_resolved_contacts(), cells.front().dt_s, run_.quiet());
        runner_.throw_if_stopped("cells");
        runner_.remove_checkpoint_if_complete(results_.n_done() == results_.plan().size());
        JsonObject summary = results_.summary();
        summary.add("ranks", static_cast<unsigned long long>(runner_.n_ranks()))
          .add("resumed_jobs", static_cast<unsigned long long>(n_resumed_));
        runner_.add_accounts(summary);
        if (runner_.rank() == 0)
          run_.print_summary(summary);
        if (runner_.rank() == 0 && !run_.json() && !run_.quiet())
          results_.print_table(std::cout);
      }

      // JobStudy
      std::size_t n_finished() const override { return results_.n_done(); }
      void        accept(std::vector<double>&& packed) override { (void)results_.set_packed(packed); }
      void        write_results_file() override
      {
        if (!run_.output_path().empty())
          results_.write(run_.output_path(), run_.record());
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
      void run_job(const std::size_t k)
      {
        const coupling::CellEstimate e = runner_.timed([&] { return coupling::run_cell(p_, results_.plan()[k], settled_, stop_at_signal()); });
        results_.set(k, e);
        runner_.deliver(results_.packed(k));
        progress_->update(static_cast<double>(results_.n_done()) / static_cast<double>(results_.plan().size()));
      }

      /// At a cell's safe points: the others' results taken in, and a signal ends the cell (the
      /// finished ones are kept; a cell is the unit a restart resumes).
      std::function<void()> stop_at_signal()
      {
        return [this] {
          runner_.keep_receiving();
          if (Checkpointer::interrupted())
            checkpointer_.throw_interrupted();
        };
      }

      JobRunner               runner_;
      coupling::SettledFills  settled_; ///< this rank's settled fills
      RunContext&             run_;
      coupling::CaseParameters p_; ///< the case, its step fixed for the map
      CharacterizationResults results_;
      Checkpointer            checkpointer_;
      std::optional<Progress> progress_;
      std::size_t             n_resumed_ = 0;
    };
  } // namespace

  void register_characterize_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand(
      "characterize", "The fill alone in the shaken cavity: apparent mass and loss factor over characterize/gamma x frequencies");
    auto options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    auto checkpoint_options = std::make_shared<CheckpointOptions>();
    add_checkpoint_options(*command, *checkpoint_options);
    command->callback([options, command_line, checkpoint_options] {
      RunContext       run(study_options(*options), "characterize", command_line);
      Characterization study(run, *checkpoint_options);
      study.run_all();
      study.finish();
    });
  }
} // namespace pdamp
