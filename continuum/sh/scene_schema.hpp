#pragma once
// The scene schema of `leidenfrost continuum sh` (keys, defaults, ranges, units, docs).
#include "common/scene.hpp"

namespace lf::sh {

const lf::SceneSchema& scene_schema();

}  // namespace lf::sh
