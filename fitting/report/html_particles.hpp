#pragma once
// The report's sections on the particles' own files (particle_data.hpp): fields, F_v, n(x,t),
// lambda_c(Sigma), speed against accuracy, and a pipeline's cost. Each writes nothing when
// its data are absent and the report was not asked for them.
#include <map>
#include <string>

#include "fitting/report/html_page.hpp"

namespace lf::fitting::report {

void fields_section(page::Page& pg, const nlohmann::json& d, const std::map<std::string, std::string>& figs);
void correlation_figure(page::Page& pg, const nlohmann::json& d, const std::map<std::string, std::string>& figs);
void width_sections(page::Page& pg, const nlohmann::json& d, const std::map<std::string, std::string>& figs);
void convergence_section(page::Page& pg, const nlohmann::json& d, const std::map<std::string, std::string>& figs);
void continuation_note(page::Page& pg, const nlohmann::json& d);
void pipeline_cost_section(page::Page& pg, const nlohmann::json& d);

}  // namespace lf::fitting::report
