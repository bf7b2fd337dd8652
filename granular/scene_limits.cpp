#include "granular/scene_limits.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/machine.hpp"

namespace lf::granular {

namespace {
// Engine bytes per sphere (state, pending event, calendar node, cell links: about 246 B
// measured by `granular run --json`, memory_bytes_per_particle) plus the observers'
// synchronised copy (6 doubles); 16 B per cell (head and tail links).
constexpr double kBytesPerSphere = 300.0;
constexpr double kBytesPerCell = 16.0;
}  // namespace

SceneSizes estimate_scene_sizes(const Scene& sc) {
  SceneSizes z;
  const bool z_periodic = sc.str("box.z_boundary") == "pbc";
  double lx = sc.real("box.lx"), ly = sc.real("box.ly"), lz = sc.real("box.lz");
  double n = static_cast<double>(sc.integer("particles.n"));
  if (z_periodic) {
    const double phi = sc.real("particles.packing_fraction"), dens = sc.real("particles.number_density");
    const double nd = phi > 0 ? 6.0 * phi / std::numbers::pi : dens;
    if (nd > 0) lx = ly = lz = std::cbrt(n / nd);
  } else if (n <= 0) {
    n = std::round(sc.real("particles.layers") * lx * ly);
  }
  z.spheres = n;
  const double cs = sc.real("cells.size");
  const double F = n / (lx * ly);
  double nz;
  if (z_periodic) {
    nz = std::max(1.0, std::floor(lz / cs));
  } else {
    double height = sc.real("cells.height");
    if (height <= 0) {
      // as granular/init.cpp: 4 F + 20, or above the initial lattice (F layers of spacing s)
      const double s = sc.real("particles.lattice_spacing");
      const double per_layer = std::max(1.0, std::floor(lx / s)) * std::max(1.0, std::floor(ly / s));
      height = std::max(4.0 * F + 20.0, std::ceil(n / per_layer) * s + 10.0);
    }
    nz = std::max(1.0, std::ceil(height / cs));
  }
  z.cells = std::max(1.0, std::floor(lx / cs)) * std::max(1.0, std::floor(ly / cs)) * nz;

  const double zmax = sc.real("observe.field_zmax") > 0 ? sc.real("observe.field_zmax") : 4.0 * F + 20.0;
  auto bins = [&](double bin) { return std::max(1.0, std::ceil(lx / bin)) * std::max(1.0, std::ceil(zmax / bin)); };
  const bool fields = sc.boolean("observe.fields"), columns = sc.boolean("observe.columns");
  z.field_bins = fields ? bins(sc.real("observe.field_bin")) : 0.0;
  z.window_bins = fields ? bins(sc.real("observe.window_bin")) : 0.0;
  z.columns = columns ? std::max(1.0, std::ceil(lx / sc.real("observe.column_dx"))) : 0.0;

  z.memory_bytes = n * kBytesPerSphere + z.cells * kBytesPerCell + z.field_bins * 7 * 8 + z.window_bins * 3 * 8;
  const double omega = sc.real("drive.omega");
  const bool driven = sc.str("drive.kind") != "none" && omega > 0 && !z_periodic;
  const double window = sc.integer("observe.window_periods") * (driven ? 2.0 * std::numbers::pi / omega : 1.0);
  double out = 48.0 / sc.real("run.energy_dt");
  if (sc.boolean("observe.com")) out += 32.0 / sc.real("observe.sample_dt");
  if (columns) out += z.columns * 16.0 / sc.real("observe.column_dt");
  if (fields) out += z.window_bins * 32.0 / window + z.field_bins * 16.0 / sc.real("observe.block_dt");
  z.output_bytes_per_time = out;
  return z;
}

void check_scene_limits(const Scene& scene, SceneLimits lim) {
  const SceneSizes z = estimate_scene_sizes(scene);
  if (lim.memory_bytes <= 0) lim.memory_bytes = physical_memory_bytes();
  std::vector<std::string> over;
  auto check = [&](const char* what, const char* keys, double est, double limit, const char* unit) {
    if (limit > 0 && est > limit)
      over.push_back(fmt::format("{} ({}): estimate {:.4g}{}, limit {:.4g}{}", what, keys, est, unit, limit, unit));
  };
  check("spheres", "particles.n / particles.layers x box.lx x box.ly", z.spheres, lim.spheres, "");
  check("cells", "box.*, cells.size, cells.height", z.cells, lim.cells, "");
  check("field bins", "box.lx, observe.field_bin, observe.field_zmax", z.field_bins, lim.field_bins, "");
  check("window bins", "box.lx, observe.window_bin, observe.field_zmax", z.window_bins, lim.window_bins, "");
  check("columns", "box.lx, observe.column_dx", z.columns, lim.columns, "");
  check("memory", "spheres and cells", z.memory_bytes / 1e9, lim.memory_bytes / 1e9, " GB");
  check("output per time unit", "observe.*_dt, run.energy_dt, bins", z.output_bytes_per_time / 1e6,
        lim.output_bytes_per_time / 1e6, " MB");
  if (over.empty()) return;
  std::string msg = fmt::format("{}: the scene is too large, refused before any work:", scene.origin());
  for (const auto& o : over) msg += "\n  " + o;
  throw InputError(msg);
}

}  // namespace lf::granular
