// The observers on the real engine (a small vibrated box, 400 spheres): every sphere is in
// exactly one column at every sample (sum of n(x, t) = N), the field counts plus the
// overflow account for N spheres per sample, and a run checkpointed and resumed half way
// gives the same observables as the uninterrupted run (bit for bit).
#include <gtest/gtest.h>

#include <filesystem>

#include "common/h5.hpp"
#include "common/scene.hpp"
#include "granular/runner.hpp"
#include "granular/scene_schema.hpp"

using namespace lf::granular;
namespace fs = std::filesystem;

namespace {
lf::Scene small_scene() {
  return lf::Scene::defaults(granular_schema(),
                             {"box.lx=20.0", "particles.layers=4.0", "drive.omega=40.0", "run.duration=6.0",
                              "run.checkpoint_every=0.0", "observe.transient=1.0", "observe.block_dt=1.0",
                              "observe.column_dt=0.05", "observe.sample_dt=0.05"});
}
}  // namespace

TEST(EngineObservers, ColumnsAndFieldsCountEverySphere) {
  const fs::path dir = fs::temp_directory_path() / "lf_obs_engine_a";
  fs::remove_all(dir);
  RunOptions ro;
  ro.out_dir = dir;
  run_scene(small_scene(), ro);
  lf::H5Reader in(dir / "RUN.h5");
  const auto n = in.real("/columns/n");
  const auto shape = in.shape("/columns/n");
  ASSERT_GT(shape[0], 50u);
  for (std::size_t t = 0; t < shape[0]; ++t) {
    double sum = 0;
    for (std::size_t j = 0; j < shape[1]; ++j) sum += n[t * shape[1] + j];
    ASSERT_EQ(sum, 400.0) << "sample " << t;
  }
  double cnt = 0;
  for (double c : in.real("/fields/count")) cnt += c;
  const double samples = in.attr_real("/fields", "samples");
  EXPECT_EQ(cnt + in.attr_real("/fields", "overflow"), 400.0 * samples);
  EXPECT_EQ(in.real("/com/t").size(), 121u);  // t = 0, 0.05, ..., 6
}

TEST(EngineObservers, ResumedRunGivesTheSameObservables) {
  const fs::path a = fs::temp_directory_path() / "lf_obs_engine_full";
  const fs::path b = fs::temp_directory_path() / "lf_obs_engine_half";
  fs::remove_all(a);
  fs::remove_all(b);
  RunOptions ro;
  ro.out_dir = a;
  run_scene(small_scene(), ro);
  ro.out_dir = b;
  ro.duration = 3.0;
  run_scene(small_scene(), ro);
  ro.duration = 6.0;
  resume_run(b / "RUN.h5", ro);
  lf::H5Reader ra(a / "RUN.h5"), rb(b / "RUN.h5");
  for (const char* d : {"/columns/n", "/columns/vz", "/fields/vz", "/fields/T", "/fields/window_vz",
                        "/fields/block_vz", "/com/z_cm", "/com/kinetic"})
    EXPECT_EQ(ra.real(d), rb.real(d)) << d;
}
