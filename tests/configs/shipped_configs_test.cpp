// Every shipped config parses against its schema and is a possible run: the granular
// scenes build their initial state and run a little under the checking mode, every point
// of every sweep resolves to a scene the engine accepts, and the continuum and report
// files load. (They parse today; this keeps them so when a key is renamed or a range
// tightened.)
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/scene.hpp"
#include "continuum/langevin/scene_schema.hpp"
#include "continuum/sh/scene_schema.hpp"
#include "fitting/report/scene_schema.hpp"
#include "granular/scene_schema.hpp"
#include "pipeline/paper_plan.hpp"
#include "granular/simulation.hpp"
#include "granular/sweep/sweep_plan.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> configs(const std::string& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(LF_SOURCE_DIR) / "configs" / dir))
    if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  EXPECT_FALSE(out.empty()) << "no configs under configs/" << dir;
  return out;
}

void dry_run(const lf::Scene& sc, const std::string& what) {
  lf::granular::Simulation sim(sc);
  sim.set_checking(true, 0.05);
  EXPECT_NO_THROW(sim.run(0.1)) << what;
  EXPECT_GT(sim.n_particles(), 0u) << what;
}

TEST(ShippedConfigs, GranularScenesRun) {
  for (const std::string dir : {"granular", "validation"})
    for (const auto& f : configs(dir)) {
      SCOPED_TRACE(f.string());
      dry_run(lf::Scene::load(lf::granular::granular_schema(), f), f.string());
    }
}

TEST(ShippedConfigs, EverySweepPointIsARun) {
  for (const auto& f : configs("sweeps")) {
    SCOPED_TRACE(f.string());
    const auto plan = lf::granular::sweep::load_plan(f);
    ASSERT_FALSE(plan.points.empty()) << f;
    for (const auto& p : plan.points) {
      const lf::Scene sc = plan.scene_of(p);  // validated against the granular schema
      EXPECT_EQ(sc.str("box.x_boundary"), p.boundary) << p.name;
    }
    // one point of each sweep built and run a little (they share their base scene)
    dry_run(plan.scene_of(plan.points.front()), f.string());
  }
}

TEST(ShippedConfigs, ContinuumScenesLoad) {
  for (const auto& f : configs("continuum")) {
    SCOPED_TRACE(f.string());
    const bool sh = f.filename().string().rfind("sh", 0) == 0;
    EXPECT_NO_THROW((void)lf::Scene::load(sh ? lf::sh::scene_schema() : lf::langevin::scene_schema(), f));
  }
}

TEST(ShippedConfigs, PaperPlansLoadInBothProfiles) {
  for (const auto& f : configs("paper"))
    for (const char* profile : {"quick", "full"}) {
      SCOPED_TRACE(f.string() + " " + profile);
      const auto p = lf::pipeline::load_paper_plan(f, profile, {}, "");
      EXPECT_FALSE(p.sweeps.empty());
    }
}

TEST(ShippedConfigs, ReportsLoad) {
  for (const auto& f : configs("reports")) {
    SCOPED_TRACE(f.string());
    EXPECT_NO_THROW((void)lf::Scene::load(lf::fitting::report::report_schema(), f));
  }
}

}  // namespace
