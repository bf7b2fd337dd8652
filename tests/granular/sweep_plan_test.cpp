// The sweep plan's near points: longer runs and more seeds near the threshold, with the
// same per-point seeds as a plain plan (a point's trajectory must not depend on which
// list its frequency sits in), and a frequency in both lists refused.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "granular/sweep/sweep_plan.hpp"
#include "tests/granular/plan_file.hpp"

namespace fs = std::filesystem;
using namespace lf::granular::sweep;

namespace {
fs::path write_plan(const std::string& name, const std::string& body) {
  return lf::test::write_plan("lf_sweep_plan_test", name, body);
}
}  // namespace

TEST(SweepPlan, NearPointsRunLongerWithMoreSeedsAndKeepTheirSeeds) {
  const Plan p = load_plan(write_plan("near.toml", R"(omega = [30.0, 40.0]
duration = 200.0
seeds = 1
seed = 16
[sweep.near]
omega = [33.8]
duration = 500.0
seeds = 3
)"));
  ASSERT_EQ(p.points.size(), 5u);
  int near = 0;
  for (const auto& pt : p.points) {
    const double d = p.scene_of(pt).real("run.duration");
    if (pt.omega == 33.8) {
      ++near;
      EXPECT_EQ(d, 500.0) << pt.name;
    } else {
      EXPECT_EQ(d, 200.0) << pt.name;
      EXPECT_EQ(pt.seed_index, 0);
    }
    EXPECT_EQ(pt.seed, point_seed(16, "ebc", pt.omega, pt.seed_index)) << pt.name;
    EXPECT_EQ(p.scene_of(pt).integer("run.seed"), static_cast<std::int64_t>(pt.seed));
  }
  EXPECT_EQ(near, 3);

  // the same frequency as a plain point of a plain plan: the same seed, so the same run
  const Plan plain = load_plan(write_plan("plain.toml", "omega = [33.8]\nseeds = 3\nseed = 16\n"));
  ASSERT_EQ(plain.points.size(), 3u);
  for (const auto& q : plain.points)
    for (const auto& pt : p.points) {
      if (pt.name == q.name) {
        EXPECT_EQ(pt.seed, q.seed) << q.name;
      }
    }
}

TEST(SweepPlan, NearSeedsAndDurationDefaultToTheSweeps) {
  const Plan p = load_plan(write_plan("defaults.toml", "omega = []\nduration = 300.0\nseeds = 2\n[sweep.near]\nomega = [34.0]\n"));
  ASSERT_EQ(p.points.size(), 2u);
  for (const auto& pt : p.points) EXPECT_EQ(p.scene_of(pt).real("run.duration"), 300.0);
}

TEST(SweepPlan, AFrequencyInBothListsIsRefusedByName) {
  const fs::path f = write_plan("both.toml", "omega = [30.0, 34.0]\n[sweep.near]\nomega = [34.0]\n");
  try {
    load_plan(f);
    FAIL() << "a frequency in both lists was accepted";
  } catch (const lf::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("ebc_w34.0000_s0"), std::string::npos) << m;
    EXPECT_NE(m.find("sweep.near.omega"), std::string::npos) << m;
    EXPECT_NE(m.find(f.string()), std::string::npos) << m;
  }
}

// A sweep's size is checked before its points are made: 100 000 seeds at 20 frequencies (2e6
// points) is refused with the count and the limit. Below the limit, the duplicate check finds a
// repeated frequency among many points (the plans fuzz target's 69 480 points took over a minute
// in the pairwise check this replaced; the input is tests/fuzz/regressions/plans/).
TEST(SweepPlan, TooManyPointsAreRefusedBeforeAnyIsMade) {
  std::string omegas;
  for (int i = 0; i < 20; ++i) omegas += (i ? ", " : "") + std::to_string(30 + i) + ".0";
  const fs::path big = write_plan("big.toml", "omega = [" + omegas + "]\nseeds = 100000\n");
  try {
    load_plan(big);
    FAIL() << "2e6 points were accepted";
  } catch (const lf::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("2000000 points"), std::string::npos) << m;
    EXPECT_NE(m.find("limit of 1000000"), std::string::npos) << m;
  }
  const Plan many = load_plan(write_plan("many.toml", "omega = [" + omegas + "]\nseeds = 5000\n"));
  EXPECT_EQ(many.points.size(), 100000u);
  const fs::path repeated = write_plan("repeated.toml", "omega = [" + omegas + ", 30.0]\nseeds = 5000\n");
  EXPECT_THROW(load_plan(repeated), lf::InputError);
}
