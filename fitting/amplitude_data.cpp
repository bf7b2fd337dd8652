#include "fitting/amplitude_data.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "common/error.hpp"

namespace lf::fitting {

AmplitudeData amplitude_data(const DataTable& table_in, const DataSelection& sel) {
  DataTable filtered;
  const DataTable* table = &table_in;
  if (!sel.boundary.empty()) {
    if (!table_in.has_text("boundary"))
      throw InputError(table_in.origin() + ": --boundary " + sel.boundary +
                       " given but the data has no text column 'boundary'");
    filtered = table_in.where("boundary", sel.boundary);
    if (filtered.rows() == 0)
      throw InputError(table_in.origin() + ": no row has boundary = '" + sel.boundary + "'");
    table = &filtered;
  }
  DataTable by_branch;
  if (!sel.branch.empty()) {
    if (!table->has_text("branch"))
      throw InputError(table_in.origin() + ": --branch '" + sel.branch +
                       "' given but the data has no text column 'branch'");
    by_branch = table->where("branch", sel.branch);
    if (by_branch.rows() == 0) throw InputError(table_in.origin() + ": no row has branch = '" + sel.branch + "'");
    table = &by_branch;
  }
  if (table->has_text("branch")) {
    std::vector<std::string> seen;
    for (const auto& b : table->text("branch"))
      if (std::find(seen.begin(), seen.end(), b) == seen.end()) seen.push_back(b);
    if (seen.size() > 1) {
      std::string list;
      for (const auto& b : seen) list += (list.empty() ? "'" : ", '") + b + "'";
      throw InputError(fmt::format("{}: the rows belong to {} branches ({}), each its own curve: choose one with "
                                   "--boundary or --branch",
                                   table_in.origin(), seen.size(), list));
    }
  }
  AmplitudeData d;
  d.origin = table->origin();
  std::string xcol;
  if (sel.want_omega) {
    if (!table->has("omega"))
      throw InputError(d.origin + ": omega_c is given or fitted, so the data needs a column "
                       "'omega' (it has none)");
    xcol = "omega";
    d.abscissa = Abscissa::Omega;
  } else if (table->has("eps")) {
    xcol = "eps";
  } else if (table->has("omega")) {
    throw InputError(d.origin + ": the data is in omega (no column 'eps'): give --omega-c W "
                     "or --free-omega-c (in a report file: fit.omega_c or fit.free_omega_c)");
  } else {
    throw InputError(d.origin + ": missing column 'eps' (or 'omega')");
  }
  for (const char* c : {"eps", "omega", "A", "A_c_mean", "A_err", "A_c_err"})
    if (table->has_text(c))
      throw InputError(d.origin + ": column '" + c + "' is not numeric (a cell is not a number)");
  const std::string acol = table->first_of({"A", "A_c_mean"});
  if (acol.empty()) throw InputError(d.origin + ": missing column 'A' (or 'A_c_mean')");
  const std::string ecol = table->first_of({"A_err", "A_c_err"});
  d.x = table->col(xcol);
  d.A = table->col(acol);
  if (!ecol.empty()) d.A_err = table->col(ecol);
  if (table->has("seed_index")) d = merge_seeds(d);
  validate(d);
  return d;
}

// A sweep summary lists each seed of a point as a row (its `seed_index` column says so): the
// point's <A_c> is the mean over its seeds. Its error is the larger of the seeds' own errors
// combined, sqrt(sum e_i^2) / n, and their scatter, sd / sqrt(n): near threshold two seeds can
// sit in different states (rolls, or none, for 5000 time units), which no single run's blocks
// see.
AmplitudeData merge_seeds(const AmplitudeData& in) {
  std::vector<std::size_t> idx(in.size());
  std::iota(idx.begin(), idx.end(), 0);
  // NaN abscissae (eps of a branch without omega_c) sort last and stay one row each, for
  // validate() to name: compared with ==, a NaN matched nothing, not even itself, and the
  // loop below made no progress (it grew `out` until memory ran out).
  auto before = [&](std::size_t a, std::size_t b) {
    const bool na = std::isnan(in.x[a]), nb = std::isnan(in.x[b]);
    return na || nb ? !na && nb : in.x[a] < in.x[b];
  };
  std::stable_sort(idx.begin(), idx.end(), before);
  AmplitudeData out;
  out.abscissa = in.abscissa;
  out.origin = in.origin;
  for (std::size_t k = 0; k < idx.size();) {
    std::size_t e = k + 1;
    while (e < idx.size() && in.x[idx[e]] == in.x[idx[k]]) ++e;
    const double n = static_cast<double>(e - k);
    double sum = 0, sq = 0, err2 = 0;
    for (std::size_t j = k; j < e; ++j) {
      sum += in.A[idx[j]];
      if (in.weighted()) err2 += in.A_err[idx[j]] * in.A_err[idx[j]];
    }
    const double mean = sum / n;
    for (std::size_t j = k; j < e; ++j) sq += (in.A[idx[j]] - mean) * (in.A[idx[j]] - mean);
    out.x.push_back(in.x[idx[k]]);
    out.A.push_back(mean);
    if (in.weighted()) {
      const double scatter = n > 1 ? std::sqrt(sq / (n - 1)) / std::sqrt(n) : 0.0;
      out.A_err.push_back(std::max(std::sqrt(err2) / n, scatter));
    }
    k = e;
  }
  return out;
}

AmplitudeData load_amplitude_data(const std::filesystem::path& path, const DataSelection& sel) {
  return amplitude_data(DataTable::load(path), sel);
}

void validate(const AmplitudeData& d) {
  const char* xname = d.abscissa == Abscissa::Omega ? "omega" : "eps";
  if (d.x.empty()) throw InputError(d.origin + ": no data rows");
  for (std::size_t i = 0; i < d.size(); ++i) {
    const std::string row = fmt::format("{}: data row {}", d.origin, i + 1);
    if (!std::isfinite(d.x[i])) throw InputError(fmt::format("{}: {} = {} is not finite", row, xname, d.x[i]));
    if (!std::isfinite(d.A[i]) || d.A[i] <= 0)
      throw InputError(fmt::format("{}: amplitude A = {} must be finite and > 0", row, d.A[i]));
    if (d.weighted() && (!std::isfinite(d.A_err[i]) || d.A_err[i] <= 0))
      throw InputError(fmt::format("{}: A_err = {} must be finite and > 0", row, d.A_err[i]));
    if (d.abscissa == Abscissa::Omega && d.x[i] <= 0)
      throw InputError(fmt::format("{}: omega = {} must be > 0", row, d.x[i]));
  }
  std::vector<std::size_t> idx(d.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return d.x[a] < d.x[b]; });
  for (std::size_t k = 1; k < idx.size(); ++k)
    if (d.x[idx[k]] == d.x[idx[k - 1]])
      throw InputError(fmt::format(
          "{}: duplicate {} = {} (rows {} and {}); average repeated points (seeds, boundary "
          "conditions) first, or select one boundary with --boundary",
          d.origin, xname, d.x[idx[k]], std::min(idx[k], idx[k - 1]) + 1,
          std::max(idx[k], idx[k - 1]) + 1));
}

}  // namespace lf::fitting
