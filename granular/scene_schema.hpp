#pragma once
// The scene schema of granular runs: every key with default, range, unit and doc.
// docs/scenes.md is generated from granular_schema().markdown().
#include "common/scene.hpp"

namespace lf::granular {

// Engine keys (box.*, particles.*, floor.*, drive.*, gravity.*, cells.*, run.*) and the
// observers' keys (observe.*). Built once; thread-safe.
const lf::SceneSchema& granular_schema();

}  // namespace lf::granular
