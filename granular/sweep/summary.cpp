#include "granular/sweep/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/provenance.hpp"
#include "common/summary_columns.hpp"
#include "common/text_file.hpp"
#include "granular/scene_schema.hpp"
#include "granular/sweep/roll_odds.hpp"

namespace lf::granular::sweep {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Col = SummaryColumn;

double num(const nlohmann::json& r, const std::string& k) {
  if (!r.contains(k)) return kNaN;
  if (r[k].is_boolean()) return r[k].get<bool>() ? 1.0 : 0.0;
  return r[k].is_number() ? r[k].get<double>() : kNaN;
}
std::int64_t integer(const nlohmann::json& r, const std::string& k) {
  if (!r.contains(k)) return -1;
  if (r[k].is_boolean()) return r[k].get<bool>() ? 1 : 0;
  if (r[k].is_number_unsigned()) return static_cast<std::int64_t>(r[k].get<std::uint64_t>());
  return r[k].is_number() ? r[k].get<std::int64_t>() : -1;
}
std::string cell(const nlohmann::json& r, const Col& c) {
  switch (c.type) {
    case Col::Type::Text: return r.contains(c.name) && r[c.name].is_string() ? r[c.name].get<std::string>() : "";
    case Col::Type::Integer: {
      if (!r.contains(c.name)) return "";
      if (r[c.name].is_number_unsigned()) return fmt::format("{}", r[c.name].get<std::uint64_t>());
      return fmt::format("{}", integer(r, c.name));
    }
    case Col::Type::Real: break;
  }
  const double v = num(r, c.name);
  return std::isfinite(v) ? fmt::format("{:.10g}", v) : "nan";
}
void write_file(const std::filesystem::path& p, const std::string& text) { write_text_atomic(p, text); }

// The two readings of <C>_t, each through both criteria.
constexpr std::pair<const char*, const char*> kReadings[] = {{"field", "C_mean"}, {"time", "C_t_mean"}};

nlohmann::json transition_json(const Transition& t) {
  return {{"omega_c_lines", t.omega_c_lines}, {"omega_1", t.omega_1}, {"omega_2", t.omega_2},
          {"delta_omega", t.delta_omega},     {"omega_cross", t.omega_c},  {"step", t.step}};
}
}  // namespace

