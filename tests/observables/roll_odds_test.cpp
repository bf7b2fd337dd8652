// The odds of rolls against omega (granular/sweep/roll_odds.hpp), against a brute-force
// maximum of the same Bernoulli likelihood on a grid, a finite-difference Fisher information,
// and runs drawn from a known logistic.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "granular/sweep/roll_odds.hpp"

namespace {
using lf::granular::sweep::roll_odds;

double nll(const std::vector<double>& w, const std::vector<int>& y, double half, double width) {
  double s = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double p = 1.0 / (1.0 + std::exp(-(w[i] - half) / width));
    s -= y[i] ? std::log(p) : std::log1p(-p);
  }
  return s;
}
}  // namespace

// A band like the narrow sweeps': rolls from 32.8, none up to 33.55, two seeds a point.
TEST(RollOdds, MatchesBruteForceMaximumAndCurvature) {
  const std::vector<double> w = {32.5, 32.5, 32.7, 32.7, 32.8, 32.8, 32.9, 32.9, 33.0, 33.0, 33.1, 33.1,
                                 33.2, 33.2, 33.3, 33.3, 33.4, 33.4, 33.55, 33.55, 33.7, 33.7, 33.9, 33.9};
  const std::vector<int> y = {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 1, 0, 1, 1, 1, 0, 0, 1, 1, 1, 1, 1};
  const auto r = roll_odds(w, y);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.runs, 24);
  EXPECT_EQ(r.with_rolls, 12);
  // brute force: the grid minimum of the likelihood, refined twice
  double bh = 33.0, bw = 0.3, best = nll(w, y, bh, bw);
  for (double step : {0.01, 0.001, 0.0001}) {
    const double h0 = bh, w0 = bw;
    for (int i = -60; i <= 60; ++i)
      for (int j = -60; j <= 60; ++j) {
        const double h = h0 + i * step, wd = w0 + j * step;
        if (wd <= 0) continue;
        const double v = nll(w, y, h, wd);
        if (v < best) best = v, bh = h, bw = wd;
      }
  }
  EXPECT_NEAR(r.omega_half, bh, 2e-4);
  EXPECT_NEAR(r.width, bw, 2e-4);
  // errors: the inverse of the likelihood's curvature in (omega_half, width), by finite differences
  const double e = 1e-4, h = r.omega_half, wd = r.width;
  const double f0 = nll(w, y, h, wd);
  const double fhh = (nll(w, y, h + e, wd) - 2 * f0 + nll(w, y, h - e, wd)) / (e * e);
  const double fww = (nll(w, y, h, wd + e) - 2 * f0 + nll(w, y, h, wd - e)) / (e * e);
  const double fhw = (nll(w, y, h + e, wd + e) - nll(w, y, h + e, wd - e) - nll(w, y, h - e, wd + e) +
                      nll(w, y, h - e, wd - e)) / (4 * e * e);
  const double det = fhh * fww - fhw * fhw;
  EXPECT_NEAR(r.omega_half_err, std::sqrt(fww / det), 0.02 * std::sqrt(fww / det));
  EXPECT_NEAR(r.width_err, std::sqrt(fhh / det), 0.02 * std::sqrt(fhh / det));
}

TEST(RollOdds, RecoversAKnownLogistic) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> w;
  std::vector<int> y;
  for (int k = 0; k < 40; ++k)
    for (int i = 0; i <= 30; ++i) {
      const double om = 32.5 + 0.05 * i;
      w.push_back(om);
      y.push_back(u(g) < 1.0 / (1.0 + std::exp(-(om - 33.2) / 0.15)) ? 1 : 0);
    }
  const auto r = roll_odds(w, y);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.omega_half, 33.2, 3 * r.omega_half_err);
  EXPECT_NEAR(r.width, 0.15, 3 * r.width_err);
  EXPECT_LT(r.omega_half_err, 0.02);
}

// Without overlap the likelihood has no maximum (width -> 0): no estimate.
TEST(RollOdds, SeparatedStatesGiveNoEstimate) {
  EXPECT_FALSE(roll_odds(std::vector<double>{32, 32.5, 33, 33.5}, std::vector<int>{0, 0, 1, 1}).ok);
  EXPECT_FALSE(roll_odds(std::vector<double>{32, 32.5, 33, 33}, std::vector<int>{0, 0, 0, 1}).ok);
  EXPECT_FALSE(roll_odds(std::vector<double>{32, 33}, std::vector<int>{1, 1}).ok);
  EXPECT_TRUE(std::isnan(roll_odds(std::vector<double>{32, 33}, std::vector<int>{0, 0}).omega_half));
}
