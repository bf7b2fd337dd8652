#pragma once
// The data of a fit of <A_c>(eps): abscissa (eps, or omega when omega_c is given or fitted),
// amplitude A and its standard error A_err (optional), validated: every A finite and > 0,
// every A_err finite and > 0, no duplicate abscissa, at least one row.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fitting/data_table.hpp"

namespace lf::fitting {

enum class Abscissa { Eps, Omega };

struct AmplitudeData {
  Abscissa abscissa = Abscissa::Eps;
  std::vector<double> x;      // eps or omega
  std::vector<double> A;      // <A_c>
  std::vector<double> A_err;  // empty when the file has none: the fit is then unweighted
  std::string origin;
  std::size_t size() const { return x.size(); }
  bool weighted() const { return !A_err.empty(); }
};

struct DataSelection {
  // Use the omega column (required when omega_c is given or fitted); else eps, falling back
  // to omega only if the caller allows it.
  bool want_omega = false;
  // Keep only rows whose text column `boundary` equals this (sweep summaries list several).
  std::string boundary;
  // Keep only rows whose text column `branch` equals this (a sweep with axes has several
  // branches per boundary, e.g. "ebc drive.amplitude=0.2").
  std::string branch;
};

// Column names accepted for each role (the first present wins):
//   eps: "eps";  omega: "omega";  A: "A", "A_c_mean";  A_err: "A_err", "A_c_err".
// A table with a `seed_index` column (a sweep summary) has its seeds of one point averaged
// (merge_seeds); elsewhere a repeated abscissa is an error. Rows of more than one branch
// (after the selection) are refused: their points would be merged as seeds of one curve.
AmplitudeData amplitude_data(const DataTable& table, const DataSelection& sel);
// Rows with equal x merged: mean A, error max(sqrt(sum e_i^2) / n, sd / sqrt(n)).
AmplitudeData merge_seeds(const AmplitudeData& d);
AmplitudeData load_amplitude_data(const std::filesystem::path& path, const DataSelection& sel);

// Throws InputError naming `origin`, the row and the value for the first invalid entry.
void validate(const AmplitudeData& d);

}  // namespace lf::fitting
