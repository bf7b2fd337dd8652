#include "continuum/sh/run_file.hpp"

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/scene.hpp"
#include "continuum/sh/scene_schema.hpp"

namespace lf::sh {

RunFile read_run_file(const std::filesystem::path& file) {
  H5Reader h(file);
  for (const char* d : {"scene", "hist_edges", "a_abs_pdf", "a_re", "a_im", "t_a"})
    if (!h.exists(d))
      throw InputError(fmt::format("'{}' is not a `continuum sh` output: it has no /{}", file.string(), d));
  for (const char* a : {"eta_amplitude", "wall_seconds", "steps"})
    if (!h.has_attr("/", a))
      throw InputError(fmt::format("'{}' is not a `continuum sh` output: it has no attribute {}", file.string(), a));
  RunFile f;
  f.file = file;
  const Scene scene = Scene::parse(scene_schema(), h.string("scene"), file.string() + ":/scene");
  f.eps = scene.real("model.eps");
  f.burn_in = scene.real("run.burn_in");
  f.eta = h.attr_real("/", "eta_amplitude");
  f.wall_seconds = h.attr_real("/", "wall_seconds");
  f.steps = static_cast<std::uint64_t>(h.attr_real("/", "steps"));
  f.edges = h.real("hist_edges");
  f.density = h.real("a_abs_pdf");
  f.a_re = h.real("a_re");
  f.a_im = h.real("a_im");
  f.t_a = h.real("t_a");
  if (f.edges.size() != f.density.size() + 1)
    throw InputError(fmt::format("'{}': {} histogram edges for {} densities", file.string(), f.edges.size(),
                                 f.density.size()));
  if (f.a_re.size() != f.a_im.size() || f.a_re.size() != f.t_a.size())
    throw InputError(fmt::format("'{}': a_re, a_im and t_a differ in length ({}, {}, {})", file.string(),
                                 f.a_re.size(), f.a_im.size(), f.t_a.size()));
  return f;
}

}  // namespace lf::sh
