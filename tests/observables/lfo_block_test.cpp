// Low-frequency oscillation: a z_cm(t) with a known frequency gives it back, a damped
// oscillator under red noise gives its spectral peak, red noise alone gives none.
// Block averaging: the error of the mean of an AR(1) series is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <initializer_list>
#include <numbers>

#include "common/rng.hpp"
#include "common/block_average.hpp"
#include "granular/analysis/low_frequency_oscillation.hpp"

using namespace lf;
using namespace lf::granular::analysis;

TEST(LowFrequencyOscillation, RecoversTheFrequency) {
  const double dt = 0.02, f0 = 0.37;
  lf::Rng rng(5, 0);
  std::vector<double> z;
  for (int i = 0; i < 25000; ++i) {
    const double t = i * dt;
    // the LFO, noise, and the drive at omega = 33 (which must not be picked)
    z.push_back(6.0 + 0.3 * std::sin(2 * std::numbers::pi * f0 * t + 0.4) + 0.2 * rng.normal() +
                0.5 * std::sin(33.0 * t));
  }
  const auto s = lfo_spectrum(z, dt, 33.0 / (4 * std::numbers::pi));
  ASSERT_EQ(s.reason, LfoReason::found);
  const double df = 1.0 / LfoOptions{}.segment;  // the Welch resolution
  EXPECT_NEAR(s.f[1], df, 1e-12);
  EXPECT_NEAR(s.f_peak, f0, 0.05 * df);
}

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;

// |1 - sum_k phi_k e^(-i k w)|^2
double ar_denominator(std::initializer_list<double> phi, double w) {
  std::complex<double> d = 1.0;
  int k = 1;
  for (double p : phi) d -= p * std::polar(1.0, -w * k++);
  return std::norm(d);
}

// x: AR(2) with poles r e^(+-i theta) (a damped oscillator, quality ~ pi f0 / (1 - r) dt),
// y: AR(1) red noise of correlation time tau; z = x + y. One-sided PSD of each:
// 2 sigma^2 dt / |1 - phi(e^(-i w))|^2, w = 2 pi f dt.
struct OscillatorInRedNoise {
  double dt = 0.02, f0 = 0.1, quality = 8.0, tau = 10.0, bump = 10.0;
  double r = 0, theta = 0, phi1 = 0, phi2 = 0, rho = 0, s1 = 1.0, s2 = 0;
  OscillatorInRedNoise() {
    theta = kTwoPi * f0 * dt;
    r = std::exp(-std::numbers::pi * f0 * dt / quality);
    phi1 = 2 * r * std::cos(theta);
    phi2 = -r * r;
    rho = std::exp(-dt / tau);
    // the oscillator's PSD at f0 is `bump` times the red noise's
    s2 = s1 * std::sqrt(bump * ar_denominator({phi1, phi2}, theta) / ar_denominator({rho}, theta));
  }
  double psd(double f) const {
    const double w = kTwoPi * f * dt;
    return 2 * dt * (s2 * s2 / ar_denominator({phi1, phi2}, w) + s1 * s1 / ar_denominator({rho}, w));
  }
  std::vector<double> series(std::size_t n, lf::Rng& rng, bool with_oscillator = true) const {
    std::vector<double> z(n);
    double x1 = 0, x2 = 0, y = 0;
    for (std::size_t i = 0; i < n + 5000; ++i) {  // 5000 steps to forget the start
      const double x = phi1 * x1 + phi2 * x2 + s2 * rng.normal();
      x2 = x1;
      x1 = x;
      y = rho * y + s1 * rng.normal();
      if (i >= 5000) z[i - 5000] = 3.0 + (with_oscillator ? x : 0.0) + y;
    }
    return z;
  }
};
}  // namespace

// The bump's frequency (the maximum of the exact PSD near f0) within the resolution.
TEST(LowFrequencyOscillation, BumpUnderRedNoiseGivesItsFrequency) {
  const OscillatorInRedNoise p;
  double f_true = 0.05, best = 0;
  for (double f = 0.05; f < 0.2; f += 1e-5)
    if (p.psd(f) > best) {
      best = p.psd(f);
      f_true = f;
    }
  EXPECT_NEAR(f_true, p.f0, 0.01);
  const double df = 1.0 / LfoOptions{}.segment;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    lf::Rng rng(seed, 7);
    const auto z = p.series(100000, rng);  // 2000 time units, as a sweep point
    const auto s = lfo_spectrum(z, p.dt, 30.0 / (4 * std::numbers::pi));
    ASSERT_EQ(s.reason, LfoReason::found) << seed;
    EXPECT_NEAR(s.f_peak, f_true, df) << seed;
    EXPECT_GT(s.peak_ratio, s.threshold);
  }
}

