// phi-functions and ETDRK4 weights against independent truth: Taylor series
// phi_l(z) = sum_k z^k/(k+l)! near 0 and the closed forms in long double away from 0.
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/sh/phi.hpp"

namespace {

long double taylor_phi(int l, long double z) {
  long double term = 1.0L, fact = 1.0L;
  for (int i = 1; i <= l; ++i) fact *= i;
  term = 1.0L / fact;  // z^0 / l!
  long double s = 0.0L;
  for (int k = 0; k < 40; ++k) {
    s += term;
    term *= z / static_cast<long double>(k + l + 1);
  }
  return s;
}

long double closed_phi(int l, long double z) {
  long double e = std::exp(z), p = e;
  long double fact = 1.0L;
  for (int i = 1; i <= l; ++i) {
    p = (p - 1.0L / fact) / z;
    fact *= i;
  }
  return p;
}

long double truth(int l, double z) {
  return std::abs(z) < 2.0 ? taylor_phi(l, z) : closed_phi(l, z);
}

TEST(Phi, MatchesTaylorAndClosedFormEverywhere) {
  for (double z : {-1e4, -300.0, -40.0, -3.0, -1.0, -0.6, -0.49, -0.2, -1e-3, -1e-8, 0.0, 1e-9,
                   1e-4, 0.1, 0.3, 0.49, 0.51, 1.0, 2.5, 10.0}) {
    const double p[3] = {lf::sh::phi1(z), lf::sh::phi2(z), lf::sh::phi3(z)};
    for (int l = 1; l <= 3; ++l) {
      const long double t = truth(l, z);
      EXPECT_NEAR(p[l - 1] / static_cast<double>(t), 1.0, 2e-14) << "phi" << l << "(" << z << ")";
    }
  }
}

TEST(Phi, Etdrk4WeightsAreTheKassamTrefethenCombinations) {
  for (double z : {-5000.0, -20.0, -1.0, -0.3, -1e-6, 0.0, 1e-3, 0.4, 2.0}) {
    const auto w = lf::sh::etdrk4_weights(z);
    const long double p1 = truth(1, z), p2 = truth(2, z), p3 = truth(3, z);
    const long double f1 = p1 - 3 * p2 + 4 * p3, f2 = p2 - 2 * p3, f3 = 4 * p3 - p2;
    const auto rel = [](double a, long double b) {
      return std::abs(a - static_cast<double>(b)) / std::max(1e-300, std::abs(static_cast<double>(b)));
    };
    // f1 for z -> -inf cancels at leading order, so its relative accuracy is ~ |z| eps
    const double tol = 2e-14 * std::max(1.0, std::abs(z));
    EXPECT_LT(rel(w.f1, f1), tol) << z;
    EXPECT_LT(rel(w.f2, f2), tol) << z;
    EXPECT_LT(rel(w.f3, f3), tol) << z;
    EXPECT_LT(rel(w.q, 0.5L * truth(1, 0.5 * z)), 2e-14) << z;
    EXPECT_DOUBLE_EQ(w.e, std::exp(z));
  }
}

}  // namespace
