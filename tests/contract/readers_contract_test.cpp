// One contract per producer: what its writer writes, its reader reads back (the report and
// the pipeline read only through these readers). Each run here is the producer's own (a
// small Langevin ensemble, a short Swift-Hohenberg run, a tiny particle run and its
// analysis), and each value read is checked against what the run was given or an analytic
// consequence of it; a file of one producer handed to another's reader is refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <unistd.h>

#include "common/error.hpp"
#include "common/scene.hpp"
#include "continuum/langevin/run.hpp"
#include "continuum/langevin/run_file.hpp"
#include "continuum/langevin/scene_schema.hpp"
#include "continuum/sh/run.hpp"
#include "continuum/sh/run_file.hpp"
#include "continuum/sh/scene_schema.hpp"
#include "granular/analysis/analysis_file.hpp"
#include "granular/analysis/run_analysis.hpp"
#include "granular/runner.hpp"
#include "granular/scene_schema.hpp"

using namespace lf;
namespace fs = std::filesystem;

namespace {
// one directory per process (ctest runs each test in its own, in parallel), removed at exit
fs::path dir() {
  static const struct Dir {
    fs::path path = fs::temp_directory_path() / ("lf_readers_contract_" + std::to_string(::getpid()));
    Dir() { fs::create_directories(path); }
    ~Dir() { fs::remove_all(path); }
  } d;
  return d.path;
}

// the density of a histogram integrated over its bins
double integral(const std::vector<double>& edges, const std::vector<double>& density) {
  double s = 0;
  for (std::size_t i = 0; i < density.size(); ++i) s += density[i] * (edges[i + 1] - edges[i]);
  return s;
}

fs::path langevin_file() {
  const fs::path f = dir() / "amplitude.h5";
  if (!fs::exists(f))
    langevin::run_scene(Scene::defaults(langevin::scene_schema(),
                                        {"model.name=\"quintic\"", "model.eps=0.05", "model.D=8e-4", "run.dt=0.25",
                                         "run.time=40.0", "run.sample_dt=0.25", "run.realisations=300",
                                         "output.bins=32"}),
                        f, true);
  return f;
}

fs::path sh_file() {
  const fs::path f = dir() / "sh.h5";
  if (!fs::exists(f))
    sh::run_scene(Scene::defaults(sh::scene_schema(),
                                  {"model.eps=0.1", "model.eta_prime=1e-3", "grid.L=25.132741228718345", "grid.N=32",
                                   "run.dt=0.1", "run.time=60.0", "run.burn_in=10.0", "fft.planner=\"estimate\"",
                                   "output.stride=0", "output.hist_bins=20"}),
                  f, 3, true);
  return f;
}

fs::path analysis_file() {
  const fs::path run_dir = dir() / "granular";
  const fs::path out = granular::analysis::analysis_path_for(run_dir / "RUN.h5");
  if (!fs::exists(out)) {
    granular::RunOptions ro;
    ro.out_dir = run_dir;
    ro.quiet = true;
    granular::run_scene(Scene::defaults(granular::granular_schema(),
                                        {"box.lx=20.0", "particles.layers=4.0", "drive.omega=37.5",
                                         "drive.amplitude=0.2", "box.x_boundary=\"pbc\"", "run.duration=8.0",
                                         "run.checkpoint_every=0.0", "observe.transient=1.0",
                                         "observe.block_dt=1.0", "observe.column_dt=0.05"}),
                        ro);
    const auto a = granular::analysis::analyze_run(run_dir / "RUN.h5", {});
    granular::analysis::write_analysis(a, out);
  }
  return out;
}
}  // namespace

