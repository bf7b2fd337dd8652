// Low-frequency oscillation: a z_cm(t) with a known frequency gives it back.
// Block averaging: the error of the mean of an AR(1) series is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/rng.hpp"
#include "common/block_average.hpp"
#include "granular/analysis/low_frequency_oscillation.hpp"

using namespace lf;
using namespace lf::granular::analysis;

TEST(LowFrequencyOscillation, RecoversTheFrequency) {
  const double dt = 0.02, f0 = 0.37;
  lf::Rng rng(5, 0);
  std::vector<double> z;
  for (int i = 0; i < 25000; ++i) {
    const double t = i * dt;
    // the LFO, noise, and the drive at omega = 33 (which must not be picked)
    z.push_back(6.0 + 0.3 * std::sin(2 * std::numbers::pi * f0 * t + 0.4) + 0.2 * rng.normal() +
                0.5 * std::sin(33.0 * t));
  }
  const auto s = lfo_spectrum(z, dt, 33.0 / (4 * std::numbers::pi));
  const double df = 1.0 / (z.size() * dt);
  EXPECT_NEAR(s.f_peak, f0, 0.25 * df);
}

TEST(BlockAverage, AR1ErrorOfTheMean) {
  const double rho = 0.9;
  const std::size_t n = 1 << 18;
  lf::Rng rng(1, 2);
  std::vector<double> x(n);
  double s = 0;
  for (auto& v : x) {
    s = rho * s + std::sqrt(1 - rho * rho) * rng.normal();
    v = 2.0 + s;
  }
  const auto r = block_mean(x);
  const double exact = std::sqrt((1 + rho) / (1 - rho) / n);  // unit variance, large n
  EXPECT_NEAR(r.mean, 2.0, 5 * exact);
  EXPECT_NEAR(r.error, exact, 0.2 * exact);
  // independent samples: plain standard error
  std::vector<double> y(4096);
  for (auto& v : y) v = rng.normal();
  EXPECT_NEAR(block_mean(y).error, 1.0 / 64.0, 0.25 / 64.0);
}

TEST(BlockAverage, OverBlocks) {
  const std::vector<double> v{1, 2, 3, 4, NAN};
  const auto r = over_blocks(v);
  EXPECT_DOUBLE_EQ(r.mean, 2.5);
  EXPECT_NEAR(r.error, std::sqrt(5.0 / 3.0 / 4.0), 1e-15);
  EXPECT_EQ(r.blocks, 4u);
}
