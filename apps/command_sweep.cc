// `pdamp sweep`: stepped sine over sweep/frequencies (coupling/sweep_plan.h). Fresh points (the
// paper) or continuation up / down / both (the test's increasing and decreasing sweeps). Under
// `mpirun -np N` the branches are shared round-robin among the ranks; the results are merged
// after every round and rank 0 rewrites the results file, so an interrupted sweep keeps every
// round it finished.
#include "apps/commands.h"
#include "apps/damped_structure.h"
#include "apps/mpi_session.h"
#include "apps/progress.h"
#include "apps/run_context.h"
#include "apps/sweep_results.h"
#include "apps/uff_export.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>

namespace pdamp
{
  namespace
  {
    /** @brief This rank's points, with one structure + fill per branch. */
    class RankWork
    {
    public:
      RankWork(const CaseParameters& p, const std::vector<coupling::SweepPoint>& plan,
               std::vector<std::size_t> mine)
        : p_(p)
        , plan_(plan)
        , mine_(std::move(mine))
      {}

      std::size_t size() const { return mine_.size(); }
      std::size_t point(const std::size_t i) const { return mine_[i]; }

      coupling::PointResult run(const std::size_t i, const std::function<void(double)>& progress)
      {
        const coupling::SweepPoint& s = plan_[mine_[i]];
        // One case per rank: the fill settles once and every fresh point copies the settled bed.
        if (!case_)
          case_.emplace(p_);
        return case_->run(s.frequency, s.fresh_start, progress);
      }

    private:
      const CaseParameters&                   p_;
      const std::vector<coupling::SweepPoint>& plan_;
      std::vector<std::size_t>                mine_;
      std::optional<DampedStructure>              case_;
    };
  } // namespace

  void register_sweep_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("sweep", "Stepped-sine sweep of the structure and damper over sweep/frequencies");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    auto uff = std::make_shared<std::string>();
    add_uff_option(*command, *uff);
    command->callback([options, command_line, uff] {
      if (launched_as_several_ranks())
        require_mpi();
      const unsigned int rank = mpi_rank(), n_ranks = mpi_size();
      CommonOptions      mine = *options;
      if (rank != 0) // one voice: rank 0 prints and writes
        mine.quiet = true;
      RunContext            run(mine, "sweep", command_line);
      const CaseParameters& p = run.parameters();

      SweepResults results(coupling::plan_sweep(p.sweep.frequency_list(), p.sweep.mode));
      RankWork     work(p, results.plan(), coupling::points_of_rank(results.plan(), rank, n_ranks));
      // Built once up front so that a bad case fails before any point runs.
      const DampedStructure probe(p);
      const double      tip_force = probe.tip_force();

      std::size_t rounds = work.size();
      {
        // The longest list sets the number of rounds (a sum of one-hot slots gives the max).
        std::vector<double> sizes(n_ranks, 0.0);
        sizes[rank] = static_cast<double>(work.size());
        sum_over_ranks(sizes);
        rounds = static_cast<std::size_t>(*std::max_element(sizes.begin(), sizes.end()));
      }

      Progress progress("sweep " + p.structure.model + " (" + std::to_string(results.plan().size()) + " points" +
                          (n_ranks > 1 ? ", " + std::to_string(n_ranks) + " ranks" : "") + ")",
                        run.quiet() || run.json() || rank != 0);
      std::string failure;
      for (std::size_t round = 0; round < rounds && failure.empty(); ++round)
      {
        // A rank whose point fails says so in the merge, so that every rank stops together.
        std::vector<double> failed = {0.0};
        if (round < work.size())
        {
          try
          {
            const auto r = work.run(round, [&](const double f) {
              progress.update((static_cast<double>(round) + f) / static_cast<double>(rounds));
            });
            results.set(work.point(round), r);
          }
          catch (const RunFailure& e)
          {
            failure   = e.what();
            failed[0] = 1.0;
          }
        }
        sum_over_ranks(failed);
        results.merge_over_ranks();
        if (rank == 0 && !run.output_path().empty() && results.n_done() > 0)
          results.write(run.output_path(), run.record(), p.structure.model, tip_force);
        if (failed[0] > 0.0 && failure.empty())
          failure = "another rank's point went unstable";
      }
      progress.finish();
      if (rank == 0)
        write_sweep_uff(*uff, results, probe, p.structure.model);
      if (!failure.empty())
        throw RunFailure(failure + " (the results file keeps the " + std::to_string(results.n_done()) +
                         " points finished)");

      JsonObject summary = results.summary();
      summary.add("model", p.structure.model)
        .add("mode", p.sweep.mode)
        .add("tip_force_n", tip_force)
        .add("ranks", static_cast<unsigned long long>(n_ranks));
      if (rank == 0)
        run.print_summary(summary);
      if (rank == 0 && !run.json() && !run.quiet())
        results.print_table(std::cout);
    });
  }
} // namespace pdamp
