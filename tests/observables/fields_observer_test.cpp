// FieldsObserver on synthetic samples: a known velocity field gives known binned means,
// temperature and convection intensity C (eq. eq:convection_intensity); a checkpoint in
// the middle gives the same result as an uninterrupted run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "common/h5.hpp"
#include "granular/analysis/convection_intensity.hpp"
#include "granular/observers/fields_observer.hpp"
#include "synthetic.hpp"

using namespace lf::granular;

namespace {

constexpr double kU = 0.7, kS = 0.3;  // roll velocity amplitude, thermal spread
double roll(double x) { return kU * std::cos(2 * std::numbers::pi * x / 50.0); }

// Two particles per (x, z) bin centre for z < 10, velocities mean (0, 0, roll(x)) +- (s, s, s).
test::OwnedSample make_sample(double t, double floor_z) {
  test::OwnedSample s;
  s.box.lx = 50;
  s.box.ly = 5;
  s.drive.omega = 2 * std::numbers::pi;  // period 1
  s.t = t;
  s.floor_z = floor_z;
  for (int iz = 0; iz < 10; ++iz)
    for (int ix = 0; ix < 50; ++ix) {
      const double x = ix + 0.5, z = iz + 0.5 + floor_z;
      s.add(x, 2.5, z, kS, kS, roll(x) + kS);
      s.add(x, 1.0, z, -kS, -kS, roll(x) - kS);
    }
  return s;
}

FieldsObserver::Config config() {
  FieldsObserver::Config c;
  c.sample_dt = 0.1;
  c.bin = 1.0;
  c.zmax = 20;
  c.window_periods = 1;
  c.window_bin = 2.0;
  c.block_dt = 1.0;
  c.transient = 0.0;
  return c;
}

}  // namespace

TEST(FieldsObserver, KnownFieldGivesKnownMeansTemperatureAndC) {
  FieldsObserver f(config());
  auto s0 = make_sample(0, 0);
  f.on_start(s0.info(), s0.view());
  for (int k = 1; k <= 30; ++k) {
    auto s = make_sample(0.1 * k, 0.05 * std::sin(k));  // the floor moves: bins follow it
    f.on_sample(s.view());
  }
  const auto& g = f.grid();
  ASSERT_EQ(g.nx, 50u);
  ASSERT_EQ(g.nz, 20u);
  const auto vz = f.mean_vz();
  const auto T = f.temperature();
  const auto n = f.density();
  for (std::size_t iz = 0; iz < 10; ++iz)
    for (std::size_t ix = 0; ix < 50; ++ix) {
      const std::size_t i = iz * 50 + ix;
      EXPECT_NEAR(vz[i], roll(ix + 0.5), 1e-12);
      EXPECT_NEAR(T[i], kS * kS, 1e-12);      // 3T = <v^2> - <v>^2 = 3 s^2
      EXPECT_NEAR(n[i], 2.0 / 5.0, 1e-12);    // 2 particles in a 1 x 1 x 5 bin
    }
  for (std::size_t i = 10 * 50; i < 20 * 50; ++i) EXPECT_EQ(f.counts()[i], 0.0);
  // C: brute force 1/2 (max_x - min_x) of the profile, the same at every filled height
  double hi = -1e9, lo = 1e9;
  for (int ix = 0; ix < 50; ++ix) {
    hi = std::max(hi, roll(ix + 0.5));
    lo = std::min(lo, roll(ix + 0.5));
  }
  const auto c = analysis::convection_intensity(vz, f.counts(), g.nz, g.nx, f.samples(), 0.1);
  EXPECT_NEAR(c.C, 0.5 * (hi - lo), 1e-12);
}

TEST(ConvectionIntensity, IgnoresSparselyFilledBins) {
  // 2 rows x 4 bins; row 1 holds huge velocities in bins sampled too rarely.
  const std::vector<double> vz{0.1, -0.1, 0.2, 0.0, 50.0, -50.0, 0.0, 0.0};
  const std::vector<double> cnt{100, 100, 100, 100, 5, 5, 100, 100};
  const auto c = analysis::convection_intensity(vz, cnt, 2, 4, 100.0, 0.1);  // need 10
  EXPECT_NEAR(c.C, 0.15, 1e-15);
  EXPECT_EQ(c.row, 0);
  const auto all = analysis::convection_intensity(vz, cnt, 2, 4, 100.0, 0.0);
  EXPECT_NEAR(all.C, 50.0, 1e-12);
}

TEST(FieldsObserver, WindowsHoldShortTimeAverages) {
  FieldsObserver f(config());
  auto s0 = make_sample(0, 0);
  f.on_start(s0.info(), s0.view());
  // window = 1 time unit; samples at 0.1 k: window w holds k = 10w .. 10w + 9
  for (int k = 0; k < 35; ++k) {
    auto s = make_sample(0.1 * k + 1e-9, 0);
    for (double& v : s.vz) v += std::floor(0.1 * k + 1e-9);  // shift v_z by the window index
    f.on_sample(s.view());
  }
  EXPECT_EQ(f.windows(), 3u);  // the fourth is still open
  lf::H5Writer w(std::filesystem::temp_directory_path() / "lf_obs_windows.h5");
  f.write(w, "/fields");
  w.commit();
  lf::H5Reader r(std::filesystem::temp_directory_path() / "lf_obs_windows.h5");
  const auto shape = r.shape("/fields/window_vz");
  ASSERT_EQ(shape.size(), 3u);
  EXPECT_EQ(shape[0], 3u);
  EXPECT_EQ(shape[1], 10u);  // 20 / 2
  EXPECT_EQ(shape[2], 25u);  // 50 / 2
  const auto wvz = r.real("/fields/window_vz");
  const auto wn = r.real("/fields/window_n");
  // window 2, bin (z 0..2, x 0..2): mean of roll at x = 0.5, 1.5 plus 2
  EXPECT_NEAR(wvz[2 * 250 + 0], 0.5 * (roll(0.5) + roll(1.5)) + 2.0, 1e-12);
  EXPECT_NEAR(wn[0], 8.0, 1e-12);  // 2 x 2 bins of 2 particles
  EXPECT_EQ(r.real("/fields/window_samples")[1], 10.0);
}

TEST(FieldsObserver, CheckpointInTheMiddleChangesNothing) {
  const auto path = std::filesystem::temp_directory_path() / "lf_obs_ckpt.h5";
  auto sample_k = [](int k) {
    auto s = make_sample(0.1 * k, 0.0);
    for (std::size_t i = 0; i < s.vz.size(); ++i) s.vz[i] += 0.01 * std::sin(0.37 * k + i);
    return s;
  };
  FieldsObserver a(config());
  auto s0 = make_sample(0, 0);
  a.on_start(s0.info(), s0.view());
  for (int k = 1; k <= 40; ++k) a.on_sample(sample_k(k).view());

  FieldsObserver b(config());
  b.on_start(s0.info(), s0.view());
  for (int k = 1; k <= 17; ++k) b.on_sample(sample_k(k).view());
  {
    lf::H5Writer w(path);
    b.save(w, "/ck");
    w.commit();
  }
  FieldsObserver c(config());
  {
    lf::H5Reader r(path);
    c.restore(r, "/ck");
  }
  c.on_start(s0.info(), s0.view());  // must not reset what was restored
  for (int k = 18; k <= 40; ++k) c.on_sample(sample_k(k).view());
  EXPECT_EQ(a.samples(), c.samples());
  EXPECT_EQ(a.windows(), c.windows());
  EXPECT_EQ(a.mean_vz(), c.mean_vz());
  EXPECT_EQ(a.temperature(), c.temperature());
}
