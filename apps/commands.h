#pragma once
/**
 * @file commands.h
 * @brief One registration function per subcommand (one file each, apps/command_*.cc). Each adds
 * its CLI11 subcommand with the common options and the callback that runs it.
 */
#include <string>

namespace CLI
{
  class App;
}

namespace pdamp
{
  /** @brief `pdamp params [CASE.prm]`: every parameter with value, default, unit and help. */
  void register_params_command(CLI::App& app, const std::string& command_line);
} // namespace pdamp
