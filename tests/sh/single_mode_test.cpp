// Single unstable mode (L = 2 pi / k_c, k_c = 1) near threshold: |a|, a = sqrt(3) w^(k_c),
// is distributed as the cubic P_s of continuum/stationary with eta = 3 eta' / (2 L)
// (docs/swift-hohenberg.md derives the mapping). The short version of the check; the
// long suite runs every scheme longer with tighter tolerances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "continuum/stationary/stationary.hpp"
#include "sh_test_util.hpp"

namespace {
using namespace lf::sh;
namespace st = lf::stationary;

struct Sample {
  std::vector<double> r;
  double mean = 0, sd = 0;
};

Sample sample_abs_a(const std::string& scheme, double eps, double eta, double dt, double T,
                    std::uint64_t seed) {
  const double L = 2 * std::numbers::pi;
  const double eta_prime = 2 * L * eta / 3;  // the mapping under test
  SwiftHohenberg model(eps, 1.0, eta_prime);
  Solver s(model, test::options(L, 16, scheme, dt, seed));
  s.spectrum()[1] = std::sqrt(std::max(eps, 0.01) / 3);  // start near the pattern
  s.advance(test::steps_for(200.0, dt));
  Sample out;
  const std::size_t n = test::steps_for(T, dt), every = std::max<std::size_t>(1, test::steps_for(0.5, dt));
  for (std::size_t i = 0; i < n; ++i) {
    s.step();
    if (i % every == 0) out.r.push_back(std::sqrt(3.0) * std::abs(s.spectrum()[1]));
  }
  for (double r : out.r) out.mean += r;
  out.mean /= out.r.size();
  for (double r : out.r) out.sd += (r - out.mean) * (r - out.mean);
  out.sd = std::sqrt(out.sd / (out.r.size() - 1));
  std::sort(out.r.begin(), out.r.end());
  return out;
}

double ks_distance(const Sample& s, const st::Distribution& d) {
  double worst = 0;
  const double n = static_cast<double>(s.r.size());
  for (std::size_t i = 0; i < s.r.size(); i += 7) {
    const double F = d.cdf(s.r[i]);
    worst = std::max({worst, std::abs(F - i / n), std::abs(F - (i + 1) / n)});
  }
  return worst;
}

TEST(SingleMode, HistogramOfAbsAIsTheCubicPs) {
  const double eps = 0.05, eta = 2.5e-4;
  const Sample s = sample_abs_a("etdrk4", eps, eta, 0.1, 5e4, 99);
  const st::Distribution d(st::Model::Cubic, eps, eta);
  EXPECT_NEAR(s.mean / d.mean(), 1.0, 0.01);
  EXPECT_NEAR(s.sd / d.stddev(), 1.0, 0.06);
  EXPECT_LT(ks_distance(s, d), 0.04);
  // the mapping matters: eta = 3 eta' (without the 1/(2L) of the grid) is far off
  const st::Distribution wrong(st::Model::Cubic, eps, eta * 2 * 2 * std::numbers::pi);
  EXPECT_GT(std::abs(s.sd / wrong.stddev() - 1.0), 0.3);
}

}  // namespace
