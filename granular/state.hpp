#pragma once
// Particle state, structure of arrays, with lazy updates: sphere k is at (x[k], y[k], z[k])
// with velocity (vx[k], vy[k], vz[k]) at ITS OWN time t[k]; between events it flies
// ballistically under gravity g (-z direction), so its position at a later time s is
//   x + vx (s - t),  y + vy (s - t),  z + vz (s - t) - g (s - t)^2 / 2,  vz - g (s - t).
// Only the partners of an event are advanced; position_at() gives anyone's position now.
#include <cstdint>
#include <vector>

namespace lf::granular {

struct State {
  std::vector<double> x, y, z, vx, vy, vz;  // at the particle's own time t[k]
  std::vector<double> t;                    // local time of the stored coordinates
  std::vector<double> last_collision;       // time of the last collision (TC model)
  std::vector<std::uint32_t> counter;       // collisions so far (event invalidation)
  double g = 1.0;                           // gravity, along -z

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);

  // Position/velocity of sphere k at time s >= t[k] (read-only; the state is not changed).
  double x_at(std::size_t k, double s) const { return x[k] + vx[k] * (s - t[k]); }
  double y_at(std::size_t k, double s) const { return y[k] + vy[k] * (s - t[k]); }
  double z_at(std::size_t k, double s) const {
    const double d = s - t[k];
    return z[k] + d * (vz[k] - 0.5 * g * d);
  }
  double vz_at(std::size_t k, double s) const { return vz[k] - g * (s - t[k]); }

  // Move sphere k's stored coordinates forward to time s (same trajectory).
  void advance(std::size_t k, double s) {
    const double d = s - t[k];
    if (d == 0.0) return;
    x[k] += vx[k] * d;
    y[k] += vy[k] * d;
    z[k] += d * (vz[k] - 0.5 * g * d);
    vz[k] -= g * d;
    t[k] = s;
  }
};

inline void State::resize(std::size_t n) {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &t, &last_collision}) v->assign(n, 0.0);
  counter.assign(n, 0);
}

}  // namespace lf::granular
