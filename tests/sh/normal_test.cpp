// The ziggurat normal deviates against the normal law itself: moments, the tail beyond
// the ziggurat's r, and the Kolmogorov-Smirnov distance to Phi(x) = erfc(-x/sqrt2)/2;
// the bit trick behind its abscissa; and how the noise uses the deviates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "continuum/sh/normal.hpp"
#include "continuum/sh/solver.hpp"
#include "sh_test_util.hpp"

namespace {

TEST(Noise, AddsOneZigguratDeviatePerRealComponentInModeOrder) {
  // The reference: the per-mode loop, re of m = 0, (re, im) of 0 < m < N/2, re of N/2, from
  // one Rng(seed, 0) stream; Noise::apply must do exactly this, bit for bit, step after step.
  lf::sh::SwiftHohenberg model(-0.2, 1.0, 1e-2);
  for (const char* scheme : {"etdrk4", "imex_euler"}) {
    lf::sh::Solver s(model, lf::sh::test::options(8 * std::numbers::pi, 64, scheme, 0.1, 11));
    lf::sh::Noise noise(s.scheme(), s.problem(), lf::Rng(11, 0));
    const auto& amp = noise.amplitude();
    const std::size_t m = amp.size();
    lf::Rng g(11, 0);
    const lf::sh::Ziggurat z;
    std::vector<lf::sh::cplx> w(m, lf::sh::cplx(0.5, -0.25)), ref = w;
    w.front() = ref.front() = 0.5;
    w.back() = ref.back() = -0.5;
    for (int step = 0; step < 200; ++step) {
      noise.apply(w.data());
      ref[0] += amp[0] * z(g);
      for (std::size_t i = 1; i + 1 < m; ++i) {
        const double re = z(g), im = z(g);
        ref[i] += lf::sh::cplx(amp[i] * re, amp[i] * im);
      }
      ref[m - 1] += amp[m - 1] * z(g);
      for (std::size_t i = 0; i < m; ++i) ASSERT_EQ(w[i], ref[i]) << scheme << " step " << step << " mode " << i;
    }
  }
}

TEST(Noise, SameSeedSameNoiseOtherSeedOther) {
  lf::sh::SwiftHohenberg model(-0.2, 1.0, 1e-2);
  auto run = [&](std::uint64_t seed) {
    lf::sh::Solver s(model, lf::sh::test::options(8 * std::numbers::pi, 64, "etdrk4", 0.1, seed));
    s.advance(50);
    return s.spectrum();
  };
  const auto a = run(3), b = run(3), c = run(4);
  for (std::size_t m = 0; m < a.size(); ++m) EXPECT_EQ(a[m], b[m]) << m;
  std::size_t same = 0;
  for (std::size_t m = 0; m < a.size(); ++m) same += a[m] == c[m];
  EXPECT_LT(same, 2u);  // at most a noiseless mode could coincide
}

TEST(Ziggurat, IsStandardNormal) {
  lf::Rng g(12345, 3);
  lf::sh::Ziggurat z;
  const std::size_t n = 2'000'000;
  std::vector<double> x(n);
  double m1 = 0, m2 = 0, m4 = 0;
  std::size_t tail = 0;
  for (auto& v : x) {
    v = z(g);
    m1 += v;
    m2 += v * v;
    m4 += v * v * v * v;
    if (std::abs(v) > lf::sh::Ziggurat::kR) ++tail;
  }
  m1 /= n;
  m2 /= n;
  m4 /= n;
  EXPECT_NEAR(m1, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(m2, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4, 3.0, 5 * std::sqrt(96.0 / n));
  const double p_tail = std::erfc(lf::sh::Ziggurat::kR / std::numbers::sqrt2);
  EXPECT_NEAR(static_cast<double>(tail), n * p_tail, 5 * std::sqrt(n * p_tail));
  std::sort(x.begin(), x.end());
  double d = 0;
  for (std::size_t i = 0; i < n; i += 13) {
    const double F = 0.5 * std::erfc(-x[i] / std::numbers::sqrt2);
    d = std::max({d, std::abs(F - double(i) / n), std::abs(F - double(i + 1) / n)});
  }
  EXPECT_LT(d, 1.63 / std::sqrt(n));  // KS at the 1% level
}

TEST(Ziggurat, AbscissaIsTheTop52BitsOnMinusOneToOne) {
  lf::Rng g(8, 0);
  for (int k = 0; k < 100000; ++k) {
    const std::uint64_t w = k < 2 ? (k == 0 ? 0ull : ~0ull) : g.next();
    const double u = static_cast<double>(static_cast<std::int64_t>(w >> 12) - (1ll << 51)) * 0x1.0p-51;
    ASSERT_EQ(lf::sh::Ziggurat::abscissa(w), u) << w;
  }
}

TEST(Ziggurat, TablesCloseTheLayers) {
  lf::sh::Ziggurat z;
  const auto& t = z.x_table();
  EXPECT_DOUBLE_EQ(t[1], lf::sh::Ziggurat::kR);
  for (int i = 1; i < 256; ++i) EXPECT_GT(t[i], t[i + 1]);
  EXPECT_LT(t[255], 0.3);  // the top layer is a thin cap near the mode
}

}  // namespace
