#pragma once
/**
 * @file run_context.h
 * @brief What every subcommand shares: the options `CASE.prm`, `--set`, `--json`, `-o`,
 * `--quiet`, `--seed`, and, once parsed, the effective parameters, the results file and the
 * stdout discipline (with `--json`, one JSON object and nothing else on stdout).
 */
#include "core/errors.h"
#include "coupling/case_parameters.h"
#include "apps/output/json.h"
#include "apps/setup/parameter_file.h"
#include "apps/output/results_file.h"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI
{
  class App;
}

namespace pdamp
{
  /** @brief The common options as CLI11 fills them. */
  struct CommonOptions
  {
    std::string                 case_file;  ///< optional `CASE.prm`
    std::vector<std::string>    overrides;  ///< `--set section/key=value`, in order
    bool                        json = false;
    std::string                 output;     ///< `-o FILE.h5`; empty: no results file
    bool                        quiet = false;
    std::optional<unsigned int> seed;       ///< `--seed N`: same as `--set particles/seed=N`, applied last
  };

  /** @brief Register the common options on a subcommand. */
  void add_common_options(CLI::App& command, CommonOptions& options);

  /** @brief The parsed, validated parameters and the outputs of one subcommand run. */
  class RunContext
  {
  public:
    /**
     * @brief Parse the case file and overrides and validate them (throws UsageError).
     * @param[in] command      the subcommand's name, stored in the results file
     * @param[in] command_line the whole command line, stored in the results file
     */
    RunContext(const CommonOptions& options, std::string command, std::string command_line);
    /**
     * @brief Closes the results file, except while an exception unwinds the stack: deal.II's
     * HDF5::File aborts the program (MPI_Abort) when it is destroyed then, so the open file is
     * handed to close_abandoned_results(), which main() calls once the exception is caught.
     */
    ~RunContext();
    RunContext(const RunContext&)            = delete;
    RunContext& operator=(const RunContext&) = delete;

    /**
     * @brief Close a results file left open by a RunContext that an exception destroyed; what
     * it holds stays readable (every write is complete when it returns). Call it in a catch
     * handler, not while unwinding.
     */
    static void close_abandoned_results();

    const coupling::CaseParameters& parameters() const { return file_.values(); }
    const ParameterFile&  parameter_file() const { return file_; }
    bool                  json() const { return options_.json; }
    bool                  quiet() const { return options_.quiet; }

    /** @brief The results file of `-o`, created on first use; nullptr without `-o`. */
    ResultsFile* results();
    /**
     * @brief Close the results file of `-o` now (a later results() makes a new one). Call it
     * when what it holds is final, before a command goes on to fail in another way.
     */
    void close_results() { results_.reset(); }
    /** @brief The path of `-o` (empty without it). */
    const std::string& output_path() const { return options_.output; }
    /** @brief What every results file of this run records (command, parameters, seed). */
    RunRecord record() const;

    /** @brief Print the run's summary on stdout as one JSON object line (only with `--json`). */
    void print_summary(const JsonObject& summary) const;

  private:
    CommonOptions                options_;
    std::string                  command_;
    std::string                  command_line_;
    ParameterFile                file_;
    std::unique_ptr<ResultsFile> results_;
  };
} // namespace pdamp
