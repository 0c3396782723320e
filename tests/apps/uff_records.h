#pragma once
// A minimal reader of the Universal File Format for the tests: datasets between their `    -1`
// lines, fixed-width fields and Fortran numbers (D exponents), enough to check what pdamp's
// `--uff` writes (apps/output/uff.h) record by record.
#include "run_pdamp.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace pdamp::testing
{
  /// One dataset of a universal file: its number and the lines between its two `    -1`.
  struct Dataset
  {
    int                      number = 0;
    std::vector<std::string> lines; ///< records after the number line
  };

  /// Every line of the file must belong to a dataset: `    -1`, the number (I6), records, `    -1`.
  inline std::vector<Dataset> read_uff(const std::string& path)
  {
    std::stringstream        in(read_file(path));
    std::vector<Dataset>     sets;
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
      lines.push_back(line);
    for (std::size_t i = 0; i < lines.size();)
    {
      EXPECT_EQ(lines[i], "    -1") << "line " << i + 1 << " should open a dataset";
      if (lines[i] != "    -1" || i + 1 >= lines.size())
        return sets;
      Dataset d;
      EXPECT_EQ(lines[i + 1].size(), 6u) << "dataset number line is I6: '" << lines[i + 1] << "'";
      d.number = std::stoi(lines[i + 1]);
      std::size_t j = i + 2;
      for (; j < lines.size() && lines[j] != "    -1"; ++j)
        d.lines.push_back(lines[j]);
      EXPECT_LT(j, lines.size()) << "dataset " << d.number << " is not closed by -1";
      sets.push_back(d);
      i = j + 1;
    }
    return sets;
  }

  /// Fixed-width fields of a record: widths in order, values as text.
  inline std::vector<std::string> fields(const std::string& line, const std::vector<int>& widths)
  {
    std::vector<std::string> out;
    std::size_t              at = 0;
    for (const int w : widths)
    {
      out.push_back(at < line.size() ? line.substr(at, static_cast<std::size_t>(w)) : "");
      at += static_cast<std::size_t>(w);
    }
    return out;
  }

  inline double number(const std::string& field)
  {
    std::string s = field;
    for (char& c : s)
      if (c == 'D')
        c = 'E';
    return std::stod(s);
  }

  /// The numbers of a record of n fields of width w each.
  inline std::vector<double> numbers(const std::string& line, const int w)
  {
    EXPECT_EQ(line.size() % static_cast<std::size_t>(w), 0u) << "'" << line << "' is not a whole number of E" << w;
    std::vector<double> v;
    for (std::size_t at = 0; at + static_cast<std::size_t>(w) <= line.size(); at += static_cast<std::size_t>(w))
      v.push_back(number(line.substr(at, static_cast<std::size_t>(w))));
    return v;
  }

  inline std::vector<Dataset> of_number(const std::vector<Dataset>& sets, const int number)
  {
    std::vector<Dataset> out;
    for (const auto& d : sets)
      if (d.number == number)
        out.push_back(d);
    return out;
  }
} // namespace pdamp::testing
