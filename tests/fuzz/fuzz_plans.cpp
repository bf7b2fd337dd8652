// Fuzz target: the sweep plan (`granular sweep PLAN.toml`) and the report plan
// (`compare REPORT.toml`) readers. Input: the plan's TOML, then optionally a NUL byte and
// --set lines. The sweep plan names its base scene by a path; the seeds use an absolute
// one, so the fuzzer also reaches the base scene's checks.
#include <cstdint>

#include "common/scene.hpp"
#include "fitting/report/scene_schema.hpp"
#include "granular/sweep/sweep_plan.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto input = lf::fuzz::document_and_sets(data, size);
  const std::string& text = input.first;
  const std::vector<std::string>& sets = input.second;
  const auto plan = lf::fuzz::scratch_file(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), ".toml");
  lf::fuzz::refused_or_read([&] {
    const auto p = lf::granular::sweep::load_plan(plan, sets);
    if (!p.points.empty()) (void)p.scene_of(p.points.front());
  });
  lf::fuzz::refused_or_read([&] {
    (void)lf::Scene::parse(lf::fitting::report::report_schema(), text, "fuzz_report.toml", sets);
  });
  return 0;
}
