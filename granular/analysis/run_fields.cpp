#include "granular/analysis/run_fields.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/scene.hpp"
#include "granular/scene_schema.hpp"

namespace lf::granular::analysis {

namespace {

std::vector<double> need(const H5Reader& h, const std::string& d, std::size_t size, const std::string& like) {
  if (!h.exists(d))
    throw InputError(fmt::format("'{}' is not a granular run file with {} (`granular run`): it has no {}",
                                 h.path().string(), like, d));
  auto v = h.real(d);
  if (size && v.size() != size)
    throw InputError(fmt::format("'{}': {} has {} values, expected {}", h.path().string(), d, v.size(), size));
  return v;
}

Scene scene_of(const H5Reader& h) {
  if (!h.exists("/scene")) throw InputError(fmt::format("'{}' has no /scene: not a granular run file", h.path().string()));
  return Scene::parse(granular_schema(), h.string("/scene"), h.path().string() + ":/scene");
}

}  // namespace

MeanFields read_mean_fields(const std::filesystem::path& file) {
  H5Reader h(file);
  MeanFields f;
  const Scene sc = scene_of(h);
  f.omega = sc.real("drive.omega");
  f.amplitude = sc.real("drive.amplitude");
  f.lx = sc.real("box.lx");
  f.boundary = sc.str("box.x_boundary");
  f.x = need(h, "/fields/x", 0, "fields");
  f.z = need(h, "/fields/z", 0, "fields");
  const std::size_t size = f.x.size() * f.z.size();
  if (size == 0) throw InputError(fmt::format("'{}': /fields has no bins", file.string()));
  f.n = need(h, "/fields/n", size, "fields");
  f.T = need(h, "/fields/T", size, "fields");
  f.vx = need(h, "/fields/vx", size, "fields");
  f.vz = need(h, "/fields/vz", size, "fields");
  return f;
}

ColumnStretch read_column_stretch(const std::filesystem::path& file, double span, std::size_t max_times) {
  H5Reader h(file);
  ColumnStretch c;
  const Scene sc = scene_of(h);
  c.omega = sc.real("drive.omega");
  c.lx = sc.real("box.lx");
  c.boundary = sc.str("box.x_boundary");
  c.x = need(h, "/columns/x", 0, "columns");
  const auto t = need(h, "/columns/t", 0, "columns");
  const std::size_t nx = c.x.size(), nt = t.size();
  if (nx == 0 || nt == 0) throw InputError(fmt::format("'{}': /columns holds no samples", file.string()));
  const auto n = need(h, "/columns/n", nx * nt, "columns");
  std::size_t first = nt - 1;
  while (first > 0 && t[first - 1] >= t.back() - span) --first;
  const std::size_t rows = nt - first;
  const std::size_t stride = std::max<std::size_t>(1, (rows + max_times - 1) / std::max<std::size_t>(1, max_times));
  for (std::size_t i = first; i < nt; i += stride) {
    c.t.push_back(t[i]);
    c.n.insert(c.n.end(), n.begin() + static_cast<std::ptrdiff_t>(i * nx),
               n.begin() + static_cast<std::ptrdiff_t>((i + 1) * nx));
  }
  return c;
}

}  // namespace lf::granular::analysis
