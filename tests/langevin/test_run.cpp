// langevin::run_scene (continuum/langevin/run.hpp): the run that `continuum amplitude` and a
// pipeline share. Its file holds what the ensemble counted (the histogram's normalisation is
// checked by its own arithmetic here), and the subcommand writes the same bytes for the same
// scene and seed, so the subcommand is only a layer over it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <string>

#include <nlohmann/json.hpp>

#include "common/h5.hpp"
#include "common/scene.hpp"
#include "continuum/langevin/run.hpp"
#include "continuum/langevin/scene_schema.hpp"

namespace fs = std::filesystem;

namespace {
const std::vector<std::string> kSets = {"model.name=\"quintic\"", "model.eps=0.02", "model.D=1e-3",
                                        "run.scheme=\"split\"",   "run.dt=0.5",     "run.time=300",
                                        "run.realisations=200",   "run.seed=7",     "output.bins=32"};

TEST(LangevinRun, FileHoldsWhatTheEnsembleCounted) {
  const fs::path out = fs::temp_directory_path() / "lf_test_langevin_run.h5";
  fs::remove(out);
  const lf::Scene sc = lf::Scene::defaults(lf::langevin::scene_schema(), kSets);
  const auto [r, summary] = lf::langevin::run_scene(sc, out, true);
  ASSERT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  lf::H5Reader in(out);
  EXPECT_EQ(nlohmann::json::parse(in.string("/summary")), summary);
  EXPECT_EQ(in.attr_string("/", "model"), "quintic");
  const auto counts = in.integer("/hist_counts");
  ASSERT_EQ(counts.size(), 32u);
  EXPECT_EQ(counts, std::vector<std::int64_t>(r.counts.begin(), r.counts.end()));
  const std::int64_t inside = std::accumulate(counts.begin(), counts.end(), std::int64_t{0});
  EXPECT_EQ(inside + r.below + r.above, r.samples);
  EXPECT_EQ(summary["samples"].get<std::int64_t>(), r.samples);
  // the density integrates to the fraction of samples inside the edges
  const auto edges = in.real("/hist_edges"), density = in.real("/hist_density");
  double integral = 0;
  for (std::size_t i = 0; i < density.size(); ++i) integral += density[i] * (edges[i + 1] - edges[i]);
  EXPECT_NEAR(integral, static_cast<double>(inside) / static_cast<double>(r.samples), 1e-12);
  fs::remove(out);
}

TEST(LangevinRun, SubcommandWritesWhatTheLibraryWrites) {
  const fs::path lib = fs::temp_directory_path() / "lf_test_langevin_lib.h5";
  const fs::path cli = fs::temp_directory_path() / "lf_test_langevin_cli.h5";
  fs::remove(lib);
  fs::remove(cli);
  (void)lf::langevin::run_scene(lf::Scene::defaults(lf::langevin::scene_schema(), kSets), lib, true);
  std::string cmd = std::string(LF_BINARY_DIR) + "/bin/leidenfrost continuum amplitude --quiet --out " + cli.string();
  for (const auto& s : kSets) cmd += " --set '" + s + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  lf::H5Reader a(lib), b(cli);
  for (const char* d : {"/hist_edges", "/hist_density", "/exact_density", "/phase_density", "/mean_abs_t",
                        "/mean_abs2_t"})
    EXPECT_EQ(a.real(d), b.real(d)) << d;
  EXPECT_EQ(a.integer("/hist_counts"), b.integer("/hist_counts"));
  auto ja = nlohmann::json::parse(a.string("/summary")), jb = nlohmann::json::parse(b.string("/summary"));
  for (const char* k : {"out", "wall_seconds", "steps_per_second"}) {
    ja.erase(k);
    jb.erase(k);
  }
  EXPECT_EQ(ja, jb);
  fs::remove(lib);
  fs::remove(cli);
}
}  // namespace
