// F_v and tau_v (Sec. sec:ConvectionTransient) on an exponentially correlated signal:
// per bin and component, v = s + e with s an AR(1) process (s_t+1 = rho s_t + noise,
// rho = exp(-dt / tau)) of variance q and e white noise of variance r; then exactly
// F_v(m dt) = q / (q + r) rho^m for m >= 1, F_v(0) = 1.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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
  const auto res = vc.compute(vx, vz, cnt, occ, {0.1, 0.5, 0.05, 0.1, 3.0});
  EXPECT_EQ(res.bins_used, nb - 1);
  EXPECT_DOUBLE_EQ(res.F[0], 1.0);
  // sampling error of F(m) ~ 1 / sqrt(n_w n_bins 2) = 0.0015 (seen: < 0.001)
  for (int m = 1; m <= 5; ++m) EXPECT_NEAR(res.F[m], q * std::pow(rho, m), 0.004) << m;
  EXPECT_NEAR(res.fit.tau_v, tau, 0.08 * tau);
  EXPECT_NEAR(res.fit.amplitude, q, 0.05);
  EXPECT_GT(res.fit.window_hi, res.fit.window_lo);
  EXPECT_NEAR(res.fit.window_lo, dt, 1e-12);  // F(dt) = 0.36 < 0.5: the window starts at lag 1
  // the fit's error covers the truth and is informative (its calibration: FitErrorMatches...)
  EXPECT_NEAR(res.fit.tau_v, tau, 4 * res.fit.tau_v_err);
  EXPECT_LT(res.fit.tau_v_err, 0.05 * tau);
}

TEST(VelocityCorrelation, ExactExponentialFit) {
  std::vector<double> tau, F;
  for (int m = 0; m < 100; ++m) {
    tau.push_back(0.5 * m);
    F.push_back(m == 0 ? 1.0 : 0.8 * std::exp(-0.5 * m / 3.0));
  }
  const auto fit = fit_exponential_tail(tau, F, {0.5, 0.05, 0.1, 0.0});
  EXPECT_NEAR(fit.tau_v, 3.0, 1e-9);
  EXPECT_NEAR(fit.amplitude, 0.8, 1e-9);
  // window: first F < 0.5 is m = 3 (0.8 e^-0.5 = 0.485), last F >= 0.05 is m = 16
  EXPECT_NEAR(fit.window_lo, 1.5, 1e-12);
  EXPECT_NEAR(fit.window_hi, 8.0, 1e-12);
}

// The paper's shape of F_v: a quick decay, then a slow exponential tail of small amplitude.
// F = 0.6 e^(-m / 0.3) + 0.05 e^(-m dt / 4) (m >= 1): the window must skip lag 1 (the quick
// part is 45% of the tail there) and fit the tail (the quick part left at lag 2 is 1.7%).
TEST(VelocityCorrelation, FitSkipsTheQuickDecay) {
  std::vector<double> tau, F;
  const double dt = 0.25;
  for (int m = 0; m < 200; ++m) {
    tau.push_back(dt * m);
    F.push_back(m == 0 ? 1.0 : 0.6 * std::exp(-m / 0.3) + 0.05 * std::exp(-dt * m / 4.0));
  }
  const auto fit = fit_exponential_tail(tau, F, {0.5, 0.005, 0.1, 0.0});
  EXPECT_NEAR(fit.tau_v, 4.0, 0.02 * 4.0);
  EXPECT_NEAR(fit.amplitude, 0.05, 0.002);
  EXPECT_GE(fit.window_lo, 2 * dt);
  // ends before F < 0.005: 0.05 e^(-t/4) = 0.005 at t = 4 ln 10 = 9.21
  EXPECT_NEAR(fit.window_hi, 9.0, 1e-12);
  // the previous rule (stop below 0.05) finds no tail at all here
  EXPECT_TRUE(std::isnan(fit_exponential_tail(tau, F, {0.5, 0.05, 0.1, 0.0}).tau_v));
}

