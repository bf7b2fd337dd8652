#include <filesystem>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "common/provenance.hpp"

namespace lf::app {

Scene load_scene(const SceneSchema& schema, const std::string& file, const CommonOptions& o) {
  if (!o.from.empty()) {
    if (!file.empty())
      throw InputError(fmt::format("give either a scene file ('{}') or --from '{}', not both", file, o.from));
    std::string text;
    try {
      text = read_scene_text(o.from);
    } catch (const InputError&) {
      throw InputError(fmt::format("--from '{}': not an output of leidenfrost (no /scene dataset)", o.from));
    }
    return Scene::parse(schema, text, o.from + ":/scene", o.sets);
  }
  if (file.empty()) return Scene::defaults(schema, o.sets);
  if (std::error_code ec; !std::filesystem::exists(file, ec)) throw InputError(fmt::format("no such scene file '{}'", file));
  return Scene::load(schema, file, o.sets);
}

}  // namespace lf::app
