#include "apps/lammps_peer.h"

#include "apps/run_context.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace pdamp
{
  bool lammps_available() { return std::system("command -v lmp >/dev/null 2>&1") == 0; }

  LammpsRun run_lammps(const std::string& deck, const std::string& data_file, const double diameter,
                       const double dt, const double settle, const double duration)
  {
    char        dir_template[] = "/tmp/pdamp-lammps-XXXXXX";
    const char* dir            = mkdtemp(dir_template);
    if (dir == nullptr)
      throw RunFailure("bench: cannot make a scratch directory for LAMMPS");
    const std::string d     = dir;
    const long        nrun  = std::lround(duration / dt);
    // Skin 0.025 d of the fill's spheres: the peers' tuning found it best or within noise.
    char vars[512];
    std::snprintf(vars, sizeof vars, "-var data '%s' -var dt %.17g -var skin %.6g -var tsettle %.17g -var nrun %ld",
                  data_file.c_str(), dt, 0.025 * diameter, settle, nrun);
    // Two runs: diag 0 for the timing (LAMMPS as used in production), diag 1 for the power (its
    // per-step variables cost more than the physics for small fills).
    for (const char* diag : {"0", "1"})
    {
      const std::string cmd = "cd '" + d + "' && OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 "
                              "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 lmp -in '" + deck + "' " + vars + " -var diag " +
                              diag + " -var out power.txt -log log" + diag + ".txt -screen none >/dev/null 2>&1";
      if (std::system(cmd.c_str()) != 0)
        throw RunFailure("bench: LAMMPS failed; its log is " + d + "/log" + diag + ".txt");
    }

    // The last "Loop time" is the shaking run's.
    std::ifstream log(d + "/log0.txt");
    LammpsRun     r;
    std::string   line;
    std::smatch   m;
    const std::regex loop("Loop time of ([0-9.eE+-]+) on 1 procs for ([0-9]+) steps");
    while (std::getline(log, line))
      if (std::regex_search(line, m, loop))
        r.us_per_step = 1e6 * std::stod(m[1]) / std::stod(m[2]);
    std::ifstream power(d + "/power.txt");
    while (std::getline(power, line))
      if (!line.empty() && line[0] != '#')
      {
        std::istringstream in(line);
        long               step = 0;
        in >> step >> r.power_w;
      }
    if (!(r.us_per_step > 0.0) || !std::isfinite(r.power_w))
      throw RunFailure("bench: cannot read LAMMPS' timing or power in " + d);
    if (std::system(("rm -rf '" + d + "'").c_str()) != 0)
      std::fprintf(stderr, "pdamp: warning: could not remove %s\n", d.c_str());
    return r;
  }
} // namespace pdamp
