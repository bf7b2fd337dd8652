// Linear regime (eps < 0, nonlinearity off): the OU process has <|a|^2> = D/|eps|. The
// exact OU update (the split scheme with the nonlinearity off) reproduces it at any dt;
// Euler-Maruyama and Heun reproduce their own discrete stationary variances, derived here
// from the linear recursions, which tend to D/|eps| as dt -> 0.
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/langevin/ensemble.hpp"

using namespace lf::langevin;

namespace {
EnsembleResult run(Scheme s, double eps, double D, double dt, std::uint64_t M, double samples_per) {
  EnsembleConfig c;
  c.eq = {Model::Linear, eps, D};
  c.scheme = s;
  c.dt = dt;
  c.init = Init::Stationary;
  c.t_burn = 3.0 / std::fabs(eps);
  c.t_sample = std::max(dt, 2.0 / std::fabs(eps));  // |a|^2 decorrelates as e^(-4)
  c.t_sample = dt * std::ceil(c.t_sample / dt - 1e-9);
  c.t_end = c.t_burn + samples_per * c.t_sample;
  c.realisations = M;
  c.seed = 2024;
  c.acf_realisations = 0;
  return run_ensemble(c);
}
// <|a|^2> is exponential in the stationary OU: relative standard error 1/sqrt(n).
void expect_mean_abs2(const EnsembleResult& r, double expected) {
  const double se = expected / std::sqrt(double(r.samples));
  EXPECT_NEAR(r.mean_abs2, expected, 5 * se) << "samples " << r.samples;
}
}  // namespace

TEST(Linear, ExactOUAtAnyDt) {
  const double eps = -0.1, D = 1e-3;
  for (double dt : {0.1, 1.0, 10.0, 40.0}) {  // up to 4 relaxation times of |a|^2 per step
    const auto r = run(Scheme::Split, eps, D, dt, 20000, 20);
    expect_mean_abs2(r, D / std::fabs(eps));
  }
}

TEST(Linear, EulerMaruyamaDiscreteVariance) {
  // x' = (1 + eps h) x + sqrt(D h) N  =>  <|a|^2> = 2 D h / (1 - (1 + eps h)^2).
  const double eps = -1.0, D = 1e-2;
  for (double h : {0.05, 0.4, 1.0}) {
    const auto r = run(Scheme::EulerMaruyama, eps, D, h, 20000, 20);
    const double g = 1 + eps * h;
    expect_mean_abs2(r, 2 * D * h / (1 - g * g));
  }
  // The dt -> 0 limit: the raw value at dt = 0.1 is 5% off D/|eps|; Richardson
  // extrapolation of dt = 0.1 and 0.05 (bias O(dt^2) ~ 0.1%) lands on D/|eps|.
  const double m1 = run(Scheme::EulerMaruyama, eps, D, 0.1, 20000, 20).mean_abs2;
  const double m2 = run(Scheme::EulerMaruyama, eps, D, 0.05, 20000, 20).mean_abs2;
  const double exact = D / std::fabs(eps);
  EXPECT_GT(m1 / exact - 1.0, 0.03);
  EXPECT_NEAR((2 * m2 - m1) / exact, 1.0, 5 * std::sqrt(5.0 / (20000.0 * 20)));
}

TEST(Linear, SRA1DiscreteVariance) {
  // x' = G x + g (dW + eps I10), G = 1 + eps h + (eps h)^2/2,
  // Var(dW + eps I10) = h + eps h^2 + eps^2 h^3/3 (E dW I10 = h^2/2, E I10^2 = h^3/3).
  const double eps = -1.0, D = 1e-2;
  for (double h : {0.4, 1.0, 1.5}) {
    const auto r = run(Scheme::SRA1, eps, D, h, 20000, 20);
    const double G = 1 + eps * h + 0.5 * eps * eps * h * h;
    const double q = h + eps * h * h + eps * eps * h * h * h / 3;
    expect_mean_abs2(r, 2 * D * q / (1 - G * G));
  }
}

TEST(Linear, HeunDiscreteVariance) {
  // x' = (1 + eps h + (eps h)^2/2) x + (1 + eps h/2) sqrt(D h) N.
  const double eps = -1.0, D = 1e-2;
  for (double h : {0.4, 1.0, 1.5}) {
    const auto r = run(Scheme::Heun, eps, D, h, 20000, 20);
    const double g = 1 + eps * h + 0.5 * eps * eps * h * h, b = 1 + 0.5 * eps * h;
    expect_mean_abs2(r, 2 * b * b * D * h / (1 - g * g));
  }
}
