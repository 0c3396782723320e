#include "apps/session/lammps_peer.h"

#include "apps/session/run_context.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace pdamp
{
  namespace
  {
    /// A scratch directory removed when it goes out of scope.
    class ScratchDirectory
    {
    public:
      ScratchDirectory()
      {
        char dir_template[] = "/tmp/pdamp-lammps-XXXXXX";
        if (mkdtemp(dir_template) == nullptr)
          throw RunFailure("bench: cannot make a scratch directory for LAMMPS");
        path_ = dir_template;
      }
      ~ScratchDirectory()
      {
        if (std::system(("rm -rf '" + path_ + "'").c_str()) != 0)
          std::fprintf(stderr, "pdamp: warning: could not remove %s\n", path_.c_str());
      }
      ScratchDirectory(const ScratchDirectory&)            = delete;
      ScratchDirectory& operator=(const ScratchDirectory&) = delete;
      const std::string& path() const { return path_; }

    private:
      std::string path_;
    };

    /// Run the deck with `-var diag diag` in dir; its log is dir/log.txt, its power file dir/power.txt.
    void run_deck(const LammpsScene& s, const std::string& dir, const char* diag)
    {
      const long nrun = std::lround(s.duration / s.dt);
      // Skin 0.025 d of the fill's spheres: the peers' tuning found it best or within noise.
      char vars[640];
      std::snprintf(vars, sizeof vars,
                    "-var data '%s' -var dt %.17g -var skin %.6g -var tsettle %.17g -var nrun %ld -var A %.17g "
                    "-var T %.17g",
                    s.data_file.c_str(), s.dt, 0.025 * s.diameter, s.settle, nrun, s.amplitude, 1.0 / s.frequency);
      const std::string cmd = "cd '" + dir + "' && OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 "
                              "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 lmp -in '" + s.deck + "' " + vars + " -var diag " +
                              diag + " -var out power.txt -log log.txt -screen none >/dev/null 2>&1";
      if (std::system(cmd.c_str()) != 0)
      {
        // Keep the log where the user can read it: the scratch directory is removed.
        const std::string kept = "/tmp/pdamp-lammps-failed.log";
        (void)std::system(("cp '" + dir + "/log.txt' '" + kept + "' 2>/dev/null").c_str());
        throw RunFailure("bench: LAMMPS failed; its log is " + kept);
      }
    }
  } // namespace

  bool lammps_available() { return std::system("command -v lmp >/dev/null 2>&1") == 0; }

  double lammps_us_per_step(const LammpsScene& scene)
  {
    const ScratchDirectory dir;
    run_deck(scene, dir.path(), "0");
    // The last "Loop time" is the shaking run's.
    std::ifstream    log(dir.path() + "/log.txt");
    std::string      line;
    std::smatch      m;
    const std::regex loop("Loop time of ([0-9.eE+-]+) on 1 procs for ([0-9]+) steps");
    double           us_per_step = 0.0;
    while (std::getline(log, line))
      if (std::regex_search(line, m, loop))
        us_per_step = 1e6 * std::stod(m[1]) / std::stod(m[2]);
    if (!(us_per_step > 0.0))
      throw RunFailure("bench: cannot read LAMMPS' loop time in its log");
    return us_per_step;
  }

  double lammps_input_power(const LammpsScene& scene)
  {
    const ScratchDirectory dir;
    run_deck(scene, dir.path(), "1");
    std::ifstream power(dir.path() + "/power.txt");
    std::string   line;
    double        power_w = NAN;
    while (std::getline(power, line))
      if (!line.empty() && line[0] != '#')
      {
        std::istringstream in(line);
        long               step = 0;
        in >> step >> power_w;
      }
    if (!std::isfinite(power_w))
      throw RunFailure("bench: cannot read LAMMPS' power in its output");
    return power_w;
  }
} // namespace pdamp
