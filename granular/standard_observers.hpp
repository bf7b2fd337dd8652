#pragma once
// The observers `granular run` (and sweeps) attach by default; each reads its own
// observe.* keys and may decide to be inactive. To add one: one line in
// standard_observers.cpp.
#include <memory>
#include <vector>

#include "common/scene.hpp"
#include "granular/observer.hpp"

namespace lf::granular {

std::vector<std::unique_ptr<Observer>> make_standard_observers(const Scene& scene);

}  // namespace lf::granular
