// The paper plan: profiles applied to the sweep files, refusals naming the key, the point
// choice by eps, and the cost estimate against arithmetic done here from the plan's numbers.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "pipeline/cost.hpp"
#include "pipeline/paper_pipeline.hpp"
#include "pipeline/paper_plan.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kSrc = LF_SOURCE_DIR;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("lf_paper_plan_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(PaperPlan, EveryKthKeepsTheEnds) {
  const std::vector<double> v{1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(lf::pipeline::every_kth(v, 1), v);
  EXPECT_EQ(lf::pipeline::every_kth(v, 3), (std::vector<double>{1, 4, 7}));
  EXPECT_EQ(lf::pipeline::every_kth(v, 4), (std::vector<double>{1, 5, 7}));
  EXPECT_EQ(lf::pipeline::every_kth({1, 2}, 5), (std::vector<double>{1, 2}));
  EXPECT_EQ(lf::pipeline::every_kth(v, 3, {5.0, 9.0}), (std::vector<double>{1, 4, 5, 7}));  // 9 is not in v
}

// The quick profile's stride keeps the n(x,t) figure's frequency in every sweep that has it,
// so the figure shows each box width (it showed two: narrow EBC's omega = 35 was dropped)
TEST(PaperPlan, QuickStrideKeepsTheSpacetimeFrequency) {
  const auto full = lf::pipeline::load_paper_plan(kSrc / "configs/paper/paper.toml", "full", {}, "/tmp/x");
  const auto quick = lf::pipeline::load_paper_plan(kSrc / "configs/paper/paper.toml", "quick", {}, "/tmp/x");
  const double w = quick.scene.real("report.spacetime_omega");
  ASSERT_EQ(full.sweeps.size(), quick.sweeps.size());
  for (std::size_t i = 0; i < full.sweeps.size(); ++i) {
    auto has = [&](const auto& s) {
      for (const auto& pt : s.plan.points)
        if (pt.omega == w) return true;
      return false;
    };
    EXPECT_EQ(has(quick.sweeps[i]), has(full.sweeps[i])) << full.sweeps[i].name;
  }
}

TEST(PaperPlan, QuickProfileShortensEverySweepPoint) {
  const auto p = lf::pipeline::load_paper_plan(kSrc / "configs/paper/paper.toml", "quick", {}, "/tmp/x");
  ASSERT_EQ(p.profile, "quick");
  for (const auto& s : p.sweeps) {
    EXPECT_EQ(s.plan.out_dir, fs::path("/tmp/x/sweeps") / s.name);
    for (const auto& pt : s.plan.points) {
      const auto sc = s.plan.scene_of(pt);
      EXPECT_DOUBLE_EQ(sc.real("run.duration"), 300.0) << pt.name;
      // a continued point keeps its shorter transient (paper_continuation: 20 time units)
      EXPECT_DOUBLE_EQ(sc.real("observe.transient"), pt.start_from.empty() ? 50.0 : 20.0) << pt.name;
      EXPECT_EQ(pt.seed_index, 0) << pt.name;
    }
  }
  // the full profile is the sweep files as written: the narrow EBC plan's 12 far points and
  // 42 near points at two seeds
  const auto f = lf::pipeline::load_paper_plan(kSrc / "configs/paper/paper.toml", "full", {}, "");
  EXPECT_EQ(f.out_dir, fs::path("out/paper/full"));
  EXPECT_EQ(f.sweeps.at(0).plan.points.size(), 12u + 2u * 42u);
  // a quick point keeps its full twin's seed: the same trajectory, only shorter
  const auto& q0 = p.sweeps.at(0).plan.points.at(0);
  EXPECT_EQ(q0.seed, f.sweeps.at(0).plan.points.at(0).seed);
}

TEST(PaperPlan, BadKeyAndMissingFilesAreRefusedByName) {
  const fs::path d = temp_dir("bad");
  write(d / "bad_key.toml", "[plan]\nsweeps = [\"s.toml\"]\n[quick]\nduraton = 3.0\n");
  try {
    (void)lf::pipeline::load_paper_plan(d / "bad_key.toml", "", {}, "");
    FAIL() << "no error";
  } catch (const lf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("quick.duraton"), std::string::npos) << e.what();
  }
  write(d / "no_sweep.toml", "[plan]\nsweeps = [\"absent.toml\"]\n");
  try {
    (void)lf::pipeline::load_paper_plan(d / "no_sweep.toml", "", {}, "");
    FAIL() << "no error";
  } catch (const lf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.toml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("plan.sweeps"), std::string::npos) << e.what();
  }
  // a profile whose transient is not below its duration
  write(d / "long_transient.toml", "[plan]\nsweeps = [\"" + (kSrc / "configs/sweeps/tiny.toml").string() +
                                       "\"]\n[quick]\nduration = 5.0\ntransient = 5.0\n");
  EXPECT_THROW((void)lf::pipeline::load_paper_plan(d / "long_transient.toml", "quick", {}, d), lf::InputError);
  fs::remove_all(d);
}

