#pragma once
// The report page: one self-contained HTML file (figures embedded as base64 PNG, no
// external style, script or font), readable offline. Tables are written from the report
// data; figures come ready-made from scripts/report_figures.py.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace lf::fitting::report {

std::string base64(const std::string& bytes);
std::string html_escape(const std::string& s);

// figures: name (C_omega, C_star, tau_v, S_k, k_c, S_m, A_c, P_s) -> PNG bytes.
std::string render_html(const nlohmann::json& data, const std::map<std::string, std::string>& figures);

}  // namespace lf::fitting::report
