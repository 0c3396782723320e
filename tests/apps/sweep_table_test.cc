// The sweep's table on stdout is built from the point field list (coupling/point_fields.h), as
// its files are: every field with a column has its heading, and a finished point's row holds
// each such field's value as that column formats it; unfinished points have no row.
#include "apps/output/sweep_results.h"
#include "coupling/point_fields.h"
#include "coupling/sweep_plan.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

using namespace pdamp;

TEST(SweepTable, ColumnsComeFromThePointFieldList)
{
  SweepResults results(coupling::plan_sweep({37.0, 38.0}, coupling::SweepMode::fresh, {coupling::PointStart::steady}));
  coupling::PointResult r;
  r.frequency_hz           = 37.0;
  r.tip_amplitude_m        = 1.25e-4;
  r.tip_amplitude_stderr_m = 3.5e-7;
  r.tip_phase_rad          = -1.5;
  r.tip_amplitude_accel_m  = 1.3e-4;
  r.converged              = true;
  r.simulated_time_s       = 4.25;
  r.wall_time_s            = 12.5;
  r.regime                 = coupling::PointRegime::bouncing;
  results.set(0, r);

  std::ostringstream out;
  results.print_table(out);
  std::istringstream lines(out.str());
  std::string        header, row, next;
  std::getline(lines, header);
  std::getline(lines, row);
  std::getline(lines, next);
  EXPECT_EQ(next.find("38.0000"), std::string::npos) << "the unfinished point has no row: " << next;

  unsigned int n_columns = 0;
  for (const coupling::PointField& f : coupling::point_fields())
  {
    if (f.table.heading == nullptr)
      continue;
    ++n_columns;
    EXPECT_NE(header.find(f.table.heading), std::string::npos) << f.table.heading << " in: " << header;
    std::string cell;
    if (f.kind == coupling::FieldKind::flag)
      cell = f.get(r) > 0.5 ? "yes" : "no";
    else if (f.kind == coupling::FieldKind::regime)
      cell = option_keyword(r.regime);
    else
    {
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, f.table.format, f.get(r));
      cell = buffer;
    }
    EXPECT_NE(row.find(" " + cell), std::string::npos) << f.table.heading << " = " << cell << " in: " << row;
  }
  EXPECT_GE(n_columns, 5u) << "frequency, amplitude, its error, steady, regime at least";
  EXPECT_NE(header.find("round"), std::string::npos) << "the plan's columns too";
}