// At Gamma ~ 200 the bed's flights alternate between successive drive periods: with one-period
// windows F_v at the first lag can be negative (-0.0007 at omega = 32.2, 5000 time units) while
// the slow tail (0.017 at two periods) decays exponentially. The tail must still be found.
TEST(VelocityCorrelation, AnticorrelatedFirstLagDoesNotEndTheTail) {
  std::vector<double> tau, F;
  const double dt = 0.2;
  for (int m = 0; m < 300; ++m) {
    tau.push_back(dt * m);
    F.push_back(m == 0 ? 1.0 : m == 1 ? -0.001 : 0.02 * std::exp(-dt * m / 2.5));
  }
  const auto fit = fit_exponential_tail(tau, F, {0.5, 0.005, 0.1, 0.0});
  EXPECT_NEAR(fit.tau_v, 2.5, 1e-9);
  EXPECT_NEAR(fit.window_lo, 2 * dt, 1e-12);
  // no tail at all (F_v at the noise from the first lag): still none, not a fit to noise
  std::vector<double> G(F.size(), 0.0);
  G[0] = 1.0;
  for (std::size_t m = 1; m < G.size(); ++m) G[m] = (m % 7 == 3) ? 0.006 : 0.001;
  EXPECT_TRUE(std::isnan(fit_exponential_tail(tau, G, {0.5, 0.005, 0.1, 0.0}).tau_v));
}

// Fast + slow AR(1) signals: F(m) = qf rf^m + qs rs^m exactly (m >= 1). The window ends at
// the estimated noise floor, and tau_v is the slow time.
TEST(VelocityCorrelation, TwoTimeSignalGivesTheSlowTime) {
  const std::size_t nw = 2000, nb = 40;
  const double dt = 0.2, tau_f = 0.1, tau_s = 1.5, qf = 0.5, qs = 0.08, r = 0.42;
  const double rf = std::exp(-dt / tau_f), rs = std::exp(-dt / tau_s);
  lf::Rng rng(5, 9);
  std::vector<double> vx(nw * nb), vz(nw * nb), cnt(nw * nb, 20.0), occ(nb, 1.0);
  for (auto* v : {&vx, &vz})
    for (std::size_t b = 0; b < nb; ++b) {
      double f = std::sqrt(qf) * rng.normal(), s = std::sqrt(qs) * rng.normal();
      for (std::size_t w = 0; w < nw; ++w) {
        (*v)[w * nb + b] = f + s + std::sqrt(r) * rng.normal();
        f = rf * f + std::sqrt(qf * (1 - rf * rf)) * rng.normal();
        s = rs * s + std::sqrt(qs * (1 - rs * rs)) * rng.normal();
      }
    }
  VelocityCorrelation vc(nw, nb, dt);
  const auto res = vc.compute(vx, vz, cnt, occ, {0.1, 0.5, 0.005, 0.1, 3.0});
  for (int m = 1; m <= 4; ++m)
    EXPECT_NEAR(res.F[m], qf * std::pow(rf, m) + qs * std::pow(rs, m), 0.01) << m;
  EXPECT_NEAR(res.fit.tau_v, tau_s, 0.15 * tau_s);
  EXPECT_GT(res.fit.floor, 0.005);  // the noise, not the absolute floor, ended the window
  EXPECT_LT(res.fit.floor, 0.02);
  EXPECT_GE(res.fit.window_lo, dt);
  // the window ends near where the slow part meets the floor
  EXPECT_NEAR(res.fit.window_hi, tau_s * std::log(qs / res.fit.floor), 0.6);
}

// A short series with an exactly known autocovariance. In each bin b and component c,
//   v = 2 + sum_p a_p cos(2 pi p w / n_w + phi_pbc),  phi_pbc = 2 pi q_p b / n_b + c,
// over n_w = 48 windows, p in {1, 3}. The phases are spread evenly over the n_b bins, so the
// bin sum of every product v(t) v(t + m) is exactly n_b sum_p a_p^2 / 2 cos(2 pi p m / n_w)
// for each t (the random-phase sinusoid's autocovariance, here with no sampling error), and
// each bin's time mean is exactly 2. Hence F_v(m) = sum_p a_p^2 cos(2 pi p m / n_w) / sum_p
// a_p^2 to round-off at every lag m <= n_w / 2. Dividing the lag sum by n_w instead of the
// n_w - m pairs would give (n_w - m) / n_w times that (0.5 at m = 24).
namespace {
struct PhaseSeries {
  static constexpr std::size_t nw = 48, nb = 8;
  static constexpr double a1 = 1.0, a3 = 0.6;
  std::vector<double> vx, vz, cnt, occ;
  PhaseSeries() : vx(nw * nb), vz(nw * nb), cnt(nw * nb, 30.0), occ(nb, 1.0) {
    const double tp = 2 * std::numbers::pi;
    for (std::size_t b = 0; b < nb; ++b)
      for (std::size_t w = 0; w < nw; ++w)
        for (int c = 0; c < 2; ++c) {
          const double ph1 = tp * 1.0 * b / nb + c, ph3 = tp * 3.0 * b / nb + 0.5 * c;
          (c == 0 ? vx : vz)[w * nb + b] =
              2.0 + a1 * std::cos(tp * 1.0 * w / nw + ph1) + a3 * std::cos(tp * 3.0 * w / nw + ph3);
        }
  }
  static double exact(std::size_t m) {
    const double tp = 2 * std::numbers::pi;
    return (a1 * a1 * std::cos(tp * 1.0 * m / nw) + a3 * a3 * std::cos(tp * 3.0 * m / nw)) / (a1 * a1 + a3 * a3);
  }
};
}  // namespace

