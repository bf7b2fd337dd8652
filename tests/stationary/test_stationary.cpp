// The exact stationary P_s(|a|) against independent truth: the paper's closed forms where they
// hold, a trigonometric cubic solution past the quintic closed form's breakdown, brute-force
// quadrature on a fine grid, and the Rayleigh law of the linear limit.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "continuum/stationary/stationary.hpp"

using namespace lf::stationary;

namespace {

// Brute force, written independently of the library: the unnormalised density on a uniform grid
// of n cells over [0, R], composite Simpson.
double simpson(const std::function<double(double)>& f, double a, double b, int n = 200000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4 : 2);
  return s * h / 3;
}

// Unnormalised density relative to `shift` (the log-density at its maximum), so nothing overflows.
double raw_density(int m, double eps, double D, double r, double shift) {
  if (r <= 0) return 0;
  const double p = 2 * m + 2;
  return std::exp(std::log(r) + (2 / D) * (eps * r * r / 2 - std::pow(r, p) / p) - shift);
}
double log_raw(int m, double eps, double D, double r) {
  const double p = 2 * m + 2;
  return std::log(r) + (2 / D) * (eps * r * r / 2 - std::pow(r, p) / p);
}

// Log-density maximum by golden-section search on a bracket found from a coarse grid.
double brute_mode(int m, double eps, double D, double R) {
  auto ld = [&](double r) {
    const double p = 2 * m + 2;
    return std::log(r) + (2 / D) * (eps * r * r / 2 - std::pow(r, p) / p);
  };
  const int n = 100000;
  int best = 1;
  for (int i = 1; i <= n; ++i)
    if (ld(R * i / n) > ld(R * best / n)) best = i;
  double a = R * (best - 1) / n + 1e-300, b = R * (best + 1) / n;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 200; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (ld(c) > ld(d)) b = d;
    else a = c;
  }
  return 0.5 * (a + b);
}

// Largest real root of v^3 - beta v - 1/2 = 0 in the three-real-root case (27 < 16 beta^3),
// by the trigonometric method: where the paper's Cardano form needs complex arithmetic.
double quintic_mode_trig(double eps, double sigma) {
  const double beta = eps / std::pow(sigma, 2.0 / 3.0);
  const double p = -beta, q = -0.5;
  const double v = 2 * std::sqrt(-p / 3) * std::cos(std::acos(3 * q / (2 * p) * std::sqrt(-3 / p)) / 3);
  return std::pow(sigma, 1.0 / 6.0) * std::sqrt(v);
}

}  // namespace

TEST(StationaryMode, CubicMatchesPaperClosedForm) {
  for (double eta : {1e-8, 1e-6, 1e-4, 1e-2, 1.0})
    for (double eps : {-1.0, -0.3, -0.01, 0.0, 0.01, 0.1, 0.5, 1.0}) {
      const double exact = cubic_mode_paper(eps, eta);
      // The closed form cancels for eps < 0 (eps + sqrt(eps^2 + 2 eta)); there use its
      // rationalised form eta / sqrt(eps^2 + 2 eta) - eps ... = 2 eta / (sqrt(eps^2+2eta) - eps) / 2.
      const double stable = eps < 0 ? std::sqrt(eta / (std::sqrt(eps * eps + 2 * eta) - eps)) : exact;
      EXPECT_NEAR(mode(Model::Cubic, eps, eta), stable, 1e-15 * stable) << "eps=" << eps << " eta=" << eta;
    }
}

TEST(StationaryMode, QuinticMatchesPaperClosedFormBelowBreakdown) {
  for (double sigma : {1e-4, 6e-4, 1e-3, 1e-2})
    for (double eps : {-0.5, -0.05, -0.001, 0.0, 0.001, 0.005}) {
      const double beta = eps / std::pow(sigma, 2.0 / 3.0);
      if (16 * beta * beta * beta >= 27) continue;
      const double paper = quintic_mode_paper(eps, sigma);
      ASSERT_TRUE(std::isfinite(paper));
      // The printed form loses digits to cancellation for very negative beta; 1e-9 is its accuracy.
      EXPECT_NEAR(mode(Model::Quintic, eps, sigma), paper, 1e-9 * paper) << "eps=" << eps << " sigma=" << sigma;
    }
}

TEST(StationaryMode, QuinticPastBreakdownOfRealClosedForm) {
  // sigma = 1e-3: the paper's real form breaks down at eps = (27/16)^(1/3) sigma^(2/3) ~ 0.0119.
  const double sigma = 1e-3;
  EXPECT_NEAR(std::cbrt(27.0 / 16.0) * std::pow(sigma, 2.0 / 3.0), 0.01191, 1e-5);
  for (double eps : {0.012, 0.02, 0.05, 0.1, 0.5, 1.0}) {
    EXPECT_TRUE(std::isnan(quintic_mode_paper(eps, sigma))) << eps;
    const double trig = quintic_mode_trig(eps, sigma);
    EXPECT_NEAR(mode(Model::Quintic, eps, sigma), trig, 1e-14 * trig) << "eps=" << eps;
    // and it is the maximum of the density, found by brute force
    EXPECT_NEAR(mode(Model::Quintic, eps, sigma), brute_mode(2, eps, sigma, 2.0), 1e-7);
  }
}

