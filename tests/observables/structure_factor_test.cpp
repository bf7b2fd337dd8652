// S(k) of Sec. sec:StaticStructure against exact results: a density wave of amplitude a
// at k0 whose phase runs evenly through [0, 2 pi) has <n^> = 0 and |n^(k0)| = a N_x / 2,
// so S(k0) = (a N_x / 2)^2 / N and S = 0 elsewhere; uncorrelated particles give S = 1.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/rng.hpp"
#include "granular/analysis/structure_factor.hpp"

using namespace lf::granular::analysis;

TEST(StructureFactor, TravellingDensityWaveGivesExactPeak) {
  const std::size_t nx = 500, nt = 64;
  const double dx = 0.1, lx = nx * dx, n0 = 6.0, a = 1.5;
  const int m0 = 1;  // k0 = 1 / 50: lambda = 50 (two rolls in the narrow box)
  std::vector<double> n(nt * nx);
  for (std::size_t t = 0; t < nt; ++t) {
    const double phi = 2 * std::numbers::pi * t / nt;
    for (std::size_t j = 0; j < nx; ++j) {
      const double x = (j + 0.5) * dx;
      n[t * nx + j] = n0 + a * std::cos(2 * std::numbers::pi * m0 * x / lx + phi);
    }
  }
  const double N = n0 * nx;
  StructureFactor sf(nx, dx);
  const auto r = sf.compute(n, 0, nt, N);
  ASSERT_EQ(r.k.size(), nx / 2);
  EXPECT_NEAR(r.k_c, 1.0 / 50.0, 1e-15);
  EXPECT_NEAR(r.S_m, std::pow(a * nx / 2.0, 2) / N, 1e-9 * r.S_m);
  for (std::size_t m = 1; m < r.k.size(); ++m) EXPECT_NEAR(r.S[m], 0.0, 1e-9);
}

TEST(StructureFactor, StaticModulationIsSubtracted) {
  const std::size_t nx = 50, nt = 10;
  std::vector<double> n(nt * nx);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t j = 0; j < nx; ++j) n[t * nx + j] = 10 + 3 * std::cos(2 * std::numbers::pi * 2 * (j + 0.5) / nx);
  StructureFactor sf(nx, 1.0);
  const auto r = sf.compute(n, 0, nt, 500);
  for (double s : r.S) EXPECT_NEAR(s, 0.0, 1e-9);
}

TEST(StructureFactor, UncorrelatedParticlesGiveOne) {
  const std::size_t nx = 64, nt = 4000, N = 600;
  lf::Rng rng(7, 0);
  std::vector<double> n(nt * nx, 0.0);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t p = 0; p < N; ++p) n[t * nx + static_cast<std::size_t>(rng.uniform() * nx)] += 1;
  StructureFactor sf(nx, 1.0);
  const auto r = sf.compute(n, 0, nt, N);
  // multinomial: S(k) = 1 exactly in expectation; the statistical error is ~ 1 / sqrt(nt)
  double mean = 0;
  for (double s : r.S) {
    EXPECT_NEAR(s, 1.0, 0.1);
    mean += s / r.S.size();
  }
  EXPECT_NEAR(mean, 1.0, 0.02);
}
