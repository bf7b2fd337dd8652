#include "continuum/langevin/run_file.hpp"

#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5.hpp"

namespace lf::langevin {

RunFile read_run_file(const std::filesystem::path& file) {
  H5Reader h(file);
  for (const char* d : {"summary", "hist_edges", "hist_density", "exact_density"})
    if (!h.exists(d))
      throw InputError(fmt::format("'{}' is not a `continuum amplitude` output: it has no /{}", file.string(), d));
  RunFile f;
  f.file = file;
  try {
    f.summary = nlohmann::json::parse(h.string("summary"));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("'{}': /summary is not JSON ({})", file.string(), e.what()));
  }
  auto number = [&](const char* k) {
    if (!f.summary.contains(k) || !f.summary[k].is_number())
      throw InputError(fmt::format("'{}': /summary has no number '{}'", file.string(), k));
    return f.summary[k].get<double>();
  };
  if (!f.summary.contains("model") || !f.summary["model"].is_string())
    throw InputError(fmt::format("'{}': /summary has no model", file.string()));
  f.model = f.summary["model"].get<std::string>();
  f.eps = number("eps");
  f.D = number("D");
  f.wall_seconds = number("wall_seconds");
  // the ensemble's work: every realisation ran the recorded time (whole sampling intervals)
  f.realisation_steps = number("realisations") * std::round(number("time") / number("dt"));
  f.edges = h.real("hist_edges");
  f.density = h.real("hist_density");
  f.exact_density = h.real("exact_density");
  if (f.edges.size() != f.density.size() + 1 || f.exact_density.size() != f.density.size())
    throw InputError(fmt::format("'{}': {} histogram edges for {} densities and {} exact densities", file.string(),
                                 f.edges.size(), f.density.size(), f.exact_density.size()));
  return f;
}

}  // namespace lf::langevin
