// Fuzz targets of the program's input that need deal.II (docs/tests.md, the `fuzz` label): case
// files (ParameterFile::parse_file), `--set section/key=value` overrides (ParameterFile::set), and
// start files through the program's fill (pdamp::coupling::initial_fill, coupling/case_fill.cc). Harness and
// options: fuzz_harness.h.
#include "fuzz_harness.h"

#include "coupling/case_fill.h"
#include "apps/setup/parameter_file.h"
#include "dem/initial_fill.h"

#include <cmath>
#include <unistd.h>

namespace
{
  using pdamp::fuzz::Finding;
  using pdamp::fuzz::Outcome;

  std::string scratch; // folder for the files the parsers read (under --findings)

  void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

  /// Documented: every failure is a UsageError with one line naming entry and value.
  Outcome rejected(const pdamp::UsageError& e)
  {
    pdamp::fuzz::check_one_line(e.what(), "UsageError");
    return Outcome::rejected;
  }

  /// A `.prm` text with each value's surrounding whitespace removed: the file format strips it
  /// (an override `key=\t.003` is stored with its tab and reads back without it, the same value).
  std::string trimmed_values(const std::string& prm)
  {
    std::istringstream in(prm);
    std::string        out;
    for (std::string line; std::getline(in, line);)
    {
      const auto eq = line.find('=');
      if (eq != std::string::npos)
      {
        const auto b = line.find_first_not_of(" \t\v\f\r", eq + 1);
        const auto e = line.find_last_not_of(" \t\v\f\r");
        line         = line.substr(0, eq + 1) + (b == std::string::npos ? "" : line.substr(b, e - b + 1));
      }
      out += line + "\n";
    }
    return out;
  }

  /// An accepted case must validate, and its effective `.prm` (what every results file stores)
  /// must read back to the same case (the same text, up to whitespace around values).
  void check_accepted(const pdamp::ParameterFile& pf)
  {
    pf.values().validate();
    const std::string effective = pf.effective_prm();
    const std::string path      = scratch + "/effective.prm";
    write(path, effective);
    try
    {
      pdamp::ParameterFile again;
      again.parse_file(path);
      again.validate();
      if (trimmed_values(again.effective_prm()) != trimmed_values(effective))
        throw Finding("the effective .prm of an accepted case reads back to another case:\n" + effective +
                      "\nread back as:\n" + again.effective_prm());
    }
    catch (const pdamp::UsageError& e)
    {
      throw Finding(std::string("the effective .prm of an accepted case is rejected: ") + e.what());
    }
  }

  Outcome check_prm(const std::string& text)
  {
    const std::string path = scratch + "/case.prm";
    write(path, text);
    pdamp::ParameterFile pf;
    try
    {
      pf.parse_file(path);
      pf.validate();
    }
    catch (const pdamp::UsageError& e)
    {
      return rejected(e);
    }
    check_accepted(pf);
    return Outcome::accepted;
  }

  Outcome check_set(const std::string& assignment)
  {
    pdamp::ParameterFile pf;
    try
    {
      pf.set(assignment);
      pf.validate();
    }
    catch (const pdamp::UsageError& e)
    {
      return rejected(e);
    }
    check_accepted(pf);
    return Outcome::accepted;
  }

  /// initial_fill with a start file: documented to give the file's spheres in the cavity frame, as
  /// many as particles/count, each inside the cavity, or to throw UsageError (unreadable or
  /// inconsistent file, spheres that do not fit). particles/count is set to what the reader
  /// finds, so that the checks past the count are reached too.
  Outcome check_fill(const std::string& text)
  {
    const std::string path = scratch + "/data.start";
    write(path, text);
    long count = 1;
    try
    {
      std::istringstream in(text);
      count = static_cast<long>(pdamp::dem::read_lammps_data(in).atoms.size());
    }
    catch (const std::runtime_error&)
    {
    }
    pdamp::ParameterFile pf;
    // The peers' cavity, which the corpus files fill.
    for (const char* s : {"cavity/length=9.45e-3", "cavity/width=6.68e-3", "cavity/height=9.45e-3"})
      pf.set(s);
    pf.set("particles/count=" + std::to_string(count));
    pf.set("particles/start_file=" + path);
    pdamp::dem::Particles p;
    try
    {
      pf.validate();
      p = pdamp::coupling::initial_fill(pf.values());
    }
    catch (const pdamp::UsageError& e)
    {
      return rejected(e);
    }
    if (static_cast<long>(p.size()) != count)
      throw Finding("initial_fill gave " + std::to_string(p.size()) + " spheres for particles/count = " +
                    std::to_string(count));
    const Eigen::Vector3d half = 0.5 * pdamp::coupling::inside_size(pf.values());
    for (std::uint32_t i = 0; i < p.size(); ++i)
    {
      const double r = p.radius[i];
      // The mass is not checked (it over- or underflows for absurd sizes), see fuzz_inputs.cc.
      if (!p.position_world[i].allFinite() || !std::isfinite(r) || !(r > 0.0))
        throw Finding("sphere " + std::to_string(i) + ": position or radius not finite and positive");
      // The documented round-off allowance of coupling/case_fill.cc: touching a wall to 1e-6 of r.
      if ((p.position_world[i].cwiseAbs() - half).maxCoeff() > -r * (1.0 - 1e-6))
        throw Finding("sphere " + std::to_string(i) + " accepted outside the cavity");
    }
    return Outcome::accepted;
  }
} // namespace

int main(int argc, char** argv)
{
  pdamp::fuzz::Options o;
  if (!pdamp::fuzz::parse_options_or_say_why(argc, argv, o))
    return 2;
  scratch = o.findings + "/scratch-" + std::to_string(getpid());
  std::filesystem::create_directories(scratch);
  const std::filesystem::path      root(o.corpus);
  std::vector<pdamp::fuzz::Target> targets;
  targets.push_back({"prm", pdamp::fuzz::load_corpus(root / "prm"), check_prm});
  targets.push_back({"set", pdamp::fuzz::load_lines(root / "sets"), check_set});
  targets.push_back({"fill", pdamp::fuzz::load_corpus(root / "start_files"), check_fill});
  const int status = pdamp::fuzz::run(argc, argv, "fuzz_parameter_file", std::move(targets));
  std::error_code ignored;
  std::filesystem::remove_all(scratch, ignored);
  return status;
}