nlohmann::json write_summary(std::vector<nlohmann::json> rows, double A_plan, const std::filesystem::path& out,
                             const std::string& states_by) {
  // A row's branch: its boundary, and its axis values (sweep_plan.hpp); rows written before
  // sweeps had axes have none, and their branch is their boundary.
  std::vector<std::string> axis_keys;
  for (auto& r : rows) {
    if (!r.contains("branch") || !r["branch"].is_string()) r["branch"] = r.value("boundary", "");
    if (r.contains("axes") && r["axes"].is_object())
      for (const auto& [k, v] : r["axes"].items())
        if (std::find(axis_keys.begin(), axis_keys.end(), k) == axis_keys.end()) axis_keys.push_back(k);
  }
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return std::tuple(a.value("branch", ""), num(a, "omega"), a.value("seed_index", 0)) <
           std::tuple(b.value("branch", ""), num(b, "omega"), b.value("seed_index", 0));
  });
  // A omega, the crossing criterion, with each branch's own A (an axis may vary it); the
  // plan's A for rows that carry none
  std::map<std::string, double> amplitude;
  for (const auto& r : rows) {
    const double a = num(r, "amplitude");
    auto& e = amplitude.try_emplace(r["branch"].get<std::string>(), kNaN).first->second;
    if (std::isfinite(a) && !std::isfinite(e)) e = a;
  }
  // <C>(omega) per boundary and reading, averaged over seeds; and every run's own order
  // parameter, which tells rolls from none (transition.hpp): C* where walls pin the rolls,
  // S_m where periodic x lets them drift
  std::map<std::string, std::map<std::string, std::map<double, std::pair<double, int>>>> curve;
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> runs;
  std::map<std::string, const char*> state_column;
  for (const auto& r : rows) {
    const std::string b = r.value("branch", "");
    const char* col = state_order_parameter(r.value("boundary", ""), states_by);
    state_column.try_emplace(b, col);
    auto& [rw, rc] = runs[b];
    rw.push_back(num(r, "omega"));
    rc.push_back(num(r, col));
  }
  for (const auto& r : rows)
    for (const auto& [reading, col] : kReadings) {
      const double c = num(r, col);
      if (!std::isfinite(c)) continue;
      auto& e = curve[r.value("branch", "")][reading][num(r, "omega")];
      e.first += c;
      e.second += 1;
    }
  nlohmann::json tr = nlohmann::json::object();
  std::string comments,
      tcsv = "branch,boundary,reading,A,omega_c_lines,omega_1,omega_2,delta_omega,omega_cross,eps_from,band_lo,band_hi,"
             "omega_half,omega_half_err,width,width_err,step,states_by\n";
  std::map<std::string, std::string> boundary_of;
  for (const auto& r : rows) boundary_of[r["branch"].get<std::string>()] = r.value("boundary", "");
  for (const auto& [b, readings] : curve) {
    const double A = std::isfinite(amplitude[b]) ? amplitude[b] : A_plan;
    nlohmann::json tb = {{"A", A}, {"boundary", boundary_of[b]}};
    for (const auto& [reading, col] : kReadings) {
      std::vector<double> w, c;
      if (readings.count(reading))
        for (const auto& [om, sc] : readings.at(reading)) {
          w.push_back(om);
          c.push_back(sc.first / sc.second);
        }
      tb[reading] = transition_json(estimate_transition(w, c, A));
    }
    // eps: where runs sit in either state, the centre of the bistable band (the two-line
    // construction assumes one steep transient, transition.hpp); else the paper's two-line
    // omega_c (field reading, then the time reading), the crossing last
    const StateBand band = state_band(runs[b].first, runs[b].second);
    tb["band_lo"] = band.bistable() ? band.lo : kNaN;
    tb["band_hi"] = band.bistable() ? band.hi : kNaN;
    // and the odds of rolls against omega over every run (roll_odds.hpp)
    RollOdds odds;
    if (band.bistable()) {
      std::vector<int> rolls;
      for (double v : runs[b].second) rolls.push_back(std::isfinite(v) && v >= band.split ? 1 : 0);
      odds = roll_odds(runs[b].first, rolls);
    }
    tb["omega_half"] = odds.ok ? odds.omega_half : kNaN;
    tb["omega_half_err"] = odds.ok ? odds.omega_half_err : kNaN;
    tb["width"] = odds.ok ? odds.width : kNaN;
    tb["width_err"] = odds.ok ? odds.width_err : kNaN;
    double wc = kNaN;
    std::string from = "none";
    const std::string by_column = state_column[b], by = by_column == "S_m" ? "S_m" : "C*";
    tb["states_by"] = by_column;
    if (odds.ok) {
      wc = odds.omega_half;
      from = "roll odds (" + by + ")";
    } else if (band.bistable()) {
      wc = 0.5 * (band.lo + band.hi);
      from = "bistable band (" + by + ")";
    } else {
      for (const auto& [src, key] : {std::pair{"field", "omega_c_lines"}, {"time", "omega_c_lines"},
                                     {"field", "omega_cross"}, {"time", "omega_cross"}}) {
        const double v = num(tb[src], key);
        if (std::isfinite(v)) {
          wc = v;
          from = fmt::format("{} {}", src,
                             std::string(key) == "omega_c_lines" ? (tb[src].value("step", false) ? "step" : "two-line")
                                                                 : "crossing");
          break;
        }
      }
    }
    tb["omega_c_eps"] = wc;
    tb["eps_from"] = from;
    tr[b] = tb;
    for (const auto& [reading, col] : kReadings) {
      const auto& t = tb[reading];
      comments += fmt::format("# {} {} ({}): {} omega_c = {:.6g} (omega_1 = {:.6g}, omega_2 = {:.6g}, "
                              "delta_omega {} {:.6g}); <C>_t = A omega at {:.6g}; A = {}\n",
                              b, reading, col, t.value("step", false) ? "step" : "two-line", num(t, "omega_c_lines"), num(t, "omega_1"), num(t, "omega_2"),
                              t.value("step", false) ? "<=" : "=", num(t, "delta_omega"), num(t, "omega_cross"), A);
      tcsv += fmt::format("{},{},{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g},"
                          "{:.10g},{:.10g},{},{}\n",
                          b, boundary_of[b], reading, A, num(t, "omega_c_lines"), num(t, "omega_1"), num(t, "omega_2"),
                          num(t, "delta_omega"), num(t, "omega_cross"),
                          from.rfind(reading, 0) == 0 || band.bistable() ? from : "", num(tb, "band_lo"),
                          num(tb, "band_hi"), num(tb, "omega_half"), num(tb, "omega_half_err"), num(tb, "width"),
                          num(tb, "width_err"), t.value("step", false) ? 1 : 0, by_column);
    }
    if (band.bistable())
      comments += fmt::format("# {}: runs in either state (rolls or none) from omega = {:.6g} to {:.6g}\n", b,
                              band.lo, band.hi);
    if (odds.ok)
      comments += fmt::format("# {}: P(rolls) = 1/2 at omega = {:.6g} +- {:.2g}, width {:.3g} +- {:.2g} ({} of {} runs "
                              "with rolls)\n",
                              b, odds.omega_half, odds.omega_half_err, odds.width, odds.width_err, odds.with_rolls,
                              odds.runs);
    comments += fmt::format("# {}: eps from the {} omega_c = {:.6g}\n", b, from, wc);
  }
  for (auto& r : rows) {
    const std::string b = r.value("branch", "");
    const double wc = tr.contains(b) ? num(tr[b], "omega_c_eps") : kNaN;
    r["eps"] = std::isfinite(wc) ? (num(r, "omega") - wc) / wc : kNaN;
  }
  const auto& cols = sweep_summary_columns();
  // CSV
  std::string csv = comments;
  // the axes' columns follow the registry's, one per key, named by the key
  auto axis_value = [](const nlohmann::json& r, const std::string& k) -> const nlohmann::json* {
    if (!r.contains("axes") || !r["axes"].is_object() || !r["axes"].contains(k)) return nullptr;
    return &r["axes"][k];
  };
  auto axis_is_text = [&](const std::string& k) {
    for (const auto& r : rows)
      if (const auto* v = axis_value(r, k); v && v->is_string()) return true;
    return false;
  };
  auto axis_cell = [&](const nlohmann::json& r, const std::string& k) -> std::string {
    const auto* v = axis_value(r, k);
    if (!v) return axis_is_text(k) ? "" : "nan";
    if (v->is_string()) return v->get<std::string>();
    if (v->is_boolean()) return v->get<bool>() ? "1" : "0";
    if (v->is_number_integer()) return fmt::format("{}", v->get<std::int64_t>());
    return fmt::format("{}", v->get<double>());  // shortest round-trip form
  };
  for (std::size_t i = 0; i < cols.size(); ++i) csv += (i ? "," : "") + cols[i].name;
  for (const auto& k : axis_keys) csv += "," + k;
  csv += "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < cols.size(); ++i) csv += (i ? "," : "") + cell(r, cols[i]);
    for (const auto& k : axis_keys) csv += "," + axis_cell(r, k);
    csv += "\n";
  }
  std::filesystem::create_directories(out);
  write_file(out / "summary.csv", csv);
  write_file(out / "transition.csv", tcsv);
  // HDF5
  H5Writer h(out / "summary.h5");
  write_provenance(h, Provenance::now(0), nullptr);
  h.dimension("point", rows.size());
  for (const auto& c : cols) {
    if (c.type == Col::Type::Text) {
      std::vector<std::string> v;
      for (const auto& r : rows) v.push_back(cell(r, c));
      h.text_dataset(c.name, v, "point", c.description);
    } else if (c.type == Col::Type::Integer) {
      std::vector<std::int64_t> v;
      for (const auto& r : rows) v.push_back(integer(r, c.name));
      h.dataset(c.name, v, {"point"}, c.units, c.description + " (-1: not recorded)");
    } else {
      std::vector<double> v;
      for (const auto& r : rows) v.push_back(num(r, c.name));
      h.dataset(c.name, v, {"point"}, c.units, c.description);
    }
  }
  for (const auto& k : axis_keys) {
    const std::string desc = "sweep axis " + k + " (sweep.axes)";
    if (axis_is_text(k)) {
      std::vector<std::string> v;
      for (const auto& r : rows) v.push_back(axis_cell(r, k));
      h.text_dataset("/axes/" + k, v, "/point", desc);
    } else {
      std::vector<double> v;
      for (const auto& r : rows) {
        const auto* x = axis_value(r, k);
        v.push_back(!x ? kNaN : x->is_boolean() ? (x->get<bool>() ? 1.0 : 0.0) : x->get<double>());
      }
      h.dataset("/axes/" + k, v, {"/point"}, granular_schema().find(k) ? granular_schema().find(k)->unit : "", desc);
    }
  }
  for (const auto& [b, t] : tr.items()) {
    h.group("/transition/" + b);
    h.attr("/transition/" + b, "A", num(t, "A"));
    h.attr("/transition/" + b, "boundary", t["boundary"].get<std::string>());
    h.attr("/transition/" + b, "omega_c_eps", num(t, "omega_c_eps"));
    h.attr("/transition/" + b, "eps_from", t["eps_from"].get<std::string>());
    h.attr("/transition/" + b, "states_by", t["states_by"].get<std::string>());
    for (const auto& [reading, col] : kReadings)
      for (const auto& [k, v] : t[reading].items())
        h.attr("/transition/" + b, std::string(reading) + "_" + k,
               v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.is_number() ? v.get<double>() : kNaN);
  }
  h.commit();
  return {{"transitions", tr}, {"rows", rows}, {"summary_csv", (out / "summary.csv").string()},
          {"summary_h5", (out / "summary.h5").string()}};
}

}  // namespace lf::granular::sweep