TEST(StationaryMode, IsTheRootOfTheStationarityCondition) {
  for (int m : {1, 2})
    for (double D : {1e-8, 1e-4, 1.0})
      for (double eps : {-1.0, -1e-3, 0.0, 1e-3, 1.0}) {
        const double r = mode(static_cast<Model>(m), eps, D), u = r * r;
        const double scale = std::pow(u, m + 1) + std::abs(eps) * u + D / 2;
        EXPECT_NEAR(std::pow(u, m + 1) - eps * u - D / 2, 0.0, 4e-16 * scale);
      }
}

TEST(StationaryMode, GradientMatchesFiniteDifferences) {
  for (int m : {1, 2})
    for (double eps : {-0.05, 0.0, 0.03, 0.2}) {
      const double D = 8e-4;
      const auto g = mode_gradient(static_cast<Model>(m), eps, D);
      const double he = 1e-6, hd = 1e-9;
      const auto M = static_cast<Model>(m);
      const double fe = (mode(M, eps + he, D) - mode(M, eps - he, D)) / (2 * he);
      const double fd = (mode(M, eps, D + hd) - mode(M, eps, D - hd)) / (2 * hd);
      EXPECT_NEAR(g.d_eps, fe, 1e-6 * std::abs(fe) + 1e-9);
      EXPECT_NEAR(g.d_D, fd, 1e-5 * std::abs(fd));
    }
}

TEST(StationaryDistribution, NormalisedMeanAndStdAgainstBruteForce) {
  for (int m : {1, 2})
    for (double D : {1e-6, 1e-4, 1e-3, 0.1})
      for (double eps : {-0.1, 0.0, 0.02, 0.1}) {
        const Distribution P(static_cast<Model>(m), eps, D);
        const double R = P.support_max();
        const double shift = log_raw(m, eps, D, brute_mode(m, eps, D, R));
        auto f = [&](double r) { return raw_density(m, eps, D, r, shift); };
        const double z = simpson(f, 0, R);
        const double mean = simpson([&](double r) { return r * f(r); }, 0, R) / z;
        const double m2 = simpson([&](double r) { return r * r * f(r); }, 0, R) / z;
        const double sd = std::sqrt(m2 - mean * mean);
        EXPECT_NEAR(simpson([&](double r) { return P.pdf(r); }, 0, R), 1.0, 1e-9);
        EXPECT_NEAR(P.mean(), mean, 1e-9 * mean) << "m=" << m << " D=" << D << " eps=" << eps;
        EXPECT_NEAR(P.stddev(), sd, 1e-6 * sd) << "m=" << m << " D=" << D << " eps=" << eps;
        EXPECT_NEAR(P.mode(), brute_mode(m, eps, D, R), 1e-6 * P.mode());
      }
}

TEST(StationaryDistribution, LinearLimitIsRayleigh) {
  // eps << 0 and small D: the nonlinearity is negligible and each component of a is Gaussian of
  // variance s^2 = D / (2|eps|), so |a| is Rayleigh(s). The cubic term perturbs this at relative
  // order s^2/|eps| = D/(2 eps^2), the quintic one at order s^4/|eps|: tolerances follow.
  for (int m : {1, 2})
    for (double D : {1e-8, 1e-7, 1e-6}) {
      const double eps = -1.0, s = std::sqrt(D / (2 * -eps));
      const double tol = 10 * std::pow(s * s, m) / -eps + 1e-9;
      const Distribution P(static_cast<Model>(m), eps, D);
      EXPECT_NEAR(P.mode(), s, tol * s);
      EXPECT_NEAR(P.mean(), s * std::sqrt(std::numbers::pi / 2), tol * s);
      EXPECT_NEAR(P.stddev(), s * std::sqrt(2 - std::numbers::pi / 2), tol * s);
      for (double r : {0.5 * s, s, 2 * s}) EXPECT_NEAR(P.cdf(r), 1 - std::exp(-r * r / (2 * s * s)), tol);
    }
}

TEST(StationaryDistribution, FiniteAcrossTheDocumentedRange) {
  for (int m : {1, 2})
    for (double D : {1e-8, 1e-7, 1e-5, 1e-3, 1e-1, 1.0})
      for (double eps : {-1.0, -0.5, -1e-3, 0.0, 1e-3, 0.5, 1.0}) {
        const Distribution P(static_cast<Model>(m), eps, D);
        EXPECT_TRUE(std::isfinite(P.log_Z()) && std::isfinite(P.mean()) && std::isfinite(P.stddev()));
        EXPECT_GT(P.stddev(), 0);
        EXPECT_NEAR(P.cdf(P.support_max() * 0.999999999), 1.0, 1e-6);
        // Brute-force normalisation on the library's support (fine grid around the peak).
        const double lo = std::max(0.0, P.mean() - 40 * P.stddev()), hi = P.mean() + 40 * P.stddev();
        EXPECT_NEAR(simpson([&](double r) { return P.pdf(r); }, lo, std::min(hi, P.support_max())), 1.0, 1e-7)
            << "m=" << m << " D=" << D << " eps=" << eps;
      }
}

TEST(StationaryDistribution, QuantileInvertsCdf) {
  const Distribution P(Model::Quintic, 0.05, 8e-4);
  for (double p : {1e-6, 0.01, 0.25, 0.5, 0.75, 0.99, 1 - 1e-6}) EXPECT_NEAR(P.cdf(P.quantile(p)), p, 1e-10);
  EXPECT_NEAR(P.cdf(P.mode()), simpson([&](double r) { return P.pdf(r); }, 0, P.mode()), 1e-9);
}
