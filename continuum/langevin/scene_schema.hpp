#pragma once
// The `amplitude` scene (configs/continuum/amplitude*.toml): every key of a Langevin
// ensemble run with its default, range, unit and documentation; command-line flags of
// `leidenfrost continuum amplitude` override the file (they are applied as --set).
#include "common/scene.hpp"
#include "continuum/langevin/ensemble.hpp"

namespace lf::langevin {

const SceneSchema& scene_schema();
// The ensemble configuration a (validated) scene describes.
EnsembleConfig config_from_scene(const Scene& sc);

}  // namespace lf::langevin
