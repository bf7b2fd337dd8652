// Initial state: a jittered lattice (non-overlapping by construction) and Gaussian
// velocities from the run's seed; then the cell grid is laid out and filled.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "common/error.hpp"
#include "granular/simulation_impl.hpp"

namespace lf::granular {

namespace {

// n sites spread over [a, b] with spacing >= s (at least one site, in the middle).
struct Axis {
  int n = 1;
  double first = 0, step = 0;
};

Axis walled_axis(double length, double s) {
  const double m = 0.05;  // gap to each wall
  const double usable = length - 1.0 - 2.0 * m;
  Axis ax;
  if (usable <= 0) {
    ax.first = 0.5 * length;
    return ax;
  }
  ax.n = static_cast<int>(std::floor(usable / s)) + 1;
  ax.step = ax.n > 1 ? usable / (ax.n - 1) : 0.0;
  ax.first = ax.n > 1 ? 0.5 + m : 0.5 * length;
  return ax;
}

Axis periodic_axis(double length, double s) {
  Axis ax;
  ax.n = std::max(1, static_cast<int>(std::floor(length / s)));
  ax.step = length / ax.n;
  ax.first = 0.5 * ax.step;
  return ax;
}

}  // namespace

void Simulation::Impl::initial_state() {
  const std::size_t n = s.size();
  const double spacing = scene.real("particles.lattice_spacing");
  const double jitter = scene.real("particles.jitter");
  const double T0 = scene.real("particles.temperature");
  Rng pos_rng(seed, 0), vel_rng(seed, 1);

  const Box& box = cfg.box;
  const Axis ax = cfg.wrap[0].periodic ? periodic_axis(box.lx, spacing) : walled_axis(box.lx, spacing);
  const Axis ay = cfg.wrap[1].periodic ? periodic_axis(box.ly, spacing) : walled_axis(box.ly, spacing);
  Axis az;
  if (box.z_periodic) {
    az = periodic_axis(box.lz, spacing);
    const std::size_t sites = static_cast<std::size_t>(ax.n) * ay.n * az.n;
    if (sites < n)
      throw InputError(fmt::format(
          "{}: particles.lattice_spacing: {} spheres do not fit the initial lattice of the "
          "periodic box ({} sites of spacing >= {}); lower particles.lattice_spacing (> 1) or "
          "the density",
          scene.origin(), n, sites, spacing));
  } else {
    az.n = static_cast<int>((n + static_cast<std::size_t>(ax.n) * ay.n - 1) /
                            (static_cast<std::size_t>(ax.n) * ay.n));
    az.step = spacing;
    az.first = cfg.drive->z_max() + 0.5 + 0.05 + 0.5 * (spacing - 1.0);
  }
  const std::size_t sites = static_cast<std::size_t>(ax.n) * ay.n * az.n;
  if (!box.z_periodic) {  // the lattice's top row (with its jitter) under a lid, if any
    const double top = az.first + (az.n - 1) * az.step + 0.5 * jitter * (spacing - 1.0);
    if (!cfg.boundary[2]->contains(top, 0.0))
      throw InputError(fmt::format(
          "{}: box.lid_height: the initial lattice of {} spheres reaches z = {} and does not fit "
          "under the lid; raise box.lid_height or lower particles.lattice_spacing",
          scene.origin(), n, top + 0.5));
  }
  // which sites are filled: all the lowest ones for the bed, a random subset for a gas
  std::vector<std::size_t> order(sites);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (box.z_periodic) {
    for (std::size_t k = sites; k > 1; --k) {  // Fisher-Yates with our generator
      const std::size_t r = static_cast<std::size_t>(pos_rng.uniform() * static_cast<double>(k));
      std::swap(order[k - 1], order[std::min(r, k - 1)]);
    }
    std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n));
  }
  auto gap = [&](const Axis& a) { return a.n > 1 ? std::max(0.0, a.step - 1.0) : 0.0; };
  const double jx = 0.5 * jitter * gap(ax), jy = 0.5 * jitter * gap(ay),
               jz = 0.5 * jitter * (box.z_periodic ? gap(az) : spacing - 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t site = order[k];
    const std::size_t ix = site % ax.n, iy = (site / ax.n) % ay.n, iz = site / (ax.n * ay.n);
    s.p[k].x = ax.first + ix * ax.step + jx * (2.0 * pos_rng.uniform() - 1.0);
    s.p[k].y = ay.first + iy * ay.step + jy * (2.0 * pos_rng.uniform() - 1.0);
    s.p[k].z = az.first + iz * az.step + jz * (2.0 * pos_rng.uniform() - 1.0);
    // jitter never pushes a sphere into a wall (clamping only moves it towards its site)
    auto inside = [](double v, double L) {
      return L - 1.0 > 4e-6 ? std::clamp(v, 0.5 + 1e-6, L - 0.5 - 1e-6) : 0.5 * L;
    };
    if (!cfg.wrap[0].periodic) s.p[k].x = inside(s.p[k].x, box.lx);
    if (!cfg.wrap[1].periodic) s.p[k].y = inside(s.p[k].y, box.ly);
  }
  const double sd = std::sqrt(T0);
  for (std::size_t k = 0; k < n; ++k) {
    s.p[k].vx = sd * vel_rng.normal();
    s.p[k].vy = sd * vel_rng.normal();
    s.p[k].vz = sd * vel_rng.normal();
  }
  if (box.z_periodic && n > 1 && T0 > 0) {
    // a gas at rest with temperature exactly T0
    double m[3] = {0, 0, 0};
    for (std::size_t k = 0; k < n; ++k) m[0] += s.p[k].vx, m[1] += s.p[k].vy, m[2] += s.p[k].vz;
    for (double& c : m) c /= static_cast<double>(n);
    double sq = 0;
    for (std::size_t k = 0; k < n; ++k) {
      s.p[k].vx -= m[0], s.p[k].vy -= m[1], s.p[k].vz -= m[2];
      sq += s.p[k].vx * s.p[k].vx + s.p[k].vy * s.p[k].vy + s.p[k].vz * s.p[k].vz;
    }
    const double f = std::sqrt(3.0 * static_cast<double>(n) * T0 / sq);
    for (std::size_t k = 0; k < n; ++k) s.p[k].vx *= f, s.p[k].vy *= f, s.p[k].vz *= f;
  }
  for (std::size_t k = 0; k < n; ++k) {
    s.p[k].t = 0.0;
    s.p[k].counter = 0;
  }
  rng = vel_rng;  // the generator's state travels with checkpoints

  // the cell grid along z
  const double cs = scene.real("cells.size");
  if (box.z_periodic) {
    grid.n[2] = std::max(1, static_cast<int>(std::floor(box.lz / cs)));
    grid.size[2] = box.lz / grid.n[2];
    grid.lo[2] = 0.0;
    grid.length[2] = box.lz;
  } else {
    double height = scene.real("cells.height");
    if (height <= 0) {
      const double top = az.first + (az.n - 1) * az.step;
      height = std::max(4.0 * static_cast<double>(n) / (box.lx * box.ly) + 20.0, top + 10.0);
    }
    grid.lo[2] = cfg.drive->z_min();
    grid.n[2] = std::max(1, static_cast<int>(std::ceil(height / cs)));
    grid.size[2] = cs;
    grid.length[2] = std::numeric_limits<double>::infinity();  // not periodic: no length
  }
  const std::size_t cells = static_cast<std::size_t>(grid.n[0]) * grid.n[1] * grid.n[2];
  if (cells > 200000000)
    throw InputError(fmt::format("{}: cells.height: the cell grid would have {} cells", scene.origin(), cells));
  grid.setup(n);
  for (std::size_t k = 0; k < n; ++k) {
    s.p[k].cell = grid.cell_id(grid.coord(0, s.p[k].x), grid.coord(1, s.p[k].y), grid.coord(2, s.p[k].z));
    grid.insert(static_cast<std::int32_t>(k), s.p[k].cell);
  }
}

}  // namespace lf::granular
