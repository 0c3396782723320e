// Fuzz targets that need no deal.II (docs/tests.md, the `fuzz` label): frequency lists
// (pdamp::parse_number_list) and LAMMPS data start files (pdamp::dem::read_lammps_data and
// particles_from_lammps, what `particles/start_file` goes through). Harness and options:
// fuzz_harness.h.
#include "fuzz_harness.h"

#include "core/number_list.h"
#include "dem/initial_fill.h"

#include <cmath>
#include <limits>
#include <set>

namespace
{
  using pdamp::fuzz::Finding;
  using pdamp::fuzz::Outcome;

  std::string num(double x)
  {
    std::ostringstream s;
    s.precision(17);
    s << x;
    return s.str();
  }

  /// parse_number_list: documented to return the numbers in order, each finite and > 0 (the
  /// points of a range never past its stop), or to throw std::invalid_argument `entry = list: why`
  /// for a malformed or empty list, a number that is not positive, a bad range or more than
  /// 100000 points.
  Outcome check_number_list(const std::string& list)
  {
    std::vector<double> values;
    try
    {
      values = pdamp::parse_number_list(list, "sweep/frequencies");
    }
    catch (const std::invalid_argument& e)
    {
      pdamp::fuzz::check_one_line(e.what(), "std::invalid_argument");
      if (std::string(e.what()).rfind("sweep/frequencies = ", 0) != 0)
        throw Finding(std::string("message does not name the entry: ") + e.what());
      return Outcome::rejected;
    }
    if (values.empty())
      throw Finding("an empty list was accepted");
    if (values.size() > 100000)
      throw Finding("accepted " + std::to_string(values.size()) + " points, documented limit 100000");
    for (const double v : values)
      if (!std::isfinite(v) || !(v > 0.0))
        throw Finding("accepted the number " + num(v));
    return Outcome::accepted;
  }

  std::string strip_comment(const std::string& line) { return line.substr(0, line.find('#')); }

  bool blank(const std::string& s) { return s.find_first_not_of(" \t\r\v\f") == std::string::npos; }

  /// First whitespace-separated word of a line ("" if none).
  std::string first_word(const std::string& s)
  {
    std::istringstream in(s);
    std::string        w;
    in >> w;
    return w;
  }

  /// The header's atom count when the file states it unambiguously (every line before the Atoms
  /// section that mentions `atoms` is `N atoms`, all with the same N), else -1.
  long header_count(const std::vector<std::string>& lines)
  {
    long count = -1;
    for (std::size_t i = 1; i < lines.size(); ++i) // line 0 is the title
    {
      const std::string body = strip_comment(lines[i]);
      if (first_word(body) == "Atoms")
        break;
      if (body.find("atoms") == std::string::npos)
        continue;
      std::istringstream in(body);
      std::string        digits, word, extra;
      if (!(in >> digits >> word) || (in >> extra) || word != "atoms" || digits.empty() ||
          digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
        return -1;
      const long n = std::stol(digits);
      if (count >= 0 && n != count)
        return -1;
      count = n;
    }
    return count;
  }

  /// Non-blank lines of the first Atoms section: from its header to the next line that starts
  /// with a letter (the next section's keyword, as LAMMPS reads it) or the end; -1 if none.
  long atoms_section_lines(const std::vector<std::string>& lines)
  {
    std::size_t i = 1;
    while (i < lines.size() && first_word(strip_comment(lines[i])) != "Atoms")
      ++i;
    if (i == lines.size())
      return -1;
    long n = 0;
    for (++i; i < lines.size(); ++i)
    {
      const std::string body = strip_comment(lines[i]);
      if (blank(body))
        continue;
      const char c = first_word(body)[0];
      if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'))
        break;
      ++n;
    }
    return n;
  }

  /// read_lammps_data: documented to return the box and the atoms sorted by id, their number the
  /// header's, or to throw std::runtime_error for malformed input or a count mismatch. Accepted
  /// atoms must make spheres (finite centre, positive finite diameter and density, unique id >=
  /// 1: LAMMPS' own rules for a data file), and particles_from_lammps must turn every one into a
  /// sphere.
  Outcome check_start_file(const std::string& text)
  {
    pdamp::dem::LammpsData data;
    try
    {
      std::istringstream in(text);
      data = pdamp::dem::read_lammps_data(in);
    }
    catch (const std::runtime_error& e)
    {
      pdamp::fuzz::check_one_line(e.what(), "std::runtime_error");
      return Outcome::rejected;
    }
    std::vector<std::string> lines;
    {
      std::istringstream in(text);
      for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    }
    const long header = header_count(lines);
    if (header >= 0 && static_cast<long>(data.atoms.size()) != header)
      throw Finding("accepted " + std::to_string(data.atoms.size()) + " atoms, the header says " + std::to_string(header));
    const long section = atoms_section_lines(lines);
    if (section >= 0 && static_cast<long>(data.atoms.size()) != section)
      throw Finding("accepted " + std::to_string(data.atoms.size()) + " atoms from an Atoms section of " +
                    std::to_string(section) + " lines");
    std::set<std::uint32_t> ids;
    for (std::size_t i = 0; i < data.atoms.size(); ++i)
    {
      const auto& a = data.atoms[i];
      if (a.id < 1 || !ids.insert(a.id).second)
        throw Finding("accepted atom id " + std::to_string(a.id) + (a.id < 1 ? "" : " twice"));
      if (i > 0 && !(data.atoms[i - 1].id < a.id))
        throw Finding("atoms not sorted by id");
      if (!a.position.allFinite())
        throw Finding("accepted atom " + std::to_string(a.id) + " at a non-finite position");
      if (!std::isfinite(a.diameter) || !(a.diameter > 0.0) || !std::isfinite(a.density) || !(a.density > 0.0))
        throw Finding("accepted atom " + std::to_string(a.id) + " of diameter " + num(a.diameter) + " and density " +
                      num(a.density));
    }
    // The peers' cavity centre, both orientations (coupling/case_fill.cc uses swap_xy = false).
    const Eigen::Vector3d centre(4.725e-3, 3.34e-3, 4.725e-3);
    for (const bool swap : {false, true})
    {
      const pdamp::dem::Particles p = pdamp::dem::particles_from_lammps(data, centre, swap);
      if (p.size() != data.atoms.size())
        throw Finding("particles_from_lammps made " + std::to_string(p.size()) + " spheres of " +
                      std::to_string(data.atoms.size()) + " atoms");
      // Not checked: the mass, which over- or underflows for absurd sizes and densities
      // (1e-110 m, 1e308 kg/m^3); the reader promises finite positive ones, not physical ones.
      for (std::uint32_t i = 0; i < p.size(); ++i)
        if (!p.position_world[i].allFinite() || !std::isfinite(p.radius[i]) || !(p.radius[i] > 0.0))
          throw Finding("sphere " + std::to_string(i) + ": position or radius " + num(p.radius[i]) +
                        " not finite and positive");
    }
    return Outcome::accepted;
  }
} // namespace

int main(int argc, char** argv)
{
  pdamp::fuzz::Options o;
  if (!pdamp::fuzz::parse_options_or_say_why(argc, argv, o))
    return 2;
  const std::filesystem::path root(o.corpus);
  std::vector<pdamp::fuzz::Target> targets;
  targets.push_back({"number_list", pdamp::fuzz::load_lines(root / "number_lists"), check_number_list});
  targets.push_back({"start_file", pdamp::fuzz::load_corpus(root / "start_files"), check_start_file});
  return pdamp::fuzz::run(argc, argv, "fuzz_inputs", std::move(targets));
}
