// A_c of Sec. sec:Amplitude, "the amplitude of the mode k_c in v_z(x,t)/omega": a pattern
// v_z = omega [(a/sqrt3) e^(2 pi i k x) + c.c.] has A_c = |a| (eq. eq:solution), whether it
// stands still (walls) or drifts (periodic boundaries); the fluctuation amplitude A_w of
// w = v_z - <v_z>_t sees a standing pattern only through its fluctuations.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "granular/analysis/critical_amplitude.hpp"

using namespace lf::granular::analysis;

namespace {
constexpr double kPi = std::numbers::pi;
double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
// v_z of a roll pattern of amplitude `amp` (in units of omega) at wave number k with phase
// phi(t), plus Gaussian noise of standard deviation `noise` per column and sample.
std::vector<double> rolls(std::size_t nx, std::size_t nt, double k, double omega, double amp, double noise,
                          double drift_turns) {
  std::mt19937_64 g(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<double> vz(nt * nx);
  for (std::size_t t = 0; t < nt; ++t) {
    const double phi = 0.4 + 2 * kPi * drift_turns * static_cast<double>(t) / static_cast<double>(nt);
    for (std::size_t j = 0; j < nx; ++j) {
      const double x = static_cast<double>(j) + 0.5;
      vz[t * nx + j] = omega * 2.0 * amp / std::sqrt(3.0) * std::cos(2 * kPi * k * x + phi) + noise * n01(g);
    }
  }
  return vz;
}
}  // namespace

// A standing pattern under noise: A_c is the pattern's amplitude; A_w (the quantity the
// analysis called A_c before) is only the noise, far below it.
TEST(CriticalAmplitude, StandingPatternUnderNoiseGivesItsAmplitude) {
  const std::size_t nx = 50, nt = 4000;
  const double k = 1.0 / 50, omega = 35.0, amp = 0.04, noise = 0.5;
  const auto vz = rolls(nx, nt, k, omega, amp, noise, 0.0);
  const double Ac = mean_of(mode_amplitude(vz, nx, 1.0, 0, nt, k, omega, TimeMean::Keep));
  const double Aw = mean_of(mode_amplitude(vz, nx, 1.0, 0, nt, k, omega, TimeMean::Subtract));
  // The noise adds a Rician bias: E|s + n| ~ sqrt(s^2 + var) with var = 3 noise^2 / (nx omega^2).
  const double var = 3.0 * noise * noise / (static_cast<double>(nx) * omega * omega);
  EXPECT_NEAR(Ac, std::sqrt(amp * amp + var), 0.02 * amp);
  EXPECT_LT(Aw, 0.5 * amp);  // the mean-subtracted mode holds the noise only: ~ sqrt(pi var / 4)
  EXPECT_NEAR(Aw, std::sqrt(kPi * var / 4.0), 0.1 * std::sqrt(var));
}

// A drifting pattern (periodic x): every sample has exactly the amplitude, with either mean.
TEST(CriticalAmplitude, DriftingPatternGivesTheSameAmplitude) {
  const std::size_t nx = 64, nt = 256;
  const double k = 2.0 / 64, omega = 30.0, amp = 0.07;
  const auto vz = rolls(nx, nt, k, omega, amp, 0.0, 3.0);
  for (double a : mode_amplitude(vz, nx, 1.0, 0, nt, k, omega, TimeMean::Keep)) EXPECT_NEAR(a, amp, 1e-12);
  // three whole turns of drift: the time mean is zero and A_w equals A_c
  for (double a : mode_amplitude(vz, nx, 1.0, 0, nt, k, omega, TimeMean::Subtract)) EXPECT_NEAR(a, amp, 1e-12);
}

// A static profile at another mode and a uniform offset do not leak into the mode k.
TEST(CriticalAmplitude, OtherModesAndOffsetsDoNotLeak) {
  const std::size_t nx = 40, nt = 8;
  const double k = 2.0 / 40, omega = 2.0;
  std::vector<double> vz(nt * nx);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t j = 0; j < nx; ++j) vz[t * nx + j] = 1.5 + 0.8 * std::cos(2 * kPi * 3.0 / 40 * (j + 0.5));
  for (double a : mode_amplitude(vz, nx, 1.0, 0, nt, k, omega, TimeMean::Keep)) EXPECT_NEAR(a, 0.0, 1e-13);
}

TEST(CriticalAmplitude, FluxOfAUniformBedIsTheColumnMean) {
  const std::size_t nx = 5, nt = 3;
  std::vector<double> n(nt * nx, 12.0), vz(nt * nx);
  for (std::size_t i = 0; i < vz.size(); ++i) vz[i] = 0.1 * static_cast<double>(i) - 0.5;
  const auto f = column_flux(n, vz, nx, 12.0 * nx);
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_DOUBLE_EQ(f[i], vz[i]);
  // twice the particles in a column with the same velocity: twice the flux
  n[0] = 24.0;
  EXPECT_NEAR(column_flux(n, vz, nx, 12.0 * nx + 12.0)[0], 2.0 * vz[0] * (12.0 * nx) / (12.0 * nx + 12.0), 1e-15);
}

TEST(CriticalAmplitude, BadInputIsRefused) {
  std::vector<double> v(10, 0.0);
  EXPECT_THROW(mode_amplitude(v, 5, 1.0, 0, 3, 0.1, 1.0, TimeMean::Keep), std::invalid_argument);
  EXPECT_THROW(mode_amplitude(v, 5, 1.0, 0, 2, 0.1, 0.0, TimeMean::Keep), std::invalid_argument);
  EXPECT_THROW(velocity_field_from_name("surface"), std::invalid_argument);
}
