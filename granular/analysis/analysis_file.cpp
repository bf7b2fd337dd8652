#include "granular/analysis/analysis_file.hpp"

#include <limits>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/scene.hpp"
#include "granular/scene_schema.hpp"

namespace lf::granular::analysis {

AnalysisFile read_analysis_file(const std::filesystem::path& file) {
  H5Reader h(file);
  for (const char* d : {"scene", "k", "S", "k_fine", "S_fine", "A_c"})
    if (!h.exists(d))
      throw InputError(fmt::format("'{}' is not a granular analysis file (`granular analyze`): it has no /{}",
                                   file.string(), d));
  AnalysisFile f;
  f.file = file;
  const Scene scene = Scene::parse(granular_schema(), h.string("scene"), file.string() + ":/scene");
  f.omega = scene.real("drive.omega");
  f.amplitude = scene.real("drive.amplitude");
  f.boundary = scene.str("box.x_boundary");
  f.k = h.real("k");
  f.S = h.real("S");
  f.k_fine = h.real("k_fine");
  f.S_fine = h.real("S_fine");
  if (f.k.size() != f.S.size() || f.k_fine.size() != f.S_fine.size())
    throw InputError(fmt::format("'{}': k and S (or k_fine and S_fine) differ in length", file.string()));
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  f.k_c = h.has_attr("/", "k_c") ? h.attr_real("/", "k_c") : kNaN;
  f.S_m = h.has_attr("/", "S_m") ? h.attr_real("/", "S_m") : kNaN;
  f.tau_v = h.has_attr("/", "tau_v") ? h.attr_real("/", "tau_v") : kNaN;
  if (h.exists("tau") && h.exists("F_v")) {
    f.tau = h.real("tau");
    f.F_v = h.real("F_v");
    if (f.tau.size() != f.F_v.size())
      throw InputError(fmt::format("'{}': tau and F_v differ in length", file.string()));
  }
  f.A_c = h.real("A_c");
  // A_c's sample times: only where they match it in length (a file whose A_c was replaced by
  // other samples, as the report's tests do, keeps usable samples without times)
  if (h.exists("t_A")) f.t_A = h.real("t_A");
  if (f.t_A.size() != f.A_c.size()) f.t_A.clear();
  f.transient = scene.real("observe.transient");
  return f;
}

}  // namespace lf::granular::analysis
