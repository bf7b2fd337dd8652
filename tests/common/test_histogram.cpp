#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/histogram.hpp"
#include "common/rng.hpp"

// Counting by hand: the edges, the closed top bin, the samples outside.
TEST(Histogram, CountsByTheStatedConvention) {
  const std::vector<double> x{0.0, 0.25, 0.5, 0.99, 1.0, -0.1, 1.5, NAN};
  const auto h = lf::histogram(x, 0.0, 1.0, 4);
  ASSERT_EQ(h.edges.size(), 5u);
  EXPECT_EQ(h.counts, (std::vector<std::int64_t>{1, 1, 1, 2}));  // 1.0 in the closed top bin
  EXPECT_EQ(h.below, 1);
  EXPECT_EQ(h.above, 1);
  EXPECT_EQ(h.total(), 7);  // NaN is not a sample
  // density integrates to the fraction inside: 5 of 7
  double integral = 0;
  const auto d = h.density();
  for (std::size_t i = 0; i < d.size(); ++i) integral += d[i] * (h.edges[i + 1] - h.edges[i]);
  EXPECT_NEAR(integral, 5.0 / 7.0, 1e-14);
}

TEST(Histogram, FromZeroHoldsTheLargestSample) {
  const std::vector<double> x{0.1, 0.2, 3.0};
  const auto h = lf::histogram_from_zero(x, 3);
  EXPECT_DOUBLE_EQ(h.edges.back(), 3.0);
  EXPECT_EQ(h.counts.back(), 1);
  EXPECT_EQ(h.above, 0);
}

// A uniform sample on [0, 1): every bin's density is 1 within its binomial error.
TEST(Histogram, UniformSampleHasUnitDensity) {
  lf::Rng g(3, 1);
  std::vector<double> x(200000);
  for (auto& v : x) v = g.uniform();
  const auto h = lf::histogram(x, 0.0, 1.0, 20);
  const double n = static_cast<double>(x.size()), p = 0.05;
  const double sd = std::sqrt(p * (1 - p) / n) / 0.05;  // error of one bin's density
  for (double d : h.density()) EXPECT_NEAR(d, 1.0, 5 * sd);
}

TEST(Histogram, BadRangeIsRefused) {
  const std::vector<double> x{1.0};
  EXPECT_THROW(lf::histogram(x, 1.0, 1.0, 3), std::invalid_argument);
  EXPECT_THROW(lf::histogram(x, 0.0, 1.0, 0), std::invalid_argument);
}
