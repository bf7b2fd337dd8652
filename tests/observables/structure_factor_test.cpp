// S(k) of Sec. sec:StaticStructure against exact results and against a brute-force direct
// sum written here (two passes: <n^>_t first, then the mean of |n^ - <n^>|^2; no FFT, no
// reference profile). A density wave of amplitude a at k0 whose phase runs evenly through
// [0, 2 pi) has <n^> = 0 and S(k) = (a / 2)^2 (|D(k - k0)|^2 + |D(k + k0)|^2) / N with the
// Dirichlet kernel D(q) = sum_j e^(2 pi i q x_j); at a harmonic k0 = m / l_x that is
// (a n_x / 2)^2 / N at k0 and 0 at the other harmonics. Uncorrelated particles (N fixed,
// multinomial columns) give exactly S(k) = 1 - |D(k) / n_x|^2 in expectation: 1 at the
// harmonics, less in between.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "common/rng.hpp"
#include "granular/analysis/structure_factor.hpp"

using namespace lf::granular::analysis;

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;

// Direct two-pass S(k) over counts [t][x], x_j = (j + 1/2) dx.
double brute_S(const std::vector<double>& n, std::size_t nx, double dx, double k, double N) {
  const std::size_t nt = n.size() / nx;
  std::vector<std::complex<double>> nh(nt);
  std::complex<double> mean = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    for (std::size_t j = 0; j < nx; ++j) nh[t] += n[t * nx + j] * std::polar(1.0, -kTwoPi * k * (j + 0.5) * dx);
    mean += nh[t] / static_cast<double>(nt);
  }
  double s = 0;
  for (const auto& c : nh) s += std::norm(c - mean);
  return s / static_cast<double>(nt) / N;
}

double dirichlet2(double q, std::size_t nx, double dx) {
  std::complex<double> d = 0;
  for (std::size_t j = 0; j < nx; ++j) d += std::polar(1.0, kTwoPi * q * (j + 0.5) * dx);
  return std::norm(d);
}

// n(x, t) = n0 + a cos(2 pi k0 x + phi_t), phi_t = 2 pi turns t / nt (evenly through whole turns)
std::vector<double> rotating_wave(std::size_t nx, std::size_t nt, double dx, double n0, double a, double k0,
                                  int turns = 1) {
  std::vector<double> n(nt * nx);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t j = 0; j < nx; ++j)
      n[t * nx + j] = n0 + a * std::cos(kTwoPi * k0 * (j + 0.5) * dx + kTwoPi * turns * t / nt);
  return n;
}

// the maximum of f on [lo, hi] by a dense scan then golden-section (f unimodal near it)
std::pair<double, double> dense_max(const auto& f, double lo, double hi, int n) {
  double best = lo, fb = f(lo);
  for (int i = 1; i <= n; ++i) {
    const double k = lo + (hi - lo) * i / n, v = f(k);
    if (v > fb) { fb = v; best = k; }
  }
  double a = std::max(lo, best - (hi - lo) / n), b = std::min(hi, best + (hi - lo) / n);
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 80; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (f(c) > f(d)) b = d; else a = c;
  }
  return {0.5 * (a + b), f(0.5 * (a + b))};
}
}  // namespace

TEST(StructureFactor, TravellingDensityWaveGivesExactPeak) {
  const std::size_t nx = 500, nt = 64;
  const double dx = 0.1, n0 = 6.0, a = 1.5;
  const auto n = rotating_wave(nx, nt, dx, n0, a, 1.0 / 50.0);  // lambda = 50: two rolls, narrow box
  const double N = n0 * nx, exact = std::pow(a * nx / 2.0, 2) / N;
  StructureFactor sf(nx, dx);
  const auto r = sf.compute(n, 0, nt, N);
  ASSERT_EQ(r.k.size(), nx / 2);
  EXPECT_NEAR(r.S[0], exact, 1e-9 * exact);
  for (std::size_t m = 1; m < r.k.size(); ++m) EXPECT_NEAR(r.S[m], 0.0, 1e-9 * exact) << m;
  EXPECT_NEAR(r.k_c_harmonic, 1.0 / 50.0, 1e-15);
  EXPECT_NEAR(r.S_m_harmonic, exact, 1e-9 * exact);
  // the continuous curve peaks at the harmonic too (the image term's slope vanishes there);
  // the parabola through the grid points is off by the image term's asymmetry (0.5% of a
  // grid step here)
  EXPECT_TRUE(r.k_c_interior);
  EXPECT_NEAR(r.k_c, 1.0 / 50.0, 0.01 / (8 * 50.0));
  EXPECT_NEAR(r.S_m, exact, 1e-5 * exact);
}

