#pragma once
// Everything the report shows, gathered from the inputs a report file names into one JSON
// document: the data of every figure (drawn by scripts/report_figures.py) and of every
// table (written into the page by html.cpp). Nothing here draws or formats.
//
// Sections whose inputs are absent or unusable get an entry in "missing" saying why, so
// the page says so instead of leaving a figure out silently.
#include <nlohmann/json.hpp>

#include "common/scene.hpp"

namespace lf::fitting::report {

nlohmann::json gather_report_data(const Scene& scene);

}  // namespace lf::fitting::report
