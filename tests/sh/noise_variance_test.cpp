// At eps < 0, without the cubic term, each Fourier mode is an Ornstein-Uhlenbeck process
// whose real components have stationary variance q_m / (2 |lambda(k_m)|), with
// q_m = eta'/(2L) for 0 < k < Nyquist and eta'/L for the real modes k = 0 and Nyquist
// (where the imaginary part is identically 0). Checked within 2% for every scheme, at a
// small dt and at a large stable dt.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sh_test_util.hpp"

namespace {
using namespace lf::sh;

void check_variance(const std::string& scheme, double dt, double T) {
  const double eps = -2.0, kc = 1.0, eta = 0.3, L = 4 * std::numbers::pi;
  const std::size_t N = 16, M = N / 2 + 1;
  SwiftHohenberg model(eps, kc, eta, /*g=*/0.0);
  Solver s(model, test::options(L, N, scheme, dt, 2024));
  s.advance(test::steps_for(10.0, dt));  // burn-in: 20 relaxation times of the slowest mode
  std::vector<double> sum_re(M, 0.0), sum_im(M, 0.0);
  const std::size_t n = test::steps_for(T, dt);
  for (std::size_t i = 0; i < n; ++i) {
    s.step();
    for (std::size_t m = 0; m < M; ++m) {
      sum_re[m] += std::norm(s.spectrum()[m].real());
      sum_im[m] += std::norm(s.spectrum()[m].imag());
    }
  }
  for (std::size_t m = 0; m < M; ++m) {
    const double k = 2 * std::numbers::pi * m / L;
    const double lam = eps - (kc * kc - k * k) * (kc * kc - k * k);
    const bool real_mode = (m == 0 || m == N / 2);
    const double q = real_mode ? eta / L : eta / (2 * L);
    const double expect = q / (2 * std::abs(lam));
    const double measured = real_mode ? sum_re[m] / n : 0.5 * (sum_re[m] + sum_im[m]) / n;
    EXPECT_NEAR(measured / expect, 1.0, 0.02) << scheme << " dt=" << dt << " mode " << m;
    if (real_mode) {
      EXPECT_EQ(sum_im[m], 0.0) << "real mode " << m << " got an imaginary part";
    }
  }
}

TEST(NoiseVariance, Etd1SmallAndLargeDt) {
  check_variance("etd1", 0.05, 2e4);
  check_variance("etd1", 1.0, 1e5);
}
TEST(NoiseVariance, Etdrk4SmallAndLargeDt) {
  check_variance("etdrk4", 0.05, 2e4);
  check_variance("etdrk4", 1.0, 1e5);
}
TEST(NoiseVariance, ImexEulerSmallAndLargeDt) {
  check_variance("imex_euler", 0.05, 2e4);
  check_variance("imex_euler", 1.0, 1e5);
}
TEST(NoiseVariance, Rk4NearItsStabilityLimit) {
  // max|lambda| = 2 + 15^2 = 227: stable for dt < 0.01227
  check_variance("rk4", 0.012, 2e4);
}

}  // namespace
