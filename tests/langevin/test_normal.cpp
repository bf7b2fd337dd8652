// The ziggurat normals against the exact Gaussian: layer geometry, moments, and a
// Kolmogorov-Smirnov test against Phi(x) = erfc(-x/sqrt 2)/2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/rng.hpp"
#include "continuum/langevin/normal.hpp"

using namespace lf::langevin;

TEST(Ziggurat, LayersHaveEqualAreaAndClose) {
  const auto& t = ziggurat_tables();
  const double V = ZigguratTables::kV;
  // Base layer: rectangle [0,R] x [0,f(R)] plus the tail integral sqrt(pi/2) erfc(R/sqrt2).
  const double R = ZigguratTables::kR;
  const double base = R * std::exp(-0.5 * R * R) + std::sqrt(M_PI / 2) * std::erfc(R / std::sqrt(2.0));
  EXPECT_NEAR(base / V, 1.0, 1e-9);
  for (int i = 1; i < ZigguratTables::kLayers - 1; ++i)
    EXPECT_NEAR(t.x[i] * (t.fx[i + 1] - t.fx[i]) / V, 1.0, 1e-9) << "layer " << i;
  // The top layer closes at f = 1 with the same area (to the constants' precision).
  const int top = ZigguratTables::kLayers - 1;
  EXPECT_NEAR(t.x[top] * (1.0 - t.fx[top]) / V, 1.0, 1e-6);
}

TEST(Ziggurat, MomentsAndKolmogorovSmirnov) {
  lf::Rng rng(7, 3);
  const auto& t = ziggurat_tables();
  const int n = 2'000'000;
  std::vector<double> z(n);
  double m1 = 0, m2 = 0, m4 = 0, m6 = 0;
  for (int i = 0; i < n; ++i) {
    z[i] = ziggurat_normal(rng, t);
    const double v = z[i], v2 = v * v;
    m1 += v, m2 += v2, m4 += v2 * v2, m6 += v2 * v2 * v2;
  }
  m1 /= n, m2 /= n, m4 /= n, m6 /= n;
  // Standard errors: sqrt(Var/n) with Var = 1, 2, 96, 10170 for z, z^2, z^4, z^6.
  EXPECT_NEAR(m1, 0.0, 5 * std::sqrt(1.0 / n));
  EXPECT_NEAR(m2, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4, 3.0, 5 * std::sqrt(96.0 / n));
  EXPECT_NEAR(m6, 15.0, 5 * std::sqrt(10170.0 / n));
  std::sort(z.begin(), z.end());
  double d = 0;
  for (int i = 0; i < n; i += 7) {
    const double F = 0.5 * std::erfc(-z[i] / std::sqrt(2.0));
    d = std::max({d, std::fabs(F - double(i) / n), std::fabs(F - double(i + 1) / n)});
  }
  // KS critical value at the 0.1% level: 1.95/sqrt(n).
  EXPECT_LT(d, 1.95 / std::sqrt(double(n)));
  // The tail beyond R is reached with the right frequency (2 Phi(-R) = 2.58e-4).
  const double R = ZigguratTables::kR;
  const auto above = std::count_if(z.begin(), z.end(), [&](double v) { return std::fabs(v) > R; });
  const double p = std::erfc(R / std::sqrt(2.0));
  EXPECT_NEAR(double(above) / n, p, 5 * std::sqrt(p / n));
}
