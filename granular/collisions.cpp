// The event handlers: what a pair, floor, wall or cell-crossing event does to its spheres.
// Each advances its spheres to the event, applies the rule, and predicts them again.
#include <array>
#include <cmath>

#include "granular/simulation_impl.hpp"

namespace lf::granular {

double Simulation::Impl::restitution(std::int32_t i, std::int32_t j, double te, double r) const {
  // TC model: elastic when either partner collided less than t_c ago
  const double t_c = cfg.t_c;
  if (te - ev[i].last_collision < t_c) return 1.0;
  if (j >= 0 && te - ev[j].last_collision < t_c) return 1.0;
  return r;
}

void Simulation::Impl::collide_pair(std::int32_t i, std::int32_t j, double te) {
  prefetch.partner_known(j, queue, ev, s, grid, cfg.scan);
  s.advance(i, te);
  s.advance(j, te);
  double rx = s.p[i].x - s.p[j].x, ry = s.p[i].y - s.p[j].y, rz = s.p[i].z - s.p[j].z;
  // minimum image (the partners touch: |r| is about 1 or about L - 1)
  if (cfg.wrap[0].periodic) rx = cfg.wrap[0].image(rx);
  if (cfg.wrap[1].periodic) ry = cfg.wrap[1].image(ry);
  if (cfg.wrap[2].periodic) rz = cfg.wrap[2].image(rz);
  const double inv = 1.0 / std::sqrt(rx * rx + ry * ry + rz * rz);
  rx *= inv, ry *= inv, rz *= inv;
  const double vn = (s.p[i].vx - s.p[j].vx) * rx + (s.p[i].vy - s.p[j].vy) * ry + (s.p[i].vz - s.p[j].vz) * rz;
  if (vn < 0.0) {
    const double r = restitution(i, j, te, cfg.r_pair);
    const double f = 0.5 * (1.0 + r) * vn;
    s.p[i].vx -= f * rx, s.p[i].vy -= f * ry, s.p[i].vz -= f * rz;
    s.p[j].vx += f * rx, s.p[j].vy += f * ry, s.p[j].vz += f * rz;
    dissipated += 0.25 * (1.0 - r * r) * vn * vn;
  }
  ++s.p[i].counter, ++s.p[j].counter;
  ev[i].last_collision = ev[j].last_collision = te;
  predict_local(i);
  predict_local(j);
  reschedule(i, te);
  reschedule(j, te);
}

void Simulation::Impl::collide_floor(std::int32_t i, double te) {
  s.advance(i, te);
  const double uf = cfg.drive->vz(te);
  const double w = s.p[i].vz - uf;
  if (w < 0.0) {
    const double r = restitution(i, -1, te, cfg.r_floor);
    const double vnew = uf - r * w;
    floor_work += (vnew - s.p[i].vz) * uf;  // impulse x floor velocity
    dissipated += 0.5 * (1.0 - r * r) * w * w;
    s.p[i].vz = vnew;
  }
  ++s.p[i].counter;
  ev[i].last_collision = te;
  predict_local(i);
  reschedule(i, te);
}

void Simulation::Impl::collide_wall(std::int32_t i, int axis, double te) {
  s.advance(i, te);
  Sphere& p = s.p[i];
  double& v = axis == 0 ? p.vx : axis == 1 ? p.vy : p.vz;
  const double pos = axis == 0 ? p.x : axis == 1 ? p.y : p.z;
  const Boundary& b = *cfg.boundary[axis];
  if (b.approaching(pos, v)) {
    const double r = restitution(i, -1, te, b.restitution());
    dissipated += 0.5 * (1.0 - r * r) * v * v;
    v = -r * v;
  }
  ++p.counter;
  ev[i].last_collision = te;
  predict_local(i);
  reschedule(i, te);
}

void Simulation::Impl::cross_cell(std::int32_t i, double te) {
  s.advance(i, te);
  const int code = ev[i].partner;
  const int d = code >> 1;
  const bool up = code & 1;
  std::array<int, 3> c = grid.coords(s.p[i].cell);
  c[d] += up ? 1 : -1;
  if (cfg.wrap[d].periodic) {
    double& pos = d == 0 ? s.p[i].x : d == 1 ? s.p[i].y : s.p[i].z;
    const double L = cfg.wrap[d].length;
    if (c[d] == grid.n[d]) c[d] = 0, pos -= L;
    if (c[d] < 0) c[d] = grid.n[d] - 1, pos += L;
  }
  grid.remove(i, s.p[i].cell);
  s.p[i].cell = grid.cell_id(c[0], c[1], c[2]);
  grid.insert(i, s.p[i].cell);
  reschedule(i, te);
}

}  // namespace lf::granular
