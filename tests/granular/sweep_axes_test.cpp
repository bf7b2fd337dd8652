// sweep.axes: any scalar scene key as a sweep axis. The points are the product of the axes'
// values with the boundaries, frequencies and seeds (counted here by brute force), each
// point's scene carries its values, a sweep without axes keeps the seeds that earlier builds
// gave its points (the committed summary of docs/validation/narrow_ebc_rp095 was written
// before axes existed), and the summary finds omega_c per branch with the branch's own A.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <tuple>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "granular/scene_schema.hpp"
#include "granular/sweep/summary.hpp"
#include "granular/sweep/sweep_plan.hpp"
#include "tests/granular/plan_file.hpp"

namespace fs = std::filesystem;
using namespace lf::granular::sweep;

namespace {
fs::path write_plan(const std::string& name, const std::string& body) {
  return lf::test::write_plan("lf_sweep_axes_test", name, body);
}

std::string refusal(const std::string& axes, const std::string& extra = "") {
  try {
    load_plan(write_plan("bad.toml", "omega = [30.0]\naxes = [" + axes + "]\n" + extra));
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SweepAxes, PointsAreTheProductAndEachSceneCarriesItsValues) {
  const Plan p = load_plan(write_plan("product.toml", R"(omega = [30.0, 40.0]
boundaries = ["ebc", "pbc"]
seeds = 2
axes = ["drive.amplitude = [0.1, 0.2, 0.15]", "particles.restitution = [0.9, 0.95]"]
)"));
  // brute force: every (A, r, boundary, omega, seed index) once
  std::set<std::tuple<double, double, std::string, double, int>> want;
  for (double A : {0.1, 0.2, 0.15})
    for (double r : {0.9, 0.95})
      for (const char* b : {"ebc", "pbc"})
        for (double w : {30.0, 40.0})
          for (int k : {0, 1}) want.insert({A, r, b, w, k});
  ASSERT_EQ(p.points.size(), want.size());
  std::set<std::tuple<double, double, std::string, double, int>> got;
  std::set<std::string> names, branches;
  std::set<std::uint64_t> seeds;
  const lf::Scene base = lf::Scene::load(lf::granular::granular_schema(), LF_SOURCE_DIR "/configs/granular/narrow_ebc.toml");
  for (const auto& pt : p.points) {
    const lf::Scene s = p.scene_of(pt);
    got.insert({s.real("drive.amplitude"), s.real("particles.restitution"), s.str("box.x_boundary"),
                s.real("drive.omega"), pt.seed_index});
    EXPECT_EQ(s.integer("run.seed"), static_cast<std::int64_t>(pt.seed));
    // keys that are not axes keep the base scene's values
    EXPECT_EQ(s.real("box.lx"), base.real("box.lx"));
    EXPECT_EQ(s.real("particles.layers"), base.real("particles.layers"));
    ASSERT_EQ(pt.axes.size(), 2u);
    EXPECT_EQ(pt.axes[0].value.get<double>(), s.real("drive.amplitude"));
    EXPECT_EQ(pt.axes[1].value.get<double>(), s.real("particles.restitution"));
    names.insert(pt.name);
    branches.insert(pt.branch());
    seeds.insert(pt.seed);
  }
  EXPECT_EQ(got, want);
  EXPECT_EQ(names.size(), p.points.size());
  EXPECT_EQ(seeds.size(), p.points.size());
  EXPECT_EQ(branches.size(), 3u * 2u * 2u);
  EXPECT_TRUE(branches.count("pbc drive.amplitude=0.15 particles.restitution=0.95"));
  EXPECT_TRUE(names.count("drive.amplitude-0.15_particles.restitution-0.9_ebc_w30.0000_s1"));
  EXPECT_EQ(p.axis_keys, (std::vector<std::string>{"drive.amplitude", "particles.restitution"}));
}

// The seeds of a sweep without axes are those the committed summary's points ran with
// (written by an earlier build), so finished points stay finished when a sweep is restarted.
TEST(SweepAxes, ASweepWithoutAxesKeepsItsPointsSeeds) {
  const Plan p = load_plan(LF_SOURCE_DIR "/configs/sweeps/narrow_ebc_rp095.toml");
  lf::H5Reader committed(LF_SOURCE_DIR "/docs/validation/narrow_ebc_rp095/summary.h5");
  const auto omega = committed.real("omega");
  const auto seed = committed.integer("seed");
  ASSERT_EQ(omega.size(), p.points.size());
  for (std::size_t i = 0; i < omega.size(); ++i) {
    bool found = false;
    for (const auto& pt : p.points)
      if (pt.omega == omega[i]) {
        EXPECT_EQ(static_cast<std::int64_t>(pt.seed), seed[i]) << pt.name;
        EXPECT_TRUE(pt.axes.empty());
        EXPECT_EQ(pt.branch(), "ebc");
        found = true;
      }
    EXPECT_TRUE(found) << omega[i];
  }
  // an axis makes every point its own trajectory, even where its value is the base scene's
  const Plan a = load_plan(LF_SOURCE_DIR "/configs/sweeps/narrow_ebc_rp095.toml",
                           {"sweep.axes=[\"particles.restitution = [0.95, 0.9]\"]", "sweep.set=[]"});
  ASSERT_EQ(a.points.size(), 2 * p.points.size());
  std::set<std::uint64_t> all;
  for (const auto& pt : p.points) all.insert(pt.seed);
  for (const auto& pt : a.points) EXPECT_TRUE(all.insert(pt.seed).second) << pt.name;
}

TEST(SweepAxes, BadAxesAreRefusedNamingTheEntryAndTheKey) {
  auto has = [](const std::string& m, const std::string& part) { return m.find(part) != std::string::npos; };
  std::string m = refusal(R"("drive.omega = [30.0]")");
  EXPECT_TRUE(has(m, "sweep.axes entry 'drive.omega = [30.0]'") && has(m, "sweep.omega")) << m;
  m = refusal(R"("box.x_boundary = [\"ebc\"]")");
  EXPECT_TRUE(has(m, "sweep.boundaries")) << m;
  m = refusal(R"("run.seed = [1, 2]")");
  EXPECT_TRUE(has(m, "sweep.seed")) << m;
  m = refusal(R"("run.duration = [1.0]")");
  EXPECT_TRUE(has(m, "sweep.duration")) << m;
  m = refusal(R"("drive.amplitud = [0.1]")");
  EXPECT_TRUE(has(m, "unknown key 'drive.amplitud'") && has(m, "did you mean 'drive.amplitude'")) << m;
  m = refusal(R"("drive.amplitude = 0.1")");
  EXPECT_TRUE(has(m, "non-empty list")) << m;
  m = refusal(R"("drive.amplitude = []")");
  EXPECT_TRUE(has(m, "non-empty list")) << m;
  m = refusal(R"("drive.amplitude = [0.1, 0.10]")");
  EXPECT_TRUE(has(m, "appears twice")) << m;
  m = refusal(R"("drive.amplitude = [0.1]", "drive.amplitude = [0.2]")");
  EXPECT_TRUE(has(m, "an axis twice")) << m;
  m = refusal(R"("drive.amplitude = [\"big\"]")");
  EXPECT_TRUE(has(m, "takes numbers")) << m;
  m = refusal(R"("particles.restitution = [0.9, 1.5]")");
  EXPECT_TRUE(has(m, "particles.restitution = 1.5 is out of range")) << m;
  m = refusal(R"("drive.amplitude = [0.1] junk")");
  EXPECT_TRUE(has(m, "expected KEY = [VALUE, ...]")) << m;
  m = refusal(R"("drive.amplitude = [0.1]")", "set = [\"drive.amplitude=0.2\"]\n");
  EXPECT_TRUE(has(m, "also in sweep.set")) << m;
  // the file is named in every message
  EXPECT_TRUE(has(m, (fs::temp_directory_path() / "lf_sweep_axes_test" / "bad.toml").string())) << m;
  m = refusal(R"("observe.xyz_file = [\"a,b.xyz\"]")");
  EXPECT_TRUE(has(m, "may not hold a comma")) << m;
  // a point's directory name must fit the file system's 255 bytes
  m = refusal("\"particles.restitution = [0.9]\", \"observe.xyz_file = [\\\"" + std::string(300, 'f') + "\\\"]\"");
  EXPECT_TRUE(has(m, "bytes long, more than the limit of 240")) << m;
  // the product counts toward the sweep's size limit, before any point is made
  m = refusal(R"("particles.restitution = [0.5, 0.6, 0.7, 0.8, 0.9]")", "seeds = 100000\nboundaries = [\"ebc\", \"pbc\", \"dbc\"]\n");
  EXPECT_TRUE(has(m, "1500000 points") && has(m, "5 axes combinations")) << m;
}

// Two branches of one boundary that differ in A: the crossing <C>_t = A omega of each uses
// its own A. With C(omega) = 0.25 omega - 6 in both, C = A omega at omega = 6 / (0.25 - A):
// 40 for A = 0.1 and 60 for A = 0.15 (C - A omega is linear, so the interpolation is exact).
TEST(SweepAxes, EachBranchFindsItsOwnCrossingWithItsOwnAmplitude) {
  std::vector<nlohmann::json> rows;
  for (double A : {0.1, 0.15})
    for (double w : {32.0, 44.0, 56.0, 68.0}) {
      const double c = 0.25 * w - 6.0;
      rows.push_back({{"omega", w},
                      {"boundary", "ebc"},
                      {"branch", fmt::format("ebc drive.amplitude={}", A)},
                      {"axes", {{"drive.amplitude", A}}},
                      {"amplitude", A},
                      {"seed_index", 0},
                      {"C_mean", c},
                      {"C_t_mean", c}});
    }
  const fs::path dir = fs::temp_directory_path() / "lf_sweep_axes_test" / "summary";
  fs::remove_all(dir);
  const auto s = write_summary(rows, 0.3 /* not used: every row has its A */, dir);
  const auto& t = s["transitions"];
  ASSERT_TRUE(t.contains("ebc drive.amplitude=0.1") && t.contains("ebc drive.amplitude=0.15")) << t.dump();
  EXPECT_NEAR(t["ebc drive.amplitude=0.1"]["omega_c_eps"].get<double>(), 40.0, 1e-9);
  EXPECT_NEAR(t["ebc drive.amplitude=0.15"]["omega_c_eps"].get<double>(), 60.0, 1e-9);
  EXPECT_EQ(t["ebc drive.amplitude=0.15"]["A"].get<double>(), 0.15);
  for (const auto& r : s["rows"]) {
    const double wc = r["amplitude"].get<double>() == 0.1 ? 40.0 : 60.0;
    EXPECT_NEAR(r["eps"].get<double>(), (r["omega"].get<double>() - wc) / wc, 1e-12) << r.dump();
  }
  // the axis is a column of both files, beside the registry's
  lf::H5Reader h(dir / "summary.h5");
  const auto a = h.real("/axes/drive.amplitude");
  const auto w = h.real("omega");
  const auto br = h.text("branch");
  ASSERT_EQ(a.size(), 8u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(br[i], fmt::format("ebc drive.amplitude={}", a[i])) << i;
  EXPECT_EQ(h.attr_real("/transition/ebc drive.amplitude=0.15", "A"), 0.15);
  std::ifstream csv(dir / "summary.csv");
  std::string line, header;
  while (std::getline(csv, line))
    if (!line.empty() && line[0] != '#') {
      header = line;
      break;
    }
  EXPECT_NE(header.find(",branch,"), std::string::npos) << header;
  EXPECT_EQ(header.substr(header.size() - std::string(",drive.amplitude").size()), ",drive.amplitude") << header;
  EXPECT_EQ(w.size(), 8u);
}
