#pragma once
// Particle state with lazy updates: sphere k is at (x, y, z) with velocity (vx, vy, vz) at
// ITS OWN time t (all in the record p[k]); between events it flies ballistically under
// gravity g (-z direction), so its position at a later time s is
//   x + vx (s - t),  y + vy (s - t),  z + vz (s - t) - g (s - t)^2 / 2,  vz - g (s - t).
// Only the partners of an event are advanced; x_at() etc. give anyone's position now.
//
// Layout: the fields the pair search reads for every candidate (coordinates, velocity, own
// time, collision counter) are packed into one 64-byte, cache-line-aligned record, so a
// candidate costs one cache line, not seven; the sphere's cell fills the last four bytes.
#include <cstdint>
#include <vector>

namespace lf::granular {

struct alignas(64) Sphere {
  double x, y, z, vx, vy, vz;  // at the sphere's own time t
  double t;                    // local time of the stored coordinates
  std::uint32_t counter;       // collisions so far (event invalidation)
  std::int32_t cell;           // its cell (CellGrid::cell_id): read with the record at every
                               // event, so it costs no cache line of its own
};
static_assert(sizeof(Sphere) == 64, "one cache line per sphere");

struct State {
  std::vector<Sphere> p;               // hot per-sphere record
  double g = 1.0;                      // gravity, along -z

  std::size_t size() const { return p.size(); }
  void resize(std::size_t n) {
    p.assign(n, Sphere{0, 0, 0, 0, 0, 0, 0, 0, 0});
  }

  // One field of every sphere, in index order (checkpoints, tests): column(&Sphere::x).
  template <class T>
  std::vector<T> column(T Sphere::*field) const {
    std::vector<T> out(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) out[k] = p[k].*field;
    return out;
  }

  // Position/velocity of sphere k at time s >= t (read-only; the state is not changed).
  double x_at(std::size_t k, double s) const { return p[k].x + p[k].vx * (s - p[k].t); }
  double y_at(std::size_t k, double s) const { return p[k].y + p[k].vy * (s - p[k].t); }
  double z_at(std::size_t k, double s) const {
    const double d = s - p[k].t;
    return p[k].z + d * (p[k].vz - 0.5 * g * d);
  }
  double vz_at(std::size_t k, double s) const { return p[k].vz - g * (s - p[k].t); }

  // Move sphere k's stored coordinates forward to time s (same trajectory).
  void advance(std::size_t k, double s) {
    Sphere& q = p[k];
    const double d = s - q.t;
    if (d == 0.0) return;
    q.x += q.vx * d;
    q.y += q.vy * d;
    q.z += d * (q.vz - 0.5 * g * d);
    q.vz -= g * d;
    q.t = s;
  }
};

}  // namespace lf::granular
