#pragma once
// A table of named columns read from a CSV file (header line, `#` comments, comma
// separated) or from the root group of an HDF5 sweep summary (one 1-D dataset per column,
// all the same length). Numeric cells become numbers; a column with any non-numeric cell
// is kept as text (e.g. `boundary`). Empty cells in a numeric column read as NaN, so a
// missing value is never silently a number.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace lf::fitting {

class DataTable {
 public:
  // CSV or HDF5 by content (HDF5 signature), whatever the extension. Throws InputError.
  static DataTable load(const std::filesystem::path& path);
  static DataTable from_csv_text(const std::string& text, const std::string& origin);
  // For HDF5, every 1-D dataset of the root group on the summary's "point" axis: the
  // registry's columns (common/summary_columns.hpp) with their types, text ones as text.
  static DataTable from_hdf5(const std::filesystem::path& path);

  std::size_t rows() const { return rows_; }
  const std::string& origin() const { return origin_; }
  bool has(const std::string& name) const;          // numeric column
  bool has_text(const std::string& name) const;     // text column
  const std::vector<double>& col(const std::string& name) const;  // throws InputError
  const std::vector<std::string>& text(const std::string& name) const;
  // First name of `names` present as a numeric column, or "" if none.
  std::string first_of(const std::vector<std::string>& names) const;
  std::vector<std::string> names() const;  // all columns, in file order

  // Rows where text column `name` equals `value` (the other rows are dropped).
  DataTable where(const std::string& name, const std::string& value) const;
  // The numeric column `name`, or NaN-filled if absent (for optional report columns).
  std::vector<double> col_or_nan(const std::string& name) const;

  void add(const std::string& name, std::vector<double> v);  // for tests and writers

 private:
  std::string origin_;
  std::size_t rows_ = 0;
  std::vector<std::string> order_;
  std::map<std::string, std::vector<double>> num_;
  std::map<std::string, std::vector<std::string>> txt_;
};

}  // namespace lf::fitting
