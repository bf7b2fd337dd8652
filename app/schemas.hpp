#pragma once
// Every scene kind the program reads, by name (for `leidenfrost scenes` and docs/scenes.md).
#include <string>
#include <utility>
#include <vector>

#include "common/scene.hpp"

namespace lf::app {
const std::vector<std::pair<std::string, const SceneSchema*>>& scene_schemas();
}