// The continuous curve against the brute-force sum and the analytic Dirichlet shape, at a
// non-harmonic k0 that the harmonics cannot represent: 1.5 / l_x (between the narrow box's
// 0.02 and 0.04) and 0.014 (between the EBC half-mode 0.01 and 0.02).
TEST(StructureFactor, NonHarmonicWavePeaksWhereItIs) {
  const std::size_t nx = 50, nt = 96;
  const double dx = 1.0, lx = 50.0, n0 = 60.0, a = 4.0, N = n0 * nx;
  for (const double k0 : {1.5 / lx, 0.014}) {
    const auto n = rotating_wave(nx, nt, dx, n0, a, k0);
    StructureFactor sf(nx, dx);
    const auto r = sf.compute(n, 0, nt, N, 0.1);
    // the curve: every grid point against the direct sum and the closed form
    ASSERT_FALSE(r.k_fine.empty());
    EXPECT_NEAR(r.k_fine.front(), 0.25 / lx, 1e-15);  // default k_min = 1/(4 l_x)
    EXPECT_NEAR(r.k_fine.back(), 0.1, 1e-12);
    EXPECT_NEAR(r.k_fine[1] - r.k_fine[0], 1.0 / (8 * lx), 1e-15);
    for (std::size_t i = 0; i < r.k_fine.size(); ++i) {
      const double k = r.k_fine[i];
      const double closed = a * a / 4 * (dirichlet2(k - k0, nx, dx) + dirichlet2(k + k0, nx, dx)) / N;
      EXPECT_NEAR(r.S_fine[i], brute_S(n, nx, dx, k, N), 1e-9 * r.S_m) << k;
      EXPECT_NEAR(r.S_fine[i], closed, 1e-9 * r.S_m) << k;
    }
    // the harmonics are grid points of the curve
    for (std::size_t m = 0; m < 5; ++m) EXPECT_DOUBLE_EQ(r.S[m], r.S_fine[8 * (m + 1) - 2]);
    // the maximum of the exact curve (near k0; the image term at -k0 moves it a little)
    const auto exact = dense_max(
        [&](double k) { return a * a / 4 * (dirichlet2(k - k0, nx, dx) + dirichlet2(k + k0, nx, dx)) / N; },
        0.25 / lx, 0.1, 2000);
    EXPECT_NEAR(exact.first, k0, 0.1 / lx);
    EXPECT_TRUE(r.k_c_interior);
    const double step = 1.0 / (8 * lx);
    EXPECT_NEAR(r.k_c, exact.first, 0.1 * step) << k0;
    EXPECT_NEAR(r.S_m, exact.second, 0.01 * exact.second) << k0;
    // the harmonics alone would put it on 0.02 or 0.04
    EXPECT_GT(std::abs(r.k_c_harmonic - k0), 0.25 / lx);
  }
}

// Walls pin the phase: a fixed pattern at k0 = 0.7 / l_x whose amplitude fluctuates in time,
// n = n0 + s(t) cos(2 pi k0 x) + a static non-harmonic profile, plus multinomial noise. The
// curve matches the direct sum everywhere, and its maximum that of the direct sum.
TEST(StructureFactor, FluctuatingPinnedModeMatchesTheDirectSum) {
  const std::size_t nx = 50, nt = 400;
  const double dx = 1.0, lx = 50.0, k0 = 0.7 / lx;
  lf::Rng rng(21, 0);
  std::vector<double> n(nt * nx);
  for (std::size_t t = 0; t < nt; ++t) {
    const double s = 5.0 * rng.normal();
    for (std::size_t j = 0; j < nx; ++j) {
      const double x = (j + 0.5) * dx;
      n[t * nx + j] = 40.0 + 3.0 * std::cos(kTwoPi * 0.37 * x / lx) + s * std::cos(kTwoPi * k0 * x) + rng.normal();
    }
  }
  double N = 0;
  for (std::size_t j = 0; j < nx; ++j) N += n[j];
  StructureFactor sf(nx, dx);
  const auto r = sf.compute(n, 0, nt, N, 0.1);
  for (std::size_t i = 0; i < r.k_fine.size(); ++i)
    EXPECT_NEAR(r.S_fine[i], brute_S(n, nx, dx, r.k_fine[i], N), 1e-9 * r.S_m) << r.k_fine[i];
  const auto exact = dense_max([&](double k) { return brute_S(n, nx, dx, k, N); }, 0.25 / lx, 0.1, 300);
  EXPECT_NEAR(r.k_c, exact.first, 0.1 / (8 * lx));
  EXPECT_NEAR(r.S_m, exact.second, 0.01 * exact.second);
}

// A static profile at any k (a harmonic, a non-harmonic cosine, a ramp) has no fluctuation.
TEST(StructureFactor, StaticModulationIsSubtracted) {
  const std::size_t nx = 50, nt = 10;
  std::vector<double> n(nt * nx);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t j = 0; j < nx; ++j)
      n[t * nx + j] = 10 + 3 * std::cos(kTwoPi * 2 * (j + 0.5) / nx) + 2 * std::cos(kTwoPi * 0.013 * j) + 0.1 * j;
  StructureFactor sf(nx, 1.0);
  const auto r = sf.compute(n, 0, nt, 500);
  for (double s : r.S) EXPECT_NEAR(s, 0.0, 1e-9);
  for (double s : r.S_fine) EXPECT_NEAR(s, 0.0, 1e-9);
}

