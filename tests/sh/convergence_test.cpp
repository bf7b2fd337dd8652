// Measured convergence order of each deterministic scheme against the adaptive SUNDIALS
// (CVODE BDF, rtol 1e-13) reference on the same discrete equations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "continuum/sh/reference.hpp"
#include "sh_test_util.hpp"

namespace {
using namespace lf::sh;

constexpr double kL = 8 * std::numbers::pi;
constexpr std::size_t kN = 16;  // k_max = 2: max|lambda| = 9, so RK4 is stable up to dt 0.3
constexpr double kT = 8.0;

std::vector<double> initial() {
  std::vector<double> w(kN);
  for (std::size_t j = 0; j < kN; ++j) {
    const double x = kL * j / kN;
    w[j] = 0.6 * std::cos(x) + 0.3 * std::sin(0.5 * x) + 0.2 * std::cos(1.5 * x + 1.0) + 0.1;
  }
  return w;
}

const std::vector<double>& reference() {
  static const std::vector<double> ref = [] {
    SwiftHohenberg model(0.1, 1.0, 0.0);
    Grid g{kL, kN};
    ReferenceOptions o;
    o.rtol = 1e-13;
    o.atol = 1e-15;
    return reference_solve(model, g, Dealias::None, initial(), kT, o);
  }();
  return ref;
}

double error(const std::string& scheme, double dt) {
  SwiftHohenberg model(0.1, 1.0, 0.0);
  Solver s(model, test::options(kL, kN, scheme, dt));
  s.set_state(initial());
  s.advance(test::steps_for(kT, dt));
  const auto w = s.real_state();
  double e = 0, r = 0;
  for (std::size_t j = 0; j < kN; ++j) {
    e += (w[j] - reference()[j]) * (w[j] - reference()[j]);
    r += reference()[j] * reference()[j];
  }
  return std::sqrt(e / r);
}

TEST(Reference, IsConvergedInItsTolerance) {
  SwiftHohenberg model(0.1, 1.0, 0.0);
  Grid g{kL, kN};
  ReferenceOptions loose;
  loose.rtol = 1e-11;
  loose.atol = 1e-13;
  const auto a = reference_solve(model, g, Dealias::None, initial(), kT, loose);
  double e = 0, r = 0;
  for (std::size_t j = 0; j < kN; ++j) {
    e += (a[j] - reference()[j]) * (a[j] - reference()[j]);
    r += reference()[j] * reference()[j];
  }
  // the global error of BDF at rtol 1e-11 bounds that of the reference at 1e-13
  EXPECT_LT(std::sqrt(e / r), 1e-9);
  std::printf("  reference: rtol 1e-11 vs 1e-13 differ by %.3e (relative L2)\n", std::sqrt(e / r));
}

// Every successive pair of dts gives an order in [lo, hi]; the finest pair, in the
// asymptotic regime, within +-0.15 of the nominal order.
void check_order(const std::string& scheme, std::vector<double> dts, double lo, double hi,
                 double nominal) {
  std::vector<double> err;
  for (double dt : dts) err.push_back(error(scheme, dt));
  for (std::size_t i = 0; i < dts.size(); ++i)
    std::printf("  %s dt %-8g error %.3e\n", scheme.c_str(), dts[i], err[i]);
  for (std::size_t i = 0; i + 1 < dts.size(); ++i) {
    const double p = std::log(err[i] / err[i + 1]) / std::log(dts[i] / dts[i + 1]);
    EXPECT_GT(p, lo) << scheme << " dt " << dts[i] << " -> " << dts[i + 1] << " errors "
                     << err[i] << " " << err[i + 1];
    EXPECT_LT(p, hi) << scheme << " dt " << dts[i] << " -> " << dts[i + 1];
  }
  const std::size_t l = dts.size() - 1;
  const double p_fine = std::log(err[l - 1] / err[l]) / std::log(dts[l - 1] / dts[l]);
  EXPECT_NEAR(p_fine, nominal, 0.15) << scheme;
  EXPECT_GT(err.back(), 1e-11) << "errors must stay well above the reference accuracy";
}

TEST(Convergence, Etdrk4IsFourthOrder) { check_order("etdrk4", {0.2, 0.1, 0.05, 0.025}, 3.7, 4.5, 4.0); }
TEST(Convergence, Rk4IsFourthOrder) { check_order("rk4", {0.1, 0.05, 0.025, 0.0125}, 3.7, 4.5, 4.0); }
TEST(Convergence, Etd1IsFirstOrder) { check_order("etd1", {0.04, 0.02, 0.01, 0.005}, 0.9, 1.1, 1.0); }
TEST(Convergence, ImexEulerIsFirstOrder) {
  check_order("imex_euler", {0.04, 0.02, 0.01, 0.005}, 0.9, 1.1, 1.0);
}

}  // namespace
