// Deterministic run at eps = 0.1, k_c = 1, L = 8 pi from small random data settles on the
// stationary roll pattern. Independent truth: Newton on the Fourier-Galerkin equations of
//   0 = eps w - w^3 - (d_xx + 1)^2 w,  w = sum_{n odd} b_n cos(n x),
// with w^3 projected by an explicit triple convolution of the coefficients (no FFT), and
// the leading-order amplitude 2 sqrt(eps/3) of the amplitude equation.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <numbers>

#include "sh_test_util.hpp"

namespace {
using namespace lf::sh;

constexpr double kEps = 0.1;
constexpr int kHarmonics = 6;  // b_1, b_3, ..., b_11

// Galerkin residual: F_n = lambda(n) b_n - [w^3]_n for odd n = 1..2H-1.
Eigen::VectorXd residual(const Eigen::VectorXd& b) {
  const int K = 2 * kHarmonics - 1;  // highest harmonic
  std::vector<double> c(2 * K + 1, 0.0);  // exponential coefficients c_{-K..K}
  for (int h = 0; h < kHarmonics; ++h) {
    const int n = 2 * h + 1;
    c[K + n] = c[K - n] = 0.5 * b[h];
  }
  Eigen::VectorXd F(kHarmonics);
  for (int h = 0; h < kHarmonics; ++h) {
    const int n = 2 * h + 1;
    double cube = 0.0;  // (w^3)_n = sum_{p+q+r=n} c_p c_q c_r
    for (int p = -K; p <= K; ++p)
      for (int q = -K; q <= K; ++q) {
        const int r = n - p - q;
        if (r < -K || r > K) continue;
        cube += c[K + p] * c[K + q] * c[K + r];
      }
    const double lam = kEps - (1.0 - n * n) * (1.0 - n * n);
    F[h] = lam * b[h] - 2.0 * cube;  // cosine coefficient = 2 x exponential coefficient
  }
  return F;
}

Eigen::VectorXd newton_steady() {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(kHarmonics);
  b[0] = 2.0 * std::sqrt(kEps / 3.0);
  for (int it = 0; it < 50; ++it) {
    const Eigen::VectorXd F = residual(b);
    if (F.norm() < 1e-15) break;
    Eigen::MatrixXd J(kHarmonics, kHarmonics);
    for (int j = 0; j < kHarmonics; ++j) {
      Eigen::VectorXd bp = b, bm = b;
      const double h = 1e-6 * std::max(1e-3, std::abs(b[j]));
      bp[j] += h;
      bm[j] -= h;
      J.col(j) = (residual(bp) - residual(bm)) / (2 * h);
    }
    b -= J.fullPivLu().solve(F);
  }
  EXPECT_LT(residual(b).norm(), 1e-14);
  return b;
}

void check_scheme(const std::string& scheme, double dt, double T) {
  const Eigen::VectorXd b = newton_steady();
  const double L = 8 * std::numbers::pi;
  SwiftHohenberg model(kEps, 1.0, 0.0);
  Solver s(model, test::options(L, 64, scheme, dt, 11));
  s.set_random_state(1e-3);
  const std::size_t mode1 = 4, mode3 = 12;  // k = 1 and k = 3 on L = 8 pi
  s.advance(test::steps_for(T - 50.0, dt));
  const double a_before = std::abs(s.spectrum()[mode1]);
  s.advance(test::steps_for(50.0, dt));
  const double b1 = 2.0 * std::abs(s.spectrum()[mode1]);
  const double b3 = 2.0 * std::abs(s.spectrum()[mode3]);
  EXPECT_LT(std::abs(2 * a_before - b1), 1e-11) << scheme << ": not yet stationary";
  EXPECT_NEAR(b1 / b[0], 1.0, 1e-8) << scheme;
  EXPECT_NEAR(b3, std::abs(b[1]), 1e-8) << scheme;
  // the other modes (side bands, even harmonics) have decayed
  for (std::size_t m = 0; m < s.spectrum().size(); ++m)
    if (m % 4 != 0 || (m / 4) % 2 == 0) {
      EXPECT_LT(std::abs(s.spectrum()[m]), 1e-9) << scheme << " m=" << m;
    }
  // leading order of the amplitude equation: relative corrections O(eps)
  EXPECT_NEAR(b1 / (2.0 * std::sqrt(kEps / 3.0)), 1.0, kEps / 2) << scheme;
}

TEST(StationaryPattern, NewtonSolutionIsTheWeaklyNonlinearRoll) {
  const Eigen::VectorXd b = newton_steady();
  // b_1 = 2 sqrt(eps/3) (1 + O(eps)); b_3 ~ b_1^3 / (4 lambda(3)) < 0
  EXPECT_NEAR(b[0] / (2 * std::sqrt(kEps / 3)), 1.0, 0.05);
  EXPECT_NEAR(b[1] / (b[0] * b[0] * b[0] / 4 / (kEps - 64.0)), 1.0, 0.05);
}

TEST(StationaryPattern, Etdrk4) { check_scheme("etdrk4", 0.5, 500.0); }
TEST(StationaryPattern, Etd1) { check_scheme("etd1", 0.5, 500.0); }
TEST(StationaryPattern, ImexEuler) { check_scheme("imex_euler", 0.5, 500.0); }

}  // namespace
