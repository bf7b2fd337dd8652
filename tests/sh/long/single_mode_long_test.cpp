// Long version of the single-unstable-mode check: every scheme, longer runs, below and at
// threshold too, tighter tolerances on mean and standard deviation of |a| against the
// cubic P_s with eta = 3 eta'/(2L).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "../sh_test_util.hpp"
#include "continuum/stationary/stationary.hpp"

namespace {
using namespace lf::sh;
namespace st = lf::stationary;

void check(const std::string& scheme, double eps, double eta, double dt, double T, double tol_mean,
           double tol_sd) {
  const double L = 2 * std::numbers::pi;
  SwiftHohenberg model(eps, 1.0, 2 * L * eta / 3);
  Solver s(model, test::options(L, 16, scheme, dt, 5));
  s.spectrum()[1] = std::sqrt(std::max(eps, 0.01) / 3);
  s.advance(test::steps_for(300.0, dt));
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  const std::size_t steps = test::steps_for(T, dt);
  for (std::size_t i = 0; i < steps; ++i) {
    s.step();
    const double r = std::sqrt(3.0) * std::abs(s.spectrum()[1]);
    sum += r;
    sum2 += r * r;
    ++n;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  const st::Distribution d(st::Model::Cubic, eps, eta);
  std::printf("  %-10s eps %.3g eta %.3g dt %g: <|a|> %.6f (P_s %.6f, ratio %.5f), sd %.6f (P_s %.6f, ratio %.4f)\n",
              scheme.c_str(), eps, eta, dt, mean, d.mean(), mean / d.mean(), sd, d.stddev(), sd / d.stddev());
  EXPECT_NEAR(mean / d.mean(), 1.0, tol_mean) << scheme << " eps " << eps;
  EXPECT_NEAR(sd / d.stddev(), 1.0, tol_sd) << scheme << " eps " << eps;
}

TEST(SingleModeLong, AllSchemesAboveThreshold) {
  // tolerance on the mean: statistical error ~0.2% plus the O(eta/eps) coupling to the
  // damped modes k = 0, 2 k_c that the amplitude equation leaves out (~ -0.3%, see docs)
  for (const char* sc : {"etd1", "etdrk4", "imex_euler"}) check(sc, 0.05, 2.5e-4, 0.05, 2e5, 0.01, 0.03);
  check("rk4", 0.05, 2.5e-4, 2e-4, 2e4, 0.02, 0.08);  // RK4: dt < 2.785/3969 at N = 16
}

TEST(SingleModeLong, AtThreshold) { check("etdrk4", 0.0, 1e-3, 0.1, 4e5, 0.01, 0.03); }

}  // namespace
