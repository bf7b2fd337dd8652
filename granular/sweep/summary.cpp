#include "granular/sweep/summary.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/provenance.hpp"
#include "common/text_file.hpp"

namespace lf::granular::sweep {

const std::vector<std::string> kSummaryColumns{
    "omega", "eps",  "boundary", "seed",     "C_mean",   "C_err",   "C_star",       "C_star_err", "tau_v",
    "tau_v_err", "k_c", "k_c_err", "S_m", "S_m_err", "A_c_mean", "A_c_err", "wall_seconds", "events"};

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double num(const nlohmann::json& r, const std::string& k) {
  if (!r.contains(k) || !r[k].is_number()) return kNaN;
  return r[k].get<double>();
}
std::string cell(const nlohmann::json& r, const std::string& k) {
  if (k == "boundary") return r.value("boundary", "");
  if (k == "seed" || k == "events") return r.contains(k) && r[k].is_number() ? fmt::format("{}", r[k].get<std::uint64_t>()) : "";
  const double v = num(r, k);
  return std::isfinite(v) ? fmt::format("{:.10g}", v) : "nan";
}
std::int64_t code(const std::string& b) { return b == "pbc" ? 0 : b == "ebc" ? 1 : b == "dbc" ? 2 : -1; }
void write_file(const std::filesystem::path& p, const std::string& text) { write_text_atomic(p, text); }
}  // namespace

nlohmann::json write_summary(std::vector<nlohmann::json> rows, double A, const std::filesystem::path& out) {
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return std::tuple(a.value("boundary", ""), num(a, "omega"), a.value("seed_index", 0)) <
           std::tuple(b.value("boundary", ""), num(b, "omega"), b.value("seed_index", 0));
  });
  // <C>(omega) per boundary, averaged over seeds
  std::map<std::string, std::map<double, std::pair<double, int>>> curve;
  for (const auto& r : rows) {
    const double c = num(r, "C_mean");
    if (!std::isfinite(c)) continue;
    auto& e = curve[r.value("boundary", "")][num(r, "omega")];
    e.first += c;
    e.second += 1;
  }
  nlohmann::json tr = nlohmann::json::object();
  std::string comments, tcsv = "boundary,A,omega_c,omega_1,omega_2,delta_omega,omega_c_lines,omega_c_eps,eps_from\n";
  for (const auto& [b, pts] : curve) {
    std::vector<double> w, c;
    for (const auto& [om, sc] : pts) {
      w.push_back(om);
      c.push_back(sc.first / sc.second);
    }
    const Transition t = estimate_transition(w, c, A);
    // eps refers to the crossing <C> = A omega where there is one, else to the two-line
    // omega_c (the paper's definition, which it finds to coincide with the crossing)
    const bool crossing = std::isfinite(t.omega_c);
    const double wc_eps = crossing ? t.omega_c : t.omega_c_lines;
    const std::string from = crossing ? "crossing" : std::isfinite(wc_eps) ? "two-line" : "none";
    tr[b] = {{"omega_c", t.omega_c},     {"omega_1", t.omega_1},
             {"omega_2", t.omega_2},     {"delta_omega", t.delta_omega},
             {"omega_c_lines", t.omega_c_lines}, {"A", A},
             {"omega_c_eps", wc_eps},    {"eps_from", from}};
    comments += fmt::format("# {}: omega_c = {:.6g} (<C> = A omega, interpolated); two-line omega_1 = {:.6g}, "
                            "omega_2 = {:.6g}, delta_omega = {:.6g}; A = {}; eps from {} omega_c = {:.6g}\n",
                            b, t.omega_c, t.omega_1, t.omega_2, t.delta_omega, A, from, wc_eps);
    tcsv += fmt::format("{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{}\n", b, A, t.omega_c, t.omega_1,
                        t.omega_2, t.delta_omega, t.omega_c_lines, wc_eps, from);
  }
  for (auto& r : rows) {
    const std::string b = r.value("boundary", "");
    const double wc = tr.contains(b) && tr[b]["omega_c_eps"].is_number() ? tr[b]["omega_c_eps"].get<double>() : kNaN;
    r["eps"] = std::isfinite(wc) ? (num(r, "omega") - wc) / wc : kNaN;
  }
  // CSV
  std::string csv = comments;
  for (std::size_t i = 0; i < kSummaryColumns.size(); ++i) csv += (i ? "," : "") + kSummaryColumns[i];
  csv += "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < kSummaryColumns.size(); ++i) csv += (i ? "," : "") + cell(r, kSummaryColumns[i]);
    csv += "\n";
  }
  std::filesystem::create_directories(out);
  write_file(out / "summary.csv", csv);
  write_file(out / "transition.csv", tcsv);
  // HDF5
  H5Writer h(out / "summary.h5");
  write_provenance(h, Provenance::now(0), nullptr);
  h.dimension("point", rows.size());
  for (const auto& col : kSummaryColumns) {
    if (col == "boundary") {
      std::vector<std::int64_t> v;
      for (const auto& r : rows) v.push_back(code(r.value("boundary", "")));
      h.dataset("boundary", v, {"point"}, "1", "x boundary of the point: 0 pbc, 1 ebc, 2 dbc");
      h.attr("/boundary", "codes", std::string("0:pbc 1:ebc 2:dbc"));
    } else if (col == "seed" || col == "events") {
      std::vector<std::int64_t> v;
      for (const auto& r : rows)
        v.push_back(r.contains(col) && r[col].is_number() ? static_cast<std::int64_t>(r[col].get<std::uint64_t>()) : -1);
      h.dataset(col, v, {"point"}, "1", col == "seed" ? "run.seed of the point" : "events processed (total)");
    } else {
      std::vector<double> v;
      for (const auto& r : rows) v.push_back(num(r, col));
      h.dataset(col, v, {"point"}, "", col);
    }
  }
  for (const auto& [b, t] : tr.items()) {
    h.group("/transition/" + b);
    for (const auto& [k, v] : t.items()) {
      if (v.is_string())
        h.attr("/transition/" + b, k, v.get<std::string>());
      else
        h.attr("/transition/" + b, k, v.is_number() ? v.get<double>() : kNaN);
    }
  }
  h.commit();
  return {{"transitions", tr}, {"rows", rows}, {"summary_csv", (out / "summary.csv").string()},
          {"summary_h5", (out / "summary.h5").string()}};
}

}  // namespace lf::granular::sweep
