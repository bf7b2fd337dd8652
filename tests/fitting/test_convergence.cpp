// The particles' speed-against-accuracy ladder (fitting/convergence.hpp) on synthetic point
// series with known answers: each point's A_c(t) is its exact quintic mode at a known sigma and
// omega_c plus white noise of known size, so the error of a mean over L time units is
// noise / sqrt(L / dt), the quintic fit recovers sigma and omega_c within its errors, and the
// ladder's cost is the wall rate times the simulated time. Also the straight-line fit of
// lambda_c(Sigma) (report/particle_data.hpp) on an exact line.
#include <cmath>

#include <gtest/gtest.h>

#include "common/rng.hpp"
#include "continuum/stationary/stationary.hpp"
#include "fitting/convergence.hpp"
#include "fitting/report/particle_data.hpp"

namespace {

using lf::fitting::PointSeries;

std::vector<PointSeries> synthetic_points(double sigma, double omega_c, double noise, double L, double dt) {
  std::vector<PointSeries> pts;
  lf::Rng rng(7, 0);
  for (int i = 0; i < 13; ++i) {
    PointSeries p;
    p.omega = 31.0 + 0.5 * i;
    p.t0 = 100.0;
    p.wall_per_time = 0.04;
    const double a = lf::stationary::mode(lf::stationary::Model::Quintic, (p.omega - omega_c) / omega_c, sigma);
    for (double t = p.t0; t <= p.t0 + L + 1e-9; t += dt) {
      p.t.push_back(t);
      p.A.push_back(a + noise * rng.normal());
    }
    pts.push_back(std::move(p));
  }
  return pts;
}

TEST(Convergence, ErrorsFallAsTheSquareRootOfTimeAndTheFitRecoversTheTruth) {
  const double sigma = 8e-4, omega_c = 33.4, noise = 2e-3, L = 2000.0, dt = 0.5;
  const auto pts = synthetic_points(sigma, omega_c, noise, L, dt);
  const auto rungs = lf::fitting::convergence_ladder(pts, omega_c, 4);
  ASSERT_EQ(rungs.size(), 4u);
  for (std::size_t k = 0; k < rungs.size(); ++k) {
    const auto& r = rungs[k];
    EXPECT_NEAR(r.L, L / std::pow(2.0, static_cast<double>(k)), 1e-9);
    // 13 points, each (t0 + L) x 0.04 wall seconds per unit
    EXPECT_NEAR(r.wall_seconds, 13 * 0.04 * (100.0 + r.L), 1e-9);
    // white noise: the blocking error of the mean is noise / sqrt(n), n = L / dt + 1
    const double expect = noise / std::sqrt(r.L / dt + 1);
    EXPECT_NEAR(r.A_ref_err / expect, 1.0, 0.35) << "rung " << k;
    ASSERT_TRUE(r.fitted) << r.why;
    EXPECT_LT(std::abs(r.sigma - sigma), 3 * r.sigma_err) << "rung " << k;
    EXPECT_LT(std::abs(r.omega_c - omega_c), 3 * r.omega_c_err) << "rung " << k;
  }
  // a quarter of the time: twice the error of sigma (within the spread of one sample)
  EXPECT_NEAR(rungs[2].sigma_err / rungs[0].sigma_err, 2.0, 0.5);
}

TEST(Convergence, TooFewPointsGiveNoFitButSayWhy) {
  auto pts = synthetic_points(8e-4, 33.4, 2e-3, 400.0, 0.5);
  pts.resize(3);
  const auto rungs = lf::fitting::convergence_ladder(pts, 33.4, 2);
  ASSERT_EQ(rungs.size(), 2u);
  EXPECT_FALSE(rungs[0].fitted);
  EXPECT_FALSE(rungs[0].why.empty());
}

TEST(LambdaSigmaFit, ExactLineWeightedAndNot) {
  const std::vector<double> x{40, 44, 48, 52}, y{30 + 0.5 * 40, 30 + 0.5 * 44, 30 + 0.5 * 48, 30 + 0.5 * 52};
  for (const auto& err : {std::vector<double>{}, std::vector<double>{1.0, 2.0, 1.0, 3.0}}) {
    const auto f = lf::fitting::report::fit_line(x, y, err);
    EXPECT_NEAR(f["a"].get<double>(), 30.0, 1e-9);
    EXPECT_NEAR(f["b"].get<double>(), 0.5, 1e-12);
    EXPECT_NEAR(f["chi2"].get<double>(), 0.0, 1e-12);
  }
  // known standard error of the slope with unit weights: 1 / sqrt(sum (x - mean)^2) = 1/sqrt(80)
  const auto f = lf::fitting::report::fit_line(x, {1, 0, 2, 1}, {1, 1, 1, 1});
  EXPECT_NEAR(f["b_err"].get<double>(), 1.0 / std::sqrt(80.0), 1e-12);
  EXPECT_TRUE(lf::fitting::report::fit_line({1, 2}, {1, 2}, {}).contains("error"));
}

}  // namespace
