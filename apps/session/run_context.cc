#include "apps/session/run_context.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

namespace pdamp
{
  namespace
  {
    /// The results file of a RunContext that an exception destroyed, until main() closes it.
    std::unique_ptr<ResultsFile>& abandoned_results()
    {
      static std::unique_ptr<ResultsFile> file;
      return file;
    }
  } // namespace

  RunContext::~RunContext()
  {
    if (results_ && std::uncaught_exceptions() > 0)
      abandoned_results() = std::move(results_);
  }

  void RunContext::close_abandoned_results() { abandoned_results().reset(); }

  void add_common_options(CLI::App& command, CommonOptions& options)
  {
    command.add_option("CASE.prm", options.case_file, "Case file (deal.II .prm); without it: built-in defaults");
    command.add_option("--set", options.overrides, "Override one entry: --set section/key=value (repeatable)")
      ->type_name("SECTION/KEY=VALUE")
      ->allow_extra_args(false);
    command.add_flag("--json", options.json, "Print one JSON object with the summary on stdout, nothing else");
    command.add_option("-o,--output", options.output, "Write results to this HDF5 file")->type_name("FILE.h5");
    command.add_flag("-q,--quiet", options.quiet, "No progress on stderr");
    command.add_option("--seed", options.seed, "Seed of every random choice (= --set particles/seed=N)")
      ->type_name("N");
  }

  RunContext::RunContext(const CommonOptions& options, std::string command, std::string command_line)
    : options_(options)
    , command_(std::move(command))
    , command_line_(std::move(command_line))
  {
    if (!options_.case_file.empty())
      file_.parse_file(options_.case_file);
    for (const auto& assignment : options_.overrides)
      file_.set(assignment);
    if (options_.seed)
      file_.set("particles/seed=" + std::to_string(*options_.seed));
    file_.validate();
    // An output that cannot be written is bad input: found now, before any work (a sweep writes
    // its file only after its first point).
    if (!options_.output.empty())
      check_results_path(options_.output);
  }

  ResultsFile* RunContext::results()
  {
    if (options_.output.empty())
      return nullptr;
    if (!results_)
      results_ = std::make_unique<ResultsFile>(options_.output, record());
    return results_.get();
  }

  RunRecord RunContext::record() const
  {
    RunRecord record;
    record.command        = command_;
    record.command_line   = command_line_;
    record.parameters_prm = file_.effective_prm();
    record.seed           = file_.values().particles.seed;
    return record;
  }

  void RunContext::print_summary(const JsonObject& summary) const
  {
    if (options_.json)
      std::cout << summary.str() << std::endl;
  }
} // namespace pdamp
