#pragma once
// Shared helpers of the granular tests.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "common/scene.hpp"
#include "granular/scene_schema.hpp"

namespace lf::granular::test {

// First t >= t0 with gap(t) <= 0, by scanning with step h and bisecting: independent of the
// engine's quadratic / lower-bound contact solvers.
inline double brute_contact(const std::function<double(double)>& gap, double t0, double horizon,
                            double h = 2e-6) {
  double a = t0, ga = gap(a);
  for (double b = t0 + h; b < t0 + horizon; b += h) {
    const double gb = gap(b);
    if (gb <= 0.0 && ga > 0.0) {
      double lo = a, hi = b;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (gap(mid) > 0.0 ? lo : hi) = mid;
      }
      return hi;
    }
    a = b, ga = gb;
  }
  return INFINITY;
}

inline lf::Scene scene(const std::vector<std::string>& sets) {
  return lf::Scene::defaults(lf::granular::granular_schema(), sets);
}

// A periodic cube of N elastic spheres at packing fraction phi, T = 1, no gravity.
inline lf::Scene gas(int n, double phi, double r = 1.0, std::uint64_t seed = 7) {
  return scene({"box.x_boundary=\"pbc\"", "box.y_boundary=\"pbc\"", "box.z_boundary=\"pbc\"",
                "gravity.g=0.0", "particles.n=" + std::to_string(n),
                "particles.packing_fraction=" + std::to_string(phi),
                "particles.restitution=" + std::to_string(r), "particles.tc=0.0",
                "run.seed=" + std::to_string(seed)});
}

}  // namespace lf::granular::test
