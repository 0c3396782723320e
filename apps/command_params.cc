// `pdamp params`: the effective parameter set, as a re-readable .prm (default) or JSON.
#include "apps/commands.h"
#include "apps/run_context.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace pdamp
{
  void register_params_command(CLI::App& app, const std::string& command_line)
  {
    auto* command = app.add_subcommand("params", "Print every parameter with its value, default, unit and help");
    auto  options = std::make_shared<CommonOptions>();
    add_common_options(*command, *options);
    command->callback([options, command_line] {
      RunContext run(*options, "params", command_line);
      // -o stores the same set as a results file (root attributes only): a record of a case.
      // Created first, so that a bad path fails before anything is printed.
      run.results();
      if (run.json())
        run.parameter_file().print_json(std::cout);
      else
        run.parameter_file().print_prm(std::cout);
    });
  }
} // namespace pdamp
