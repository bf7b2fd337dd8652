// Dealiasing: with grid.dealias = half, the pseudo-spectral cubic term of a state limited to
// |m| < N/4 equals the exact convolution sum_{p+q+r=m} w^_p w^_q w^_r on the kept modes
// (brute force here); without dealiasing the aliases show up.
#include <gtest/gtest.h>

#include <complex>
#include <numbers>

#include "common/rng.hpp"
#include "continuum/sh/semilinear.hpp"

namespace {
using namespace lf::sh;

// -(w^3)_m for m = 0 .. M-1 of a state with modes |m| < K.
std::vector<cplx> exact_cube(const std::vector<cplx>& half, std::size_t N, std::size_t K, long M) {
  // full spectrum c_m, m in (-K, K)
  auto c = [&](long m) -> cplx {
    if (std::labs(m) >= static_cast<long>(K)) return 0.0;
    return m >= 0 ? half[m] : std::conj(half[-m]);
  };
  std::vector<cplx> out(N / 2 + 1, 0.0);
  const long k = static_cast<long>(K);
  for (long m = 0; m < M; ++m)
    for (long p = -k + 1; p < k; ++p)
      for (long q = -k + 1; q < k; ++q) out[m] -= c(p) * c(q) * c(m - p - q);
  return out;
}

TEST(Dealias, HalfRuleMakesTheCubicAliasFree) {
  const std::size_t N = 32, K = N / 4;
  SwiftHohenberg model(0.1, 1.0, 0.0);
  Grid g{8 * std::numbers::pi, N};
  lf::Rng rng(3, 0);
  std::vector<cplx> w(N / 2 + 1, 0.0);
  w[0] = rng.normal();
  for (std::size_t m = 1; m < K; ++m) w[m] = cplx(rng.normal(), rng.normal());
  const auto truth = exact_cube(w, N, K, static_cast<long>(K));

  Semilinear half(model, g, Dealias::Half, Planner::Estimate);
  std::vector<cplx> nl(w.size());
  half.nonlinear(w.data(), nl.data());
  for (std::size_t m = 0; m < w.size(); ++m) {
    if (m < K) {
      EXPECT_LT(std::abs(nl[m] - truth[m]), 1e-12) << m;
    } else {
      EXPECT_EQ(nl[m], cplx(0.0)) << m;
    }
  }
  Semilinear none(model, g, Dealias::None, Planner::Estimate);
  none.nonlinear(w.data(), nl.data());
  // the band itself is exact here (3(K-1) - N < -(K-1)), but modes between K and N/2 carry
  // the aliases of modes above N/2, which feed back on the next step
  const auto full = exact_cube(w, N, K, static_cast<long>(N / 2 + 1));
  double band = 0, worst = 0;
  for (std::size_t m = 0; m < K; ++m) band = std::max(band, std::abs(nl[m] - full[m]));
  for (std::size_t m = K; m <= N / 2; ++m) worst = std::max(worst, std::abs(nl[m] - full[m]));
  EXPECT_LT(band, 1e-12);
  EXPECT_GT(worst, 1e-3) << "without dealiasing, modes above N/2 alias into K <= m <= N/2";
}

}  // namespace
