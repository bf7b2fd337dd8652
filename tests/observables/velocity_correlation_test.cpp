// F_v and tau_v (Sec. sec:ConvectionTransient) on an exponentially correlated signal:
// per bin and component, v = s + e with s an AR(1) process (s_t+1 = rho s_t + noise,
// rho = exp(-dt / tau)) of variance q and e white noise of variance r; then exactly
// F_v(m dt) = q / (q + r) rho^m for m >= 1, F_v(0) = 1.
#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.hpp"
#include "granular/analysis/velocity_correlation.hpp"

using namespace lf::granular::analysis;

TEST(VelocityCorrelation, ExponentialSignalGivesItsCorrelationTime) {
  const std::size_t nw = 4000, nb = 60;
  const double dt = 0.95, tau = 6.0, q = 0.4, r = 0.6, rho = std::exp(-dt / tau);
  lf::Rng rng(11, 3);
  std::vector<double> vx(nw * nb), vz(nw * nb), cnt(nw * nb, 50.0), occ(nb, 1.0);
  occ[0] = 0.01;  // a gas bin: must be ignored
  for (auto* v : {&vx, &vz})
    for (std::size_t b = 0; b < nb; ++b) {
      double s = std::sqrt(q) * rng.normal();
      for (std::size_t w = 0; w < nw; ++w) {
        (*v)[w * nb + b] = 3.0 + s + std::sqrt(r) * rng.normal();  // 3: the mean, removed
        s = rho * s + std::sqrt(q * (1 - rho * rho)) * rng.normal();
      }
    }
  VelocityCorrelation vc(nw, nb, dt);
  const auto res = vc.compute(vx, vz, cnt, occ, {0.1, 0.5, 0.05});
  EXPECT_EQ(res.bins_used, nb - 1);
  EXPECT_DOUBLE_EQ(res.F[0], 1.0);
  for (int m = 1; m <= 5; ++m) EXPECT_NEAR(res.F[m], q * std::pow(rho, m), 0.02);
  EXPECT_NEAR(res.fit.tau_v, tau, 0.08 * tau);
  EXPECT_NEAR(res.fit.amplitude, q, 0.05);
  EXPECT_GT(res.fit.window_hi, res.fit.window_lo);
  EXPECT_NEAR(res.fit.window_lo, dt, 1e-12);  // F(dt) = 0.36 < 0.5: the window starts at lag 1
  EXPECT_TRUE(std::isfinite(res.fit.tau_v_err));
}

TEST(VelocityCorrelation, ExactExponentialFit) {
  std::vector<double> tau, F;
  for (int m = 0; m < 100; ++m) {
    tau.push_back(0.5 * m);
    F.push_back(m == 0 ? 1.0 : 0.8 * std::exp(-0.5 * m / 3.0));
  }
  const auto fit = fit_exponential_tail(tau, F, 0.5, 0.05);
  EXPECT_NEAR(fit.tau_v, 3.0, 1e-9);
  EXPECT_NEAR(fit.amplitude, 0.8, 1e-9);
  // window: first F < 0.5 is m = 3 (0.8 e^-0.5 = 0.485), last F >= 0.05 is m = 16
  EXPECT_NEAR(fit.window_lo, 1.5, 1e-12);
  EXPECT_NEAR(fit.window_hi, 8.0, 1e-12);
}
