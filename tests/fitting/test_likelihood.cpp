// Maximum likelihood on samples drawn exactly from P_s by inverse-CDF sampling
// (stationary::Distribution::quantile) recovers eps and D within their standard errors.
#include <cmath>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "fitting/fit_summary.hpp"

using namespace lf;
using namespace lf::fitting;
using stationary::Distribution;

namespace {

std::vector<double> inverse_cdf_samples(Model m, double eps, double D, int n, std::uint64_t seed) {
  const Distribution dist(m, eps, D);
  Rng rng(seed, 0);
  std::vector<double> r(n);
  for (auto& x : r) x = dist.quantile(rng.uniform_pos() * (1 - 1e-12));
  return r;
}

}  // namespace

struct Case {
  Model m;
  double eps, D;
};

class MleRecovery : public ::testing::TestWithParam<Case> {};

TEST_P(MleRecovery, WithinErrors) {
  const auto c = GetParam();
  const auto r = inverse_cdf_samples(c.m, c.eps, c.D, 3000, 42);
  const auto f = fit_samples(r, c.m);
  EXPECT_LT(std::abs(f.eps - c.eps), 3 * f.eps_err) << f.eps << " +- " << f.eps_err;
  EXPECT_LT(std::abs(f.D - c.D), 3 * f.D_err) << f.D << " +- " << f.D_err;
  EXPECT_GT(f.eps_err, 0);
  // Above threshold 3000 samples determine D, not just bound it. Below it P_s is nearly
  // the linear r exp(-|eps| r^2 / D), which fixes only eps/D: D alone stays loose.
  if (c.eps >= 0) {
    EXPECT_LT(f.D_err, 0.5 * c.D);
  }
  // The maximum is a maximum: nudging either parameter lowers the log-likelihood.
  const double ll = log_likelihood(r, c.m, f.eps, f.D);
  EXPECT_NEAR(ll, f.log_likelihood, 1e-6 * std::abs(ll) + 1e-6);
  EXPECT_LT(log_likelihood(r, c.m, f.eps + 0.3 * f.eps_err, f.D), ll);
  EXPECT_LT(log_likelihood(r, c.m, f.eps - 0.3 * f.eps_err, f.D), ll);
  EXPECT_LT(log_likelihood(r, c.m, f.eps, f.D * (1 + 0.3 * f.D_err / f.D)), ll);
  EXPECT_LT(log_likelihood(r, c.m, f.eps, f.D * (1 - 0.3 * f.D_err / f.D)), ll);
}

INSTANTIATE_TEST_SUITE_P(Models, MleRecovery,
                         ::testing::Values(Case{Model::Quintic, 0.02, 8e-4},
                                           Case{Model::Quintic, -0.05, 1e-3},
                                           Case{Model::Cubic, 0.01, 1e-4},
                                           Case{Model::Cubic, -0.1, 1e-3}));

TEST(Mle, PrefersTheModelTheSamplesCameFrom) {
  const auto r = inverse_cdf_samples(Model::Quintic, 0.05, 8e-4, 3000, 7);
  const auto f = fit_sample_models(r, {Model::Cubic, Model::Quintic}, "test");
  EXPECT_EQ(f.preferred, "quintic");
}

TEST(Mle, BadSamplesAreInputErrors) {
  EXPECT_THROW(fit_samples({0.1, 0.2}, Model::Cubic), InputError);
  EXPECT_THROW(fit_samples({0.1, 0.2, 0.0, 0.3}, Model::Cubic), InputError);
  EXPECT_THROW(fit_samples({0.1, 0.2, NAN, 0.3}, Model::Cubic), InputError);
  EXPECT_THROW(fit_samples({0.1, -0.2, 0.3}, Model::Cubic), InputError);
}