TEST(StructureFactor, UncorrelatedParticlesFollowTheMultinomialCurve) {
  const std::size_t nx = 64, nt = 4000, N = 600;
  const double dx = 1.0, lx = 64.0;
  lf::Rng rng(7, 0);
  std::vector<double> n(nt * nx, 0.0);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t p = 0; p < N; ++p) n[t * nx + static_cast<std::size_t>(rng.uniform() * nx)] += 1;
  StructureFactor sf(nx, dx);
  const auto r = sf.compute(n, 0, nt, N, 0.0);
  // multinomial: S(k) = 1 exactly in expectation at the harmonics; the error is ~ 1 / sqrt(nt)
  double mean = 0;
  for (double s : r.S) {
    EXPECT_NEAR(s, 1.0, 0.1);
    mean += s / r.S.size();
  }
  EXPECT_NEAR(mean, 1.0, 0.02);
  // between the harmonics, 1 - |D(k)/n_x|^2 (0.19 at k = 1/(4 l_x)): the mean over t matters
  ASSERT_NEAR(r.k_fine.back(), 0.5, 1e-12);  // k_max = 0: up to the columns' Nyquist
  double dev = 0;
  std::size_t cnt = 0;
  for (std::size_t i = 0; i < r.k_fine.size() && r.k_fine[i] < 4.0 / lx; ++i) {
    const double expect = 1.0 - dirichlet2(r.k_fine[i], nx, dx) / (nx * nx);
    EXPECT_NEAR(r.S_fine[i], expect, 0.1) << r.k_fine[i];
    dev += r.S_fine[i] - expect;
    ++cnt;
  }
  EXPECT_NEAR(r.S_fine.front(), 1.0 - dirichlet2(0.25 / lx, nx, dx) / (nx * nx), 0.05);
  EXPECT_NEAR(dev / cnt, 0.0, 0.02);
}

// k_c is searched in k <= k_max only: a stronger wave at k = 0.3 (beyond the default cut,
// where the dense bed's packing would show) is ignored, and found when the cut is lifted.
// (It turns twice as fast, so the two waves are uncorrelated over the run.)
TEST(StructureFactor, KMaxCutIgnoresAStrongerPeakAbove) {
  const std::size_t nx = 100, nt = 64;
  const double dx = 1.0, lx = 100.0;
  auto n = rotating_wave(nx, nt, dx, 20.0, 1.0, 0.04);
  const auto hi = rotating_wave(nx, nt, dx, 0.0, 5.0, 0.3, 2);
  for (std::size_t i = 0; i < n.size(); ++i) n[i] += hi[i];
  StructureFactor sf(nx, dx);
  const auto cut = sf.compute(n, 0, nt, 2000.0, 0.1);
  EXPECT_NEAR(cut.k_c, 0.04, 1e-3 / lx);
  EXPECT_NEAR(cut.k_c_harmonic, 0.04, 1e-15);
  EXPECT_NEAR(cut.S_m, std::pow(1.0 * nx / 2, 2) / 2000.0, 1e-6 * cut.S_m);
  EXPECT_LE(cut.k_fine.back(), 0.1 + 1e-12);
  const auto all = sf.compute(n, 0, nt, 2000.0, 0.0);
  EXPECT_NEAR(all.k_c, 0.3, 1e-3 / lx);
  EXPECT_NEAR(all.k_c_harmonic, 0.3, 1e-12);
  EXPECT_NEAR(all.S_m, std::pow(5.0 * nx / 2, 2) / 2000.0, 1e-6 * all.S_m);
  // a cut below the first harmonic still keeps it
  EXPECT_NEAR(sf.compute(n, 0, nt, 2000.0, 0.001).k_c_harmonic, 1.0 / lx, 1e-15);
}

// One pass for the run and its blocks gives what separate calls give.
TEST(StructureFactor, BlocksInOnePassEqualSeparateCalls) {
  const std::size_t nx = 50, nt = 503;
  lf::Rng rng(4, 4);
  std::vector<double> n(nt * nx);
  for (auto& v : n) v = 30 + 3 * rng.normal();
  StructureFactor sf(nx, 1.0);
  const auto b = sf.compute_blocks(n, 0, nt, 1500, 0.1, 5);
  ASSERT_EQ(b.size(), 6u);
  const auto whole = sf.compute(n, 0, nt, 1500, 0.1);
  for (std::size_t i = 0; i < whole.S_fine.size(); ++i) EXPECT_NEAR(b[0].S_fine[i], whole.S_fine[i], 1e-9);
  EXPECT_NEAR(b[0].k_c, whole.k_c, 1e-12);
  for (std::size_t p = 0; p < 5; ++p) {
    const auto one = sf.compute(n, p * nt / 5, (p + 1) * nt / 5, 1500, 0.1);
    EXPECT_NEAR(b[p + 1].S_m, one.S_m, 1e-9) << p;
    EXPECT_NEAR(b[p + 1].k_c, one.k_c, 1e-12) << p;
    for (std::size_t m = 0; m < one.S.size(); ++m) EXPECT_NEAR(b[p + 1].S[m], one.S[m], 1e-9);
  }
}
