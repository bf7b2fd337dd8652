#pragma once
// Shared helpers of the granular tests.
#include <string>
#include <vector>

#include "common/scene.hpp"
#include "granular/scene_schema.hpp"

namespace lf::granular::test {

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