TEST(PaperPlan, NearestByEpsPerBranchEachPointOnce) {
  const std::vector<double> eps{-0.2, -0.05, 0.01, 0.1, -0.1, 0.0, 0.3};
  const std::vector<std::string> br{"a", "a", "a", "a", "b", "b", "b"};
  const auto idx = lf::pipeline::nearest_by_eps(eps, br, {0.0, 0.02, 0.5});
  // branch a: 0.0 -> 0.01 (index 2); 0.02 -> the nearest not yet taken: -0.05 (index 1, 0.07
  // away) against 0.1 (0.08 away); 0.5 -> 0.1 (index 3). Branch b: 0.0 -> 5, 0.02 -> -0.1 (4,
  // 0.12 away; 0.3 is 0.28), 0.5 -> 0.3 (6).
  EXPECT_EQ(idx, (std::vector<std::size_t>{2, 1, 3, 5, 4, 6}));
}

TEST(PaperPlan, EstimateUsesTheFinishedPointsRates) {
  const fs::path d = temp_dir("cost");
  write(d / "plan.toml", "[plan]\nsweeps = [\"" + (kSrc / "configs/sweeps/tiny.toml").string() +
                             "\"]\n[cost]\nevents_per_sphere_time = 10.0\nevents_per_second = 1000.0\n"
                             "[quick]\nduration = 8.0\ntransient = 2.0\n");
  const auto plan = lf::pipeline::load_paper_plan(d / "plan.toml", "quick", {}, d / "out");
  // the tiny sweep: 20 x 5 box, 4 layers: 400 spheres, two points of 8 time units
  auto est = lf::pipeline::estimate_cost(plan, 1);
  EXPECT_DOUBLE_EQ(est["events"].get<double>(), 2 * 400.0 * 8.0 * 10.0);
  EXPECT_DOUBLE_EQ(est["cpu_hours"].get<double>(), 2 * 400.0 * 8.0 * 10.0 / 1000.0 / 3600.0);
  EXPECT_DOUBLE_EQ(est["wall_hours"].get<double>(), est["cpu_hours"].get<double>());
  // with two workers the two points run at once: half the wall time
  EXPECT_DOUBLE_EQ(lf::pipeline::estimate_cost(plan, 2)["wall_hours"].get<double>(),
                   est["cpu_hours"].get<double>() / 2);
  // one point finished: its measured rates (400 spheres, 8 units, 64 000 events in 2 s: 20
  // events per sphere and unit, 32 000 events/s) price the other
  const auto& p0 = plan.sweeps[0].plan.points[0];
  fs::create_directories(plan.sweeps[0].plan.out_dir / p0.name);
  write(plan.sweeps[0].plan.out_dir / p0.name / "result.json",
        R"({"events": 64000, "t_end": 8.0, "wall_seconds": 2.0, "n_particles": 400})");
  est = lf::pipeline::estimate_cost(plan, 1);
  EXPECT_EQ(est["sweeps"][0]["finished"].get<int>(), 1);
  EXPECT_EQ(est["sweeps"][0]["rates_from"].get<std::string>(), "its finished points");
  EXPECT_DOUBLE_EQ(est["events"].get<double>(), 400.0 * 8.0 * 20.0);
  EXPECT_DOUBLE_EQ(est["cpu_hours"].get<double>(), 400.0 * 8.0 * 20.0 / 32000.0 / 3600.0);
  const auto spent = lf::pipeline::spent_cost(plan);
  EXPECT_DOUBLE_EQ(spent["events"].get<double>(), 64000.0);
  EXPECT_DOUBLE_EQ(spent["cpu_hours"].get<double>(), 2.0 / 3600.0);
  fs::remove_all(d);
}

TEST(PaperPlan, UnfinishedSweepIsRefusedWithoutRunNamingIt) {
  const fs::path d = temp_dir("refuse");
  const auto plan = lf::pipeline::load_paper_plan(kSrc / "configs/paper/tiny.toml", "quick", {}, d / "out");
  lf::pipeline::PipelineOptions o;
  try {
    (void)lf::pipeline::run_paper(plan, o);
    FAIL() << "no error";
  } catch (const lf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep 'tiny'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--run"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(d / "out")) << "refused, yet it wrote";
  fs::remove_all(d);
}

}  // namespace
