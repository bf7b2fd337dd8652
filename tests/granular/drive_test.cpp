// The drives: shape of the bi-parabolic floor motion, and floor contact times against an
// independent brute-force root search (fine scan of the gap + bisection).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "common/rng.hpp"
#include "granular/drive.hpp"

#include "helpers.hpp"

namespace lf::granular {
namespace {

constexpr double A = 0.1, W = 33.0;

TEST(BiParabolicDrive, MatchesSineAtZerosAndExtremaWithContinuousVelocity) {
  BiParabolicDrive d(A, W);
  const double T = 2 * std::numbers::pi / W;
  for (int k = 0; k < 8; ++k) {
    const double t0 = k * T;
    EXPECT_NEAR(d.z(t0), 0.0, 1e-14);
    EXPECT_NEAR(d.z(t0 + T / 4), A, 1e-14);
    EXPECT_NEAR(d.z(t0 + T / 2), 0.0, 1e-14);
    EXPECT_NEAR(d.z(t0 + 3 * T / 4), -A, 1e-14);
    // peak velocity 8A/T = (4/pi) A omega at the zeros, 0 at the extrema
    EXPECT_NEAR(d.vz(t0), 8 * A / T, 1e-12);
    EXPECT_NEAR(d.vz(t0 + T / 2), -8 * A / T, 1e-12);
    EXPECT_NEAR(d.vz(t0 + T / 4), 0.0, 1e-12);
  }
  EXPECT_NEAR(8 * A / T, 4 / std::numbers::pi * A * W, 1e-12);
  // continuity across the joints (position and velocity), and the velocity is dz/dt
  for (int k = 1; k < 6; ++k) {
    const double tj = k * T / 2, e = 1e-9;
    EXPECT_NEAR(d.z(tj - e), d.z(tj + e), 1e-8);
    EXPECT_NEAR(d.vz(tj - e), d.vz(tj + e), 1e-6);
  }
  for (double t = 0.01; t < 2 * T; t += 0.0137) {
    const double h = 1e-6;
    EXPECT_NEAR((d.z(t + h) - d.z(t - h)) / (2 * h), d.vz(t), 1e-6);
    // acceleration +-32 A / T^2 = (8/pi^2) A omega^2, away from the joints
    const double acc = (d.vz(t + h) - d.vz(t - h)) / (2 * h);
    if (std::fmod(t, T / 2) > 1e-3 && std::fmod(t, T / 2) < T / 2 - 1e-3) {
      EXPECT_NEAR(std::abs(acc), 8 / (std::numbers::pi * std::numbers::pi) * A * W * W, 1e-4);
    }
  }
}


void compare_with_brute_force(const Drive& d, std::uint64_t seed) {
  Rng rng(seed, 0);
  const double g = 1.0;
  int found = 0;
  for (int c = 0; c < 40; ++c) {
    const double t0 = 10.0 * rng.uniform();
    const double z0 = 0.5 + d.z(t0) + 0.4 * rng.uniform() + 1e-3;
    const double vz0 = 3.0 * (2.0 * rng.uniform() - 1.0);
    auto gap = [&](double t) {
      const double s = t - t0;
      return z0 + vz0 * s - 0.5 * g * s * s - 0.5 - d.z(t);
    };
    const double expect = test::brute_contact(gap, t0, 8.0);
    // follow the engine through its rechecks, as the Simulation does
    FloorHit hit = d.next_contact(t0, z0, vz0, g);
    for (int r = 0; r < 100 && hit.recheck; ++r) {
      const double s = hit.t - t0;
      hit = d.next_contact(hit.t, z0 + vz0 * s - 0.5 * g * s * s, vz0 - g * s, g);
    }
    ASSERT_FALSE(hit.recheck);
    ASSERT_TRUE(std::isfinite(expect));
    EXPECT_NEAR(hit.t, expect, 1e-9) << "case " << c << " t0 " << t0 << " z0 " << z0 << " vz0 " << vz0;
    EXPECT_GT(gap(hit.t), -1e-9);  // never inside the floor
    ++found;
  }
  EXPECT_EQ(found, 40);
}

TEST(BiParabolicDrive, ContactTimesAgreeWithIndependentRootSearch) {
  compare_with_brute_force(BiParabolicDrive(A, W), 3);
}

TEST(SineDrive, ContactTimesAgreeWithIndependentRootSearch) {
  compare_with_brute_force(SineDrive(A, W), 4);
}

TEST(StaticFloor, FallTimeIsAnalytic) {
  StaticFloor f;
  const auto hit = f.next_contact(1.0, 2.5, 0.0, 1.0);  // drop from 2 above contact
  EXPECT_NEAR(hit.t, 1.0 + 2.0, 1e-14);
}

}  // namespace
}  // namespace lf::granular
