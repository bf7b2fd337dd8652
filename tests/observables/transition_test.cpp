// omega_c and the transition width (Sec. sec:ConvectionIntensity) on synthetic <C>(omega):
// three exact lines meeting at known frequencies, and a known crossing of A omega.
#include <gtest/gtest.h>

#include <cmath>

#include "granular/sweep/sweep_plan.hpp"
#include "granular/sweep/transition.hpp"

using namespace lf::granular::sweep;

TEST(Transition, ThreeLinesAndTheCrossing) {
  // lower branch C = 0.05 w + 1.0 (below A w = 0.1 w), steep C = 2 (w - 33) + 2.65 from
  // the kink at w1 = 33, saturated branch with slope 0.1 beyond w2 = 33.5
  auto C = [](double w) {
    const double low = 0.05 * w + 1.0;           // 2.65 at 33
    const double mid = 2.65 + 2.0 * (w - 33.0);  // 3.65 at 33.5
    const double high = 3.65 + 0.1 * (w - 33.5);
    return w <= 33.0 ? low : (w <= 33.5 ? mid : high);
  };
  std::vector<double> w, c;
  for (double x : {30.0, 31.0, 32.0, 32.5, 33.1, 33.25, 33.4, 34.0, 35.0, 36.0, 38.0}) {
    w.push_back(x);
    c.push_back(C(x));
  }
  const auto t = estimate_transition(w, c, 0.1);
  EXPECT_NEAR(t.omega_1, 33.0, 1e-9);
  EXPECT_NEAR(t.omega_2, 33.5, 1e-9);
  EXPECT_NEAR(t.delta_omega, 0.5, 1e-9);
  EXPECT_NEAR(t.omega_c_lines, 33.25, 1e-9);
  // crossing of A w = 0.1 w: on the steep line 2.65 + 2 (w - 33) = 0.1 w -> w = 33.3158;
  // linear interpolation between the points 33.25 and 33.4 (both on that line) is exact
  EXPECT_NEAR(t.omega_c, (2.0 * 33.0 - 2.65) / 1.9, 1e-9);
}

TEST(Transition, NoCrossingGivesNaN) {
  const std::vector<double> w{30, 31, 32}, c{1, 1.1, 1.2};
  const auto t = estimate_transition(w, c, 0.1);
  EXPECT_TRUE(std::isnan(t.omega_c));
  EXPECT_TRUE(std::isnan(t.delta_omega));
}

TEST(SweepPlan, SeedsDependOnThePointOnly) {
  const auto a = point_seed(1, "ebc", 33.0, 0);
  EXPECT_EQ(a, point_seed(1, "ebc", 33.0, 0));
  EXPECT_NE(a, point_seed(1, "ebc", 33.1, 0));
  EXPECT_NE(a, point_seed(1, "pbc", 33.0, 0));
  EXPECT_NE(a, point_seed(1, "ebc", 33.0, 1));
  EXPECT_NE(a, point_seed(2, "ebc", 33.0, 0));
  EXPECT_LT(a, 1ull << 63);
}

TEST(Transition, NoKinkGivesNoWidth) {
  // a gently rising straight line with noise-free points: no steep middle branch
  std::vector<double> w, c;
  for (int i = 0; i < 10; ++i) {
    w.push_back(30 + i);
    c.push_back(0.01 * (30 + i) + 0.001 * ((i * 7) % 3));
  }
  const auto t = estimate_transition(w, c, 0.1);
  EXPECT_TRUE(std::isnan(t.omega_1) || (t.omega_1 < t.omega_2 && t.omega_1 >= 30 && t.omega_2 <= 39));
  EXPECT_TRUE(std::isnan(t.omega_c));
}
