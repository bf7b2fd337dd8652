#pragma once
// The page builder and the cell formats the report's HTML sections share (html.cpp,
// html_particles.cpp).
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fitting/report/html.hpp"

namespace lf::fitting::report::page {

using nlohmann::json;

inline std::string num(const json& v, const char* f = "{:.4g}") {
  if (!v.is_number()) return "&ndash;";
  const double x = v.get<double>();
  if (!std::isfinite(x)) return "&ndash;";
  return fmt::format(fmt::runtime(f), x);
}

// A long input path in a table cell: its last component, the whole path on hover.
// A run's own file (RUN.h5, RUN.analysis.h5) is named by its sweep and point: the last three.
inline std::string short_input(const std::string& path) {
  auto k = path.rfind('/');
  if (k == std::string::npos) return html_escape(path);
  if (path.compare(k + 1, 4, "RUN.") == 0)
    for (int up = 0; up < 2 && k != std::string::npos && k > 0; ++up) k = path.rfind('/', k - 1);
  const std::string shown = k == std::string::npos ? path : path.substr(k + 1);
  return "<span title=\"" + html_escape(path) + "\">" + html_escape(shown) + "</span>";
}

inline std::string pm(const json& obj, const std::string& key) {
  if (!obj.contains(key)) return "&ndash;";
  std::string s = num(obj[key]);
  if (obj.contains(key + "_err")) s += " &plusmn; " + num(obj[key + "_err"], "{:.2g}");
  return s;
}

class Page {
 public:
  void h2(const std::string& id, const std::string& t) {
    o_ << "<h2 id=\"" << id << "\">" << html_escape(t) << "</h2>\n";
  }
  void p(const std::string& html) { o_ << "<p>" << html << "</p>\n"; }
  void missing(const std::string& t) { o_ << "<p class=\"missing\">" << html_escape(t) << "</p>\n"; }
  void figure(const std::map<std::string, std::string>& figs, const std::string& name,
              const std::string& caption) {
    auto it = figs.find(name);
    if (it == figs.end()) return;
    o_ << "<figure><img alt=\"" << html_escape(name) << "\" src=\"data:image/png;base64,"
       << base64(it->second) << "\"><figcaption>" << caption << "</figcaption></figure>\n";
  }
  void table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows) {
    o_ << "<table><tr>";
    for (const auto& h : head) o_ << "<th>" << h << "</th>";
    o_ << "</tr>\n";
    for (const auto& r : rows) {
      o_ << "<tr>";
      for (const auto& c : r) o_ << "<td>" << c << "</td>";
      o_ << "</tr>\n";
    }
    o_ << "</table>\n";
  }
  void raw(const std::string& s) { o_ << s; }
  std::string str() const { return o_.str(); }

 private:
  std::ostringstream o_;
};

inline bool any_sweep_has(const json& d, const std::string& c) {
  for (const auto& s : d["sweeps"])
    if (s["columns"].contains(c)) return true;
  return false;
}

inline void missing_list(Page& pg, const json& d, const std::string& key) {
  if (!d["missing"].contains(key)) return;
  for (const auto& m : d["missing"][key]) pg.missing(m.get<std::string>());
}

}  // namespace lf::fitting::report::page