// Red noise alone, AR(1) (the floor's beta = 2) and AR(1) filtered twice (beta = 4, as steep
// as z_cm of the bed): at false-alarm probability 0.01 a series, at most 2 of 20 give a peak
// (binomial: P(> 2) = 0.001); none has a negative or edge frequency.
TEST(LowFrequencyOscillation, RedNoiseAloneGivesNoPeak) {
  const OscillatorInRedNoise p;
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    lf::Rng rng(seed, 9);
    const auto s = lfo_spectrum(p.series(50000, rng, false), p.dt, 2.0);
    if (s.reason == LfoReason::found) ++found;
    else EXPECT_TRUE(std::isnan(s.f_peak));
  }
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    lf::Rng rng(seed, 10);
    std::vector<double> z(50000);
    double a = 0, b = 0;
    const double rho = std::exp(-p.dt / 3.0);
    for (int i = 0; i < 55000; ++i) {
      a = rho * a + rng.normal();
      b = rho * b + (1 - rho) * a;
      if (i >= 5000) z[i - 5000] = b;
    }
    const auto s = lfo_spectrum(z, p.dt, 2.0);
    EXPECT_NEAR(s.floor_beta, 4.0, 1.0) << seed;
    if (s.reason == LfoReason::found) ++found;
    else EXPECT_TRUE(std::isnan(s.f_peak));
  }
  EXPECT_LE(found, 2);
}

// A strong line on the band's lowest bin (2 df) or on its top (f_max) is not a peak inside
// the band: NaN, reason edge. (The old search returned the lowest bin, or a parabola shift
// beyond it, f < 0.)
TEST(LowFrequencyOscillation, EdgeLineIsNotAPeak) {
  const double dt = 0.02, df = 1.0 / LfoOptions{}.segment, f_max = 1.0;
  for (const double f_line : {2 * df, f_max}) {
    lf::Rng rng(3, 3);
    std::vector<double> z(60000);
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = std::sin(kTwoPi * f_line * i * dt) + 0.1 * rng.normal();
    const auto s = lfo_spectrum(z, dt, f_max);
    EXPECT_EQ(s.reason, LfoReason::edge) << f_line;
    EXPECT_TRUE(std::isnan(s.f_peak)) << f_line;
  }
}

// The refinement never leaves the bin: |offset| <= 1/2, 0 unless the middle is a maximum,
// exact on a parabola.
TEST(LowFrequencyOscillation, RefinementStaysInTheBin) {
  for (double x0 : {-0.49, -0.2, 0.0, 0.3, 0.5})
    EXPECT_NEAR(parabola_vertex_offset(-(1 + x0) * (1 + x0), -x0 * x0, -(1 - x0) * (1 - x0)), x0, 1e-12);
  EXPECT_EQ(parabola_vertex_offset(5.0, 1.0, 0.5), 0.0);  // the old bug's shape: rising to the left
  EXPECT_EQ(parabola_vertex_offset(1.0, 1.0, 1.0), 0.0);
  lf::Rng rng(8, 8);
  for (int i = 0; i < 10000; ++i) {
    const double a = rng.normal(), b = rng.normal(), c = rng.normal();
    const double o = parabola_vertex_offset(a, b, c);
    ASSERT_LE(std::abs(o), 0.5);
    if (b < a || b < c) {
      ASSERT_EQ(o, 0.0);
    }
  }
}

TEST(BlockAverage, AR1ErrorOfTheMean) {
  const double rho = 0.9;
  const std::size_t n = 1 << 18;
  lf::Rng rng(1, 2);
  std::vector<double> x(n);
  double s = 0;
  for (auto& v : x) {
    s = rho * s + std::sqrt(1 - rho * rho) * rng.normal();
    v = 2.0 + s;
  }
  const auto r = block_mean(x);
  const double exact = std::sqrt((1 + rho) / (1 - rho) / n);  // unit variance, large n
  EXPECT_NEAR(r.mean, 2.0, 5 * exact);
  EXPECT_NEAR(r.error, exact, 0.2 * exact);
  // independent samples: plain standard error
  std::vector<double> y(4096);
  for (auto& v : y) v = rng.normal();
  EXPECT_NEAR(block_mean(y).error, 1.0 / 64.0, 0.25 / 64.0);
}

TEST(BlockAverage, OverBlocks) {
  const std::vector<double> v{1, 2, 3, 4, NAN};
  const auto r = over_blocks(v);
  EXPECT_DOUBLE_EQ(r.mean, 2.5);
  EXPECT_NEAR(r.error, std::sqrt(5.0 / 3.0 / 4.0), 1e-15);
  EXPECT_EQ(r.blocks, 4u);
}
