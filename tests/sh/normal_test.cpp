// The ziggurat normal deviates against the normal law itself: moments, the tail beyond
// the ziggurat's r, and the Kolmogorov-Smirnov distance to Phi(x) = erfc(-x/sqrt2)/2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "continuum/sh/normal.hpp"

namespace {

TEST(Ziggurat, IsStandardNormal) {
  lf::Rng g(12345, 3);
  lf::sh::Ziggurat z;
  const std::size_t n = 2'000'000;
  std::vector<double> x(n);
  double m1 = 0, m2 = 0, m4 = 0;
  std::size_t tail = 0;
  for (auto& v : x) {
    v = z(g);
    m1 += v;
    m2 += v * v;
    m4 += v * v * v * v;
    if (std::abs(v) > lf::sh::Ziggurat::kR) ++tail;
  }
  m1 /= n;
  m2 /= n;
  m4 /= n;
  EXPECT_NEAR(m1, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(m2, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4, 3.0, 5 * std::sqrt(96.0 / n));
  const double p_tail = std::erfc(lf::sh::Ziggurat::kR / std::numbers::sqrt2);
  EXPECT_NEAR(static_cast<double>(tail), n * p_tail, 5 * std::sqrt(n * p_tail));
  std::sort(x.begin(), x.end());
  double d = 0;
  for (std::size_t i = 0; i < n; i += 13) {
    const double F = 0.5 * std::erfc(-x[i] / std::numbers::sqrt2);
    d = std::max({d, std::abs(F - double(i) / n), std::abs(F - double(i + 1) / n)});
  }
  EXPECT_LT(d, 1.63 / std::sqrt(n));  // KS at the 1% level
}

TEST(Ziggurat, TablesCloseTheLayers) {
  lf::sh::Ziggurat z;
  const auto& t = z.x_table();
  EXPECT_DOUBLE_EQ(t[1], lf::sh::Ziggurat::kR);
  for (int i = 1; i < 256; ++i) EXPECT_GT(t[i], t[i + 1]);
  EXPECT_LT(t[255], 0.3);  // the top layer is a thin cap near the mode
}

}  // namespace