TEST(ReadersContract, LangevinRunFileCarriesItsScene) {
  const auto f = langevin::read_run_file(langevin_file());
  EXPECT_EQ(f.model, "quintic");
  EXPECT_EQ(f.eps, 0.05);
  EXPECT_EQ(f.D, 8e-4);
  ASSERT_EQ(f.edges.size(), 33u);
  ASSERT_EQ(f.density.size(), 32u);
  // the exact P_s averaged over each bin integrates to the exact mass inside the edges (<= 1),
  // and the sampled density to the fraction of samples inside them
  const double exact = integral(f.edges, f.exact_density), sampled = integral(f.edges, f.density);
  EXPECT_GT(exact, 0.95);
  EXPECT_LE(exact, 1.0 + 1e-9);
  EXPECT_GT(sampled, 0.9);
  EXPECT_LE(sampled, 1.0 + 1e-9);
  // the ensemble's work: 300 realisations x 160 steps of 0.25
  EXPECT_NEAR(f.realisation_steps, 300.0 * 160.0, 1e-6 * 300.0 * 160.0);
  EXPECT_GT(f.wall_seconds, 0.0);
}

TEST(ReadersContract, SwiftHohenbergRunFileCarriesItsScene) {
  const auto f = sh::read_run_file(sh_file());
  EXPECT_EQ(f.eps, 0.1);
  EXPECT_EQ(f.burn_in, 10.0);
  // the amplitude equation's noise: eta = 3 eta' / (2 L)
  EXPECT_NEAR(f.eta, 3e-3 / (2 * 8 * std::numbers::pi), 1e-15);
  EXPECT_EQ(f.steps, 600u);
  ASSERT_EQ(f.edges.size(), 21u);
  EXPECT_NEAR(integral(f.edges, f.density), 1.0, 1e-9);  // histogram_from_zero holds every sample
  ASSERT_FALSE(f.a_re.empty());
  EXPECT_EQ(f.a_re.size(), f.t_a.size());
  EXPECT_TRUE(std::is_sorted(f.t_a.begin(), f.t_a.end()));
}

TEST(ReadersContract, AnalysisFileCarriesItsRunsDriveAndStructureFactor) {
  const auto f = granular::analysis::read_analysis_file(analysis_file());
  EXPECT_EQ(f.omega, 37.5);
  EXPECT_EQ(f.amplitude, 0.2);
  EXPECT_EQ(f.boundary, "pbc");
  // S(k) at the harmonics m / l_x of l_x = 20
  ASSERT_FALSE(f.k.empty());
  for (std::size_t m = 0; m < f.k.size(); ++m) EXPECT_NEAR(f.k[m] * 20.0, std::round(f.k[m] * 20.0), 1e-9) << m;
  ASSERT_EQ(f.k_fine.size(), f.S_fine.size());
  ASSERT_FALSE(f.k_fine.empty());
  // S_m is the maximum of S on the fine grid, refined by the parabola through it and its two
  // neighbours (structure_factor.cpp): at least the grid's maximum, and within 1% of it
  ASSERT_TRUE(std::isfinite(f.S_m));
  const double best = *std::max_element(f.S_fine.begin(), f.S_fine.end());
  EXPECT_GE(f.S_m, best);
  EXPECT_LE(f.S_m, 1.01 * best);
  EXPECT_GE(f.k_c, f.k_fine.front());
  EXPECT_LE(f.k_c, f.k_fine.back());
}

TEST(ReadersContract, EachReaderRefusesAnotherProducersFileByName) {
  auto refused = [](auto read, const fs::path& file, const std::string& what) {
    try {
      read(file);
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(file.string()), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
      return;
    }
    ADD_FAILURE() << file << " was read as " << what;
  };
  refused([](const fs::path& p) { return langevin::read_run_file(p); }, sh_file(), "`continuum amplitude` output");
  refused([](const fs::path& p) { return sh::read_run_file(p); }, langevin_file(), "`continuum sh` output");
  refused([](const fs::path& p) { return granular::analysis::read_analysis_file(p); }, langevin_file(),
          "not a granular analysis file");
  refused([](const fs::path& p) { return langevin::read_run_file(p); }, analysis_file(), "`continuum amplitude` output");
}
