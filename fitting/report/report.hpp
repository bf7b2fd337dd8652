#pragma once
// `leidenfrost compare`: gather the report data, draw the figures with matplotlib
// (scripts/report_figures.py run by the Python the report file names, Debian's
// /usr/bin/python3 by default) and write DIR/report.html, one self-contained page, next to
// DIR/report_data.json (every number the page shows) and DIR/figures/*.png.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/scene.hpp"

namespace lf::fitting::report {

struct ReportResult {
  std::filesystem::path html;
  std::vector<std::string> figures;
  nlohmann::json data;
};

// Throws RunError when Python or matplotlib is missing or the script fails, InputError
// when the output directory cannot be made.
ReportResult build_report(const Scene& scene, const std::filesystem::path& out_dir,
                          const std::string& report_label);

// The figure script: report.script if set, else scripts/report_figures.py looked up from
// the program's location (build tree or install prefix) and the current directory.
std::filesystem::path find_figure_script(const Scene& scene);

}  // namespace lf::fitting::report
