#pragma once
// Runs the pdamp program as a user would and captures exit code, stdout and stderr.
#include <array>
#include <cmath>
#include <regex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace pdamp::testing
{
  struct Outcome
  {
    int         exit_code = -1;
    std::string out;
    std::string err;
  };

  /// A fresh scratch directory for one test, removed by nobody: the build tree is disposable.
  inline std::string scratch_dir(const std::string& name)
  {
    const std::string dir = std::string(PDAMP_TEST_SCRATCH) + "/" + name;
    const std::string cmd = "rm -rf '" + dir + "' && mkdir -p '" + dir + "'";
    if (std::system(cmd.c_str()) != 0)
      throw std::runtime_error("cannot make " + dir);
    return dir;
  }

  inline std::string read_file(const std::string& path)
  {
    std::ifstream     in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  inline void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

  /// `command` is passed to /bin/sh; quote as in a shell.
  inline Outcome run_shell(const std::string& command)
  {
    const std::string err_path = std::string(PDAMP_TEST_SCRATCH) + "/stderr." + std::to_string(getpid());
    const std::string cmd      = command + " 2>'" + err_path + "' </dev/null";
    Outcome           outcome;
    FILE*             pipe = popen(cmd.c_str(), "r");
    if (pipe == nullptr)
      return outcome;
    std::array<char, 4096> buffer{};
    for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;)
      outcome.out.append(buffer.data(), n);
    const int status  = pclose(pipe);
    outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    outcome.err       = read_file(err_path);
    std::remove(err_path.c_str());
    return outcome;
  }

  /// `args` is passed to /bin/sh after the program's path; quote as in a shell.
  inline Outcome run_pdamp(const std::string& args) { return run_shell(std::string(PDAMP_BINARY) + " " + args); }

  /// The program under `mpirun -np n` (as root, as in CI; --oversubscribe for n above the cores).
  inline Outcome run_pdamp_mpi(const unsigned int n, const std::string& args)
  {
    return run_shell("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
                     "mpirun -np " + std::to_string(n) + " " + std::string(PDAMP_BINARY) + " " + args);
  }

  /// The first number after `"key":` in a JSON line (the summaries are flat where we look).
  inline double json_number(const std::string& json, const std::string& key)
  {
    std::smatch m;
    if (!std::regex_search(json, m, std::regex("\"" + key + "\":\\[?([-+0-9.eE]+)")))
      return NAN;
    return std::stod(m[1]);
  }

  /// The text of the JSON array under `key` (between the brackets), "" when absent.
  inline std::string json_array_text(const std::string& json, const std::string& key)
  {
    const std::string tag = "\"" + key + "\":[";
    const auto        at  = json.find(tag);
    if (at == std::string::npos)
      return "";
    const auto from = at + tag.size();
    return json.substr(from, json.find(']', from) - from);
  }

  /// The numbers of the JSON array under `key`.
  inline std::vector<double> json_array(const std::string& json, const std::string& key)
  {
    std::vector<double> values;
    std::stringstream   in(json_array_text(json, key));
    for (std::string item; std::getline(in, item, ',');)
      values.push_back(std::stod(item));
    return values;
  }
} // namespace pdamp::testing
