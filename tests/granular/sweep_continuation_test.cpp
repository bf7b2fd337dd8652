// Continuation sweeps (sweep.continuation): the chains' order (up: each point from the next
// lower omega, down: from the next higher, one chain per seed index), the shorter transient
// of a continued point only, and a run started from another's final state: the same spheres
// in the same places relative to the floor, in checking mode (no overlap, no sphere out of the
// box), with the run it came from recorded.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "granular/runner.hpp"
#include "granular/scene_schema.hpp"
#include "granular/sweep/sweep_plan.hpp"
#include "tests/granular/plan_file.hpp"

namespace fs = std::filesystem;
using namespace lf::granular;
using namespace lf::granular::sweep;

namespace {
fs::path write_plan(const std::string& name, const std::string& body) {
  return lf::test::write_plan("lf_sweep_continuation_" + std::to_string(::getpid()), name, body);
}
}  // namespace

TEST(SweepContinuation, ChainsGoUpAndDownInOmegaOnePerSeed) {
  const Plan p = load_plan(write_plan("both.toml", R"(omega = [34.0, 30.0, 32.0]
seeds = 2
continuation = "both"
continued_transient = 5.0
)"));
  ASSERT_EQ(p.points.size(), 12u);  // 3 omega x 2 seeds x 2 directions
  EXPECT_EQ(p.chains, 4u);
  std::map<std::string, const Point*> by_name;
  for (const auto& pt : p.points) by_name[pt.name] = &pt;
  EXPECT_EQ(by_name.size(), p.points.size());
  for (const auto& pt : p.points) {
    ASSERT_TRUE(pt.direction == "up" || pt.direction == "down") << pt.name;
    EXPECT_EQ(pt.branch(), "ebc " + pt.direction);
    const double first = pt.direction == "up" ? 30.0 : 34.0;
    const lf::Scene s = p.scene_of(pt);
    if (pt.omega == first) {
      EXPECT_TRUE(pt.start_from.empty()) << pt.name;
      EXPECT_EQ(s.real("observe.transient"), lf::Scene::load(granular_schema(), LF_SOURCE_DIR
                                                             "/configs/granular/narrow_ebc.toml")
                                                 .real("observe.transient"));
      continue;
    }
    // from the neighbour below (up) or above (down), of the same seed index and chain
    ASSERT_TRUE(by_name.count(pt.start_from)) << pt.name << " from " << pt.start_from;
    const Point& prev = *by_name[pt.start_from];
    EXPECT_EQ(prev.omega, pt.direction == "up" ? pt.omega - 2.0 : pt.omega + 2.0) << pt.name;
    EXPECT_EQ(prev.seed_index, pt.seed_index);
    EXPECT_EQ(prev.direction, pt.direction);
    EXPECT_EQ(prev.chain, pt.chain);
    EXPECT_EQ(s.real("observe.transient"), 5.0) << pt.name;
  }
  EXPECT_TRUE(by_name.count("ebc_down_w30.0000_s1"));
  // a sweep without continuation: one chain per point, none continued, seeds as before
  const Plan plain = load_plan(write_plan("plain.toml", "omega = [30.0, 32.0]\nseed = 3\n"));
  EXPECT_EQ(plain.chains, 2u);
  for (const auto& pt : plain.points) {
    EXPECT_TRUE(pt.start_from.empty());
    EXPECT_EQ(pt.seed, point_seed(3, "ebc", pt.omega, 0));
  }
}

TEST(SweepContinuation, ARunStartsFromAnothersFinalStateRelativeToTheFloor) {
  const fs::path dir = fs::temp_directory_path() / ("lf_start_from_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::vector<std::string> small = {"box.lx=20.0", "particles.layers=4.0", "run.checkpoint_every=0.0",
                                          "observe.transient=0.5", "observe.block_dt=0.5", "run.check=true"};
  auto scene = [&](double omega, double duration) {
    auto sets = small;
    sets.push_back(fmt::format("drive.omega={}", omega));
    sets.push_back(fmt::format("run.duration={}", duration));
    return lf::Scene::defaults(granular_schema(), sets);
  };
  RunOptions a;
  a.out_dir = dir / "a";
  run_scene(scene(30.0, 3.0), a);
  RunOptions b;
  b.out_dir = dir / "b";
  b.start_from = dir / "a" / "RUN.h5";
  run_scene(scene(40.0, 1e-6), b);  // checking mode: an overlap or a sphere outside the box would throw
  lf::H5Reader ra(dir / "a" / "RUN.h5"), rb(dir / "b" / "RUN.h5");
  EXPECT_EQ(rb.attr_string("/", "started_from"), fs::absolute(dir / "a" / "RUN.h5").lexically_normal().string());
  EXPECT_EQ(rb.attr_real("/", "started_from_t"), ra.attr_real("/final", "t"));
  const double fa = ra.attr_real("/final", "floor_z"), fb = rb.attr_real("/final", "floor_z");
  const auto xa = ra.real("/final/x"), xb = rb.real("/final/x");
  const auto za = ra.real("/final/z"), zb = rb.real("/final/z");
  ASSERT_EQ(xa.size(), xb.size());
  // 1e-6 time units later: every sphere within |v| 1e-6 of where it was, heights above the floor kept
  double worst_x = 0, worst_z = 0;
  for (std::size_t k = 0; k < xa.size(); ++k) {
    worst_x = std::max(worst_x, std::abs(xb[k] - xa[k]));
    worst_z = std::max(worst_z, std::abs((zb[k] - fb) - (za[k] - fa)));
  }
  EXPECT_LT(worst_x, 1e-4);
  EXPECT_LT(worst_z, 1e-4);
  // and half a time unit on, in checking mode (every event checked: no overlap beyond 1e-9 d,
  // no tunnelling, the energy balance closed), the continued bed runs as a fresh one does
  RunOptions b2;
  b2.out_dir = dir / "b2";
  b2.start_from = dir / "a" / "RUN.h5";
  const auto res = run_scene(scene(40.0, 0.5), b2);
  EXPECT_GT(res.summary["events"]["total"].get<double>(), 1000.0);
  // another box: refused, naming the file
  RunOptions c;
  c.out_dir = dir / "c";
  c.start_from = dir / "a" / "RUN.h5";
  auto other = small;
  other[1] = "particles.layers=5.0";
  try {
    run_scene(lf::Scene::defaults(granular_schema(), other), c);
    FAIL() << "a run of another sphere count started from a";
  } catch (const lf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "a" / "RUN.h5").string()), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
