// Fuzz target: the granular scene reader (TOML text plus --set overrides, as
// `granular run SCENE --set K=V` reads them) and the size check that follows it.
// Input: TOML, then optionally a NUL byte and one --set KEY=VALUE per line.
#include <cstdint>

#include "common/scene.hpp"
#include "granular/scene_limits.hpp"
#include "granular/scene_schema.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto input = lf::fuzz::document_and_sets(data, size);
  const std::string& text = input.first;
  const std::vector<std::string>& sets = input.second;
  lf::fuzz::refused_or_read([&] {
    const lf::Scene scene = lf::Scene::parse(lf::granular::granular_schema(), text, "fuzz.toml", sets);
    (void)scene.to_toml();
    lf::granular::check_scene_limits(scene);
  });
  return 0;
}
