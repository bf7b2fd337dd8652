// A_c of Sec. sec:Amplitude: v_z = profile(x) + omega [(a/sqrt3) e^(2 pi i k x) + c.c.]
// gives A_c(t) = |a(t)| exactly (the static profile is the time mean when the phase of a
// runs evenly round the circle).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "granular/analysis/critical_amplitude.hpp"

using namespace lf::granular::analysis;

TEST(CriticalAmplitude, PureModeGivesItsAmplitude) {
  const std::size_t nx = 50, nt = 40;
  const double dx = 1.0, k = 1.0 / 50.0, omega = 33.0;
  std::vector<double> vz(nt * nx), expected(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const double mod = 0.02 + 0.01 * std::sin(0.3 * t);
    const std::complex<double> a = std::polar(mod, 2 * std::numbers::pi * t / nt);
    expected[t] = mod;
    for (std::size_t j = 0; j < nx; ++j) {
      const double x = (j + 0.5) * dx;
      const std::complex<double> e = std::polar(1.0, 2 * std::numbers::pi * k * x);
      const double w = omega * 2.0 * std::real(a / std::sqrt(3.0) * e);  // (a/sqrt3) e + c.c.
      vz[t * nx + j] = 0.3 * std::sin(0.1 * j) + w;
    }
  }
  // the mean of w over t is not exactly zero (|a| varies); it is subtracted as <v_z(x)>_t,
  // so compute the expectation with that mean removed, by brute force
  std::vector<double> mean(nx, 0.0);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t j = 0; j < nx; ++j) mean[j] += vz[t * nx + j] / nt;
  const auto A = critical_amplitude(vz, nx, dx, 0, nt, k, omega);
  ASSERT_EQ(A.size(), nt);
  for (std::size_t t = 0; t < nt; ++t) {
    std::complex<double> s(0, 0);
    for (std::size_t j = 0; j < nx; ++j)
      s += (vz[t * nx + j] - mean[j]) * std::polar(1.0, -2 * std::numbers::pi * k * (j + 0.5) * dx);
    EXPECT_NEAR(A[t], std::sqrt(3.0) * std::abs(s) / nx / omega, 1e-12);
  }
}

TEST(CriticalAmplitude, ConstantModulusIsExact) {
  const std::size_t nx = 40, nt = 16;
  const double k = 2.0 / 40.0, omega = 2.0, amp = 0.05;
  std::vector<double> vz(nt * nx);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t j = 0; j < nx; ++j) {
      const double x = j + 0.5, phi = 2 * std::numbers::pi * t / nt;
      vz[t * nx + j] = 1.0 + omega * 2.0 * amp / std::sqrt(3.0) * std::cos(2 * std::numbers::pi * k * x + phi);
    }
  for (double a : critical_amplitude(vz, nx, 1.0, 0, nt, k, omega)) EXPECT_NEAR(a, amp, 1e-13);
}

TEST(Histogram, IntegratesToOne) {
  std::vector<double> x;
  for (int i = 0; i < 1000; ++i) x.push_back(std::fmod(i * 0.618, 1.0) * 0.3);
  const auto h = histogram(x, 25);
  ASSERT_EQ(h.edges.size(), 26u);
  double integral = 0;
  for (std::size_t i = 0; i < 25; ++i) integral += h.density[i] * (h.edges[i + 1] - h.edges[i]);
  EXPECT_NEAR(integral, 1.0, 1e-12);
  EXPECT_EQ(h.edges.front(), 0.0);
  EXPECT_GE(h.edges.back(), *std::max_element(x.begin(), x.end()));
}
