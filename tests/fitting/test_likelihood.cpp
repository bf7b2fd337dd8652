// Maximum likelihood on samples drawn exactly from P_s by inverse-CDF sampling
// (stationary::Distribution::quantile) recovers eps and D within their standard errors.
#include <cmath>

#include <gtest/gtest.h>

#include "common/block_average.hpp"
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

// The family is closed under r = lambda a (quintic: eps' = eps lambda^4, D' = D lambda^6):
// samples at the particles' scale (A_c ~ 1e-2, D' ~ 1e-11, below the old fixed bound 1e-8)
// give back the scaled parameters, and the same log-likelihood up to n log lambda.
TEST(Mle, AnyScaleOfTheSamplesFits) {
  const double lambda = 0.04;
  for (const Case c : {Case{Model::Quintic, 0.05, 8e-4}, Case{Model::Cubic, 0.02, 1e-4}}) {
    const auto a = inverse_cdf_samples(c.m, c.eps, c.D, 3000, 11);
    std::vector<double> r(a);
    for (double& x : r) x *= lambda;
    const int m = stationary::order(c.m);
    const auto fa = fit_samples(a, c.m), fr = fit_samples(r, c.m);
    EXPECT_NEAR(fr.eps, fa.eps * std::pow(lambda, 2 * m), 1e-6 * std::abs(fr.eps));
    EXPECT_NEAR(fr.D, fa.D * std::pow(lambda, 2 * m + 2), 1e-6 * fr.D);
    EXPECT_NEAR(fr.eps_err, fa.eps_err * std::pow(lambda, 2 * m), 1e-4 * fr.eps_err);
    EXPECT_NEAR(fr.log_likelihood, fa.log_likelihood - 3000 * std::log(lambda), 1e-6 * std::abs(fr.log_likelihood));
    EXPECT_LT(std::abs(fr.eps / std::pow(lambda, 2 * m) - c.eps), 3 * fr.eps_err / std::pow(lambda, 2 * m));
  }
}

// A correlated series, as the particles' A_c(t) is: the quintic Langevin equation integrated
// here by Euler-Maruyama (independently of continuum/langevin), sampled every 0.5 time
// units, well inside its relaxation time 1/(4 eps) = 5. Its errors are those of n_eff
// independent samples, n_eff from the blocking error of the mean: then eps and D fall
// within 3 of them, and the naive errors (n_eff = n) are several times too small.
TEST(Mle, CorrelatedSeriesWithBlockingErrorsRecoversTheParameters) {
  const double eps = 0.05, D = 8e-4, dt = 0.005, every = 0.5;
  Rng g(2024, 3);
  double x = std::pow(eps, 0.25), y = 0;
  const int per = static_cast<int>(every / dt + 0.5);
  std::vector<double> r;
  for (int i = 0; i < 2000 * per; ++i) {  // burn-in
    const double a2 = x * x + y * y, f = eps - a2 * a2;
    x += f * x * dt + std::sqrt(D * dt) * g.normal();
    y += f * y * dt + std::sqrt(D * dt) * g.normal();
  }
  for (int s = 0; s < 40000; ++s) {
    for (int i = 0; i < per; ++i) {
      const double a2 = x * x + y * y, f = eps - a2 * a2;
      x += f * x * dt + std::sqrt(D * dt) * g.normal();
      y += f * y * dt + std::sqrt(D * dt) * g.normal();
    }
    r.push_back(0.03 * std::hypot(x, y));  // at a particle-like scale, lambda = 0.03
  }
  const auto b = block_mean(r);
  double var = 0;
  for (double v : r) var += (v - b.mean) * (v - b.mean);
  var /= static_cast<double>(r.size());
  const double n_eff = var / (b.error * b.error);
  EXPECT_LT(n_eff, 0.5 * static_cast<double>(r.size()));  // the series is correlated
  const auto f = fit_samples(r, Model::Quintic, "series", n_eff);
  const auto naive = fit_samples(r, Model::Quintic, "series");
  const double l4 = std::pow(0.03, 4), l6 = std::pow(0.03, 6);
  EXPECT_LT(std::abs(f.eps / l4 - eps), 3 * f.eps_err / l4) << f.eps / l4 << " +- " << f.eps_err / l4;
  EXPECT_LT(std::abs(f.D / l6 - D), 3 * f.D_err / l6) << f.D / l6 << " +- " << f.D_err / l6;
  EXPECT_NEAR(f.eps_err / naive.eps_err, std::sqrt(r.size() / n_eff), 1e-6 * f.eps_err / naive.eps_err);
}
