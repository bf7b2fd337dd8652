// Checking mode: the invariants an exact event-driven run must keep.
#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"
#include "granular/simulation_impl.hpp"

namespace lf::granular {

namespace {
constexpr double kOverlapTol = 1e-9;  // d
}

void Simulation::Impl::check_sphere(std::int32_t i, double at) const {
  const double xi = s.x_at(i, at), yi = s.y_at(i, at), zi = s.z_at(i, at);
  const double pos[3] = {xi, yi, zi};
  for (int w = 0; w < cfg.n_wall_axes; ++w) {
    const int d = cfg.wall_axes[w];
    if (!cfg.boundary[d]->contains(pos[d], kOverlapTol))
      throw RunError(fmt::format("check: sphere {} outside the {} boundary ({}) at t = {:.17g} "
                                 "({} = {:.17g})",
                                 i, "xyz"[d], cfg.boundary[d]->kind(), at, "xyz"[d], pos[d]));
  }
  if (cfg.box.has_floor()) {
    const double zf = cfg.drive->z(at);
    if (zi - 0.5 - zf < -kOverlapTol)
      throw RunError(fmt::format("check: sphere {} below the floor at t = {:.17g} (z = {:.17g}, "
                                 "z_f = {:.17g})", i, at, zi, zf));
  }
  // its cell must hold it (logical membership vs position; 1e-9 slack for the faces)
  const auto ci = grid.coords(s.p[i].cell);
  for (int d = 0; d < 3; ++d) {
    const int c = ci[d];
    const double lo = grid.face_lo(d, c), hi = grid.face_hi(d, c);
    double p = pos[d];
    if (grid.periodic[d] && p < lo - 0.5 * grid.length[d]) p += grid.length[d];
    if (p < lo - 1e-9 || p > hi + 1e-9)
      throw RunError(fmt::format("check: sphere {} outside its cell along dim {} at t = {:.17g} "
                                 "({:.17g} not in [{:.17g}, {:.17g}])", i, d, at, p, lo, hi));
  }
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        int cc[3] = {ci[0] + dx, ci[1] + dy, ci[2] + dz};
        bool skip = false;
        for (int d = 0; d < 3; ++d)
          if (cc[d] < 0 || cc[d] >= grid.n[d]) {
            if (!grid.periodic[d]) skip = true;
            cc[d] = (cc[d] + grid.n[d]) % grid.n[d];
          }
        if (skip) continue;
        for (std::int32_t j = grid.head[grid.cell_id(cc[0], cc[1], cc[2])].first; j >= 0; j = grid.next()[j]) {
          if (j == i) continue;
          double r[3] = {xi - s.x_at(j, at), yi - s.y_at(j, at), zi - s.z_at(j, at)};
          for (int d = 0; d < 3; ++d)
            if (cfg.wrap[d].periodic) r[d] -= cfg.wrap[d].length * std::round(r[d] / cfg.wrap[d].length);
          const double dist = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
          if (dist < 1.0 - kOverlapTol)
            throw RunError(fmt::format("check: spheres {} and {} overlap by {:.3g} d at t = {:.17g}",
                                       i, j, 1.0 - dist, at));
        }
      }
}

void Simulation::Impl::check_all(double at) const {
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s.p[k].t > at) throw RunError(fmt::format("check: sphere {} ahead of time", k));
    check_sphere(static_cast<std::int32_t>(k), at);
  }
  // energy balance: kinetic + potential = initial + floor work - dissipated
  double ke = 0, pe = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double vz = s.vz_at(k, at);
    ke += 0.5 * (s.p[k].vx * s.p[k].vx + s.p[k].vy * s.p[k].vy + vz * vz);
    pe += cfg.g * s.z_at(k, at);
  }
  const double residual = ke + pe - (e_initial + floor_work - dissipated);
  const double scale = std::abs(ke) + std::abs(pe) + std::abs(e_initial) + std::abs(floor_work) +
                       std::abs(dissipated) + 1.0;
  if (std::abs(residual) > 1e-9 * scale)
    throw RunError(fmt::format("check: energy balance open at t = {:.17g}: kinetic {:.17g} + "
                               "potential {:.17g} - (initial {:.17g} + floor work {:.17g} - "
                               "dissipated {:.17g}) = {:.3g}",
                               at, ke, pe, e_initial, floor_work, dissipated, residual));
}

}  // namespace lf::granular
