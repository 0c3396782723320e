// `pdamp validate olson2003`, `pdamp study speed-accuracy` and `pdamp compare CASE.prm`: the study scripts of scripts/ run with
// this program as their pdamp. The studies are sequences of sweeps plus figures and tables,
// which matplotlib draws; so they are Python (scripts/validate_olson2003.py,
// scripts/compare_models.py) and these subcommands hand over to them with every further
// argument. Their own --help is the scripts': `pdamp validate olson2003 --help`, `pdamp study
// speed-accuracy --help` and `pdamp compare --help` print the script's options (CLI11's help
// flag is off on these subcommands, so --help reaches the script).
#include "apps/commands/commands.h"
#include "apps/setup/parameter_file.h"

#include <CLI/CLI.hpp>

#include <limits.h>
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace pdamp
{
  namespace
  {
    std::string own_path()
    {
      char       buffer[PATH_MAX];
      const auto n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
      if (n <= 0)
        return "pdamp";
      buffer[n] = '\0';
      return buffer;
    }

    [[noreturn]] void hand_over(const std::string& script, std::vector<std::string> args)
    {
      const std::string path = std::string(PDAMP_SOURCE_DIR) + "/scripts/" + script;
      if (access(path.c_str(), R_OK) != 0)
        throw UsageError(script + ": not found beside the sources this pdamp was built from (" + path + ")");
      args.insert(args.begin(), {"/usr/bin/python3", path, "--pdamp", own_path()});
      std::vector<char*> argv;
      for (auto& a : args)
        argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      throw UsageError("cannot start /usr/bin/python3 for " + script);
    }
    /**
     * @brief Without its positional: with -h/--help, this subcommand's help and where the
     * script's options are (exit 0); else the positional is missing (exit 2).
     */
    void say_what_to_run(const CLI::App& command, const char* positional, const char* choices, const char* example)
    {
      for (const std::string& a : command.remaining())
        if (a == "-h" || a == "--help")
        {
          std::cout << command.help() << "The options: pdamp " << example << " --help\n";
          throw CLI::Success();
        }
      throw UsageError(std::string(positional) + ": required (" + choices + ")");
    }
  } // namespace

  void register_study_commands(CLI::App& app, const std::string& /*command_line*/)
  {
    auto* validate = app.add_subcommand(
      "validate", "Run a validation set: `olson2003` sweeps the paper's cases and writes Figs. 4-7 and a table");
    auto suite = std::make_shared<std::string>();
    validate->set_help_flag(); // --help goes to the script with the rest
    validate->add_option("SUITE", *suite, "Validation set (olson2003); `pdamp validate olson2003 --help`: its options");
    validate->allow_extras();
    validate->prefix_command(); // everything after SUITE goes to the script untouched
    validate->callback([validate, suite] {
      if (suite->empty())
        say_what_to_run(*validate, "SUITE", "olson2003", "validate olson2003");
      if (*suite != "olson2003")
        throw UsageError("SUITE = " + *suite + ": the validation sets are: olson2003");
      hand_over("validate_olson2003.py", validate->remaining());
    });

    auto* study = app.add_subcommand(
      "study", "Run a study: `speed-accuracy` charts error against cost for each method (docs/speed-accuracy/)");
    auto name = std::make_shared<std::string>();
    study->set_help_flag();
    study->add_option("STUDY", *name, "Study (speed-accuracy); `pdamp study speed-accuracy --help`: its options");
    study->allow_extras();
    study->prefix_command();
    study->callback([study, name] {
      if (name->empty())
        say_what_to_run(*study, "STUDY", "speed-accuracy", "study speed-accuracy");
      if (*name != "speed-accuracy")
        throw UsageError("STUDY = " + *name + ": the studies are: speed-accuracy");
      hand_over("speed_accuracy.py", study->remaining());
    });

    auto* compare = app.add_subcommand(
      "compare", "The same case on several structure models (lumped, eb-modal, solid-modal), overlaid, with a table");
    compare->set_help_flag(); // `pdamp compare --help`: compare_models.py's options
    compare->allow_extras();
    compare->prefix_command();
    compare->callback([compare] { hand_over("compare_models.py", compare->remaining()); });
  }
} // namespace pdamp