TEST(VelocityCorrelation, ShortSeriesWithKnownAutocovarianceFixesTheLagNormalisation) {
  PhaseSeries s;
  VelocityCorrelation vc(s.nw, s.nb, 1.0);
  const auto res = vc.compute(s.vx, s.vz, s.cnt, s.occ);
  ASSERT_EQ(res.F.size(), s.nw / 2 + 1);
  EXPECT_EQ(res.bins_used, s.nb);
  for (std::size_t m = 0; m < res.F.size(); ++m) EXPECT_NEAR(res.F[m], PhaseSeries::exact(m), 1e-12) << m;
}

// Windows where the bins are empty carry no velocity: with windows 5 and 29 empty everywhere
// (half a series apart, so the occupied windows' mean stays exactly 2 for the odd modes), the
// pairs that exist still give the exact autocovariance; the velocities stored there are junk
// and must not enter.
TEST(VelocityCorrelation, EmptyWindowsLeaveThePairCount) {
  PhaseSeries s;
  for (std::size_t w : {5u, 29u})
    for (std::size_t b = 0; b < s.nb; ++b) {
      s.cnt[w * s.nb + b] = 0.0;
      s.vx[w * s.nb + b] = 1e3;
      s.vz[w * s.nb + b] = -1e3;
    }
  VelocityCorrelation vc(s.nw, s.nb, 1.0);
  const auto res = vc.compute(s.vx, s.vz, s.cnt, s.occ);
  for (std::size_t m = 0; m < res.F.size(); ++m) EXPECT_NEAR(res.F[m], PhaseSeries::exact(m), 1e-12) << m;
}

// tau_v_err against the exact error of a straight-line fit: ln F = ln 0.8 - t / 3 plus
// Gaussian noise of known sigma on lags 1 .. 40 (all in the window, no peeling). The slope's
// standard deviation is sigma / sqrt(sum (t - <t>)^2), so tau_v's is tau^2 times that (delta
// method, sigma small). Both the reported errors and the scatter of tau_v over realisations
// must match it.
TEST(VelocityCorrelation, FitErrorMatchesTheExactLineFitError) {
  const double tau = 3.0, sigma = 0.02, dt = 0.5;
  const int nlag = 40, reps = 400;
  std::vector<double> t;
  for (int m = 0; m <= nlag; ++m) t.push_back(dt * m);
  double tm = 0, sxx = 0;
  for (int m = 1; m <= nlag; ++m) tm += t[m] / nlag;
  for (int m = 1; m <= nlag; ++m) sxx += (t[m] - tm) * (t[m] - tm);
  const double exact = tau * tau * sigma / std::sqrt(sxx);
  lf::Rng rng(3, 1);
  double err_mean = 0, s1 = 0, s2 = 0;
  for (int r = 0; r < reps; ++r) {
    std::vector<double> F{1.0};
    for (int m = 1; m <= nlag; ++m) F.push_back(0.8 * std::exp(-t[m] / tau + sigma * rng.normal()));
    const auto fit = fit_exponential_tail(t, F, {0.9, 1e-9, 100.0, 0.0});
    ASSERT_NEAR(fit.window_lo, dt, 1e-12);
    ASSERT_NEAR(fit.window_hi, dt * nlag, 1e-12);
    err_mean += fit.tau_v_err / reps;
    s1 += fit.tau_v / reps;
    s2 += fit.tau_v * fit.tau_v / reps;
  }
  EXPECT_NEAR(err_mean, exact, 0.05 * exact);
  EXPECT_NEAR(std::sqrt(s2 - s1 * s1), exact, 0.1 * exact);
  EXPECT_NEAR(s1, tau, 4 * exact / std::sqrt(reps) + 0.01 * tau * sigma);
}
