#pragma once
// The sweep summary's columns: one registry that the sweep writer (granular/sweep/summary)
// and every reader (fitting/data_table, the report) share, so a column has one name, one
// type, one unit and one meaning everywhere. A row of the summary is a point's analysis
// (granular/analysis/run_analysis: the --json object of `granular analyze`) plus the
// sweep's own bookkeeping; adding an observable is one function in granular/analysis/ and
// one line here.
//
// Files: summary.csv (header line, '#' comment lines), summary.h5 (one 1-D dataset per
// column over the dimension "point", text columns as variable-length UTF-8 strings, each
// dataset with attributes units and description).
#include <string>
#include <vector>

namespace lf {

struct SummaryColumn {
  enum class Type { Real, Integer, Text };
  std::string name;
  Type type = Type::Real;
  std::string units;
  std::string description;
};

const std::vector<SummaryColumn>& sweep_summary_columns();
// nullptr when `name` is not a summary column.
const SummaryColumn* find_summary_column(const std::string& name);

}  // namespace lf
