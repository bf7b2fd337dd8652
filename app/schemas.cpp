#include "app/schemas.hpp"

#include "continuum/langevin/scene_schema.hpp"
#include "continuum/sh/scene_schema.hpp"
#include "fitting/report/scene_schema.hpp"
#include "granular/scene_schema.hpp"
#include "granular/sweep/sweep_plan.hpp"
#include "pipeline/plan_schema.hpp"

namespace lf::app {

const std::vector<std::pair<std::string, const SceneSchema*>>& scene_schemas() {
  static const std::vector<std::pair<std::string, const SceneSchema*>> all = {
      {"granular", &granular::granular_schema()},
      {"swift-hohenberg", &sh::scene_schema()},
      {"amplitude", &langevin::scene_schema()},
      {"sweep", &granular::sweep::sweep_schema()},
      {"report", &fitting::report::report_schema()},
      {"paper", &pipeline::paper_plan_schema()},
  };
  return all;
}

}  // namespace lf::app
