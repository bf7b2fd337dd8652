// Without noise and nonlinearity every Fourier mode grows as exp(lambda(k) t),
// lambda(k) = eps - (k_c^2 - k^2)^2: to round-off for the schemes exact on the linear part
// (ETD1, ETDRK4); as R(lambda dt)^n with the schemes' textbook amplification factors
// (written out here) for IMEX Euler and RK4.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "sh_test_util.hpp"

namespace {
using namespace lf::sh;

struct Case {
  const char* scheme;
  double dt;
};

void check_linear(const Case& c, double (*growth)(double z, int n, double lam, double T)) {
  const double eps = 0.1, kc = 1.0, L = 8 * std::numbers::pi;
  SwiftHohenberg model(eps, kc, 0.0, /*g=*/0.0);
  Solver s(model, test::options(L, 64, c.scheme, c.dt));
  s.set_random_state(0.1);
  const std::vector<cplx> w0 = s.spectrum();
  const double T = 10.0;
  const int n = static_cast<int>(test::steps_for(T, c.dt));
  s.advance(n);
  double worst = 0.0;
  for (std::size_t m = 0; m < w0.size(); ++m) {
    const double k = 2 * std::numbers::pi * m / L;
    const double lam = eps - (kc * kc - k * k) * (kc * kc - k * k);
    const std::complex<double> expect = w0[m] * growth(lam * c.dt, n, lam, T);
    if (std::abs(expect) < 1e-250) {
      EXPECT_LT(std::abs(s.spectrum()[m]), 1e-250);
      continue;
    }
    const double rel = std::abs(s.spectrum()[m] - expect) / std::abs(expect);
    // n roundings of e^z (each with relative error ~ |z| eps_mach) plus that of exp(lam T)
    const double tol = 4e-16 * (n + 1) * (1.0 + std::abs(lam * c.dt));
    EXPECT_LT(rel, tol) << c.scheme << " mode " << m << " lambda " << lam;
    worst = std::max(worst, rel / tol);
  }
  ::testing::Test::RecordProperty("worst_relative_to_tolerance", std::to_string(worst));
}

double exact(double, int, double lam, double T) { return std::exp(lam * T); }
double imex(double z, int n, double, double) { return std::pow(1.0 / (1.0 - z), n); }
double rk4(double z, int n, double, double) {
  return std::pow(1.0 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24, n);
}

TEST(LinearGrowth, Etd1IsExactToRoundOff) {
  check_linear({"etd1", 0.1}, exact);
  check_linear({"etd1", 2.5}, exact);
}
TEST(LinearGrowth, Etdrk4IsExactToRoundOff) {
  check_linear({"etdrk4", 0.1}, exact);
  check_linear({"etdrk4", 2.5}, exact);
}
TEST(LinearGrowth, ImexEulerFollowsItsAmplificationFactor) { check_linear({"imex_euler", 0.05}, imex); }
TEST(LinearGrowth, Rk4FollowsItsAmplificationFactor) { check_linear({"rk4", 5e-4}, rk4); }

TEST(LinearGrowth, Rk4ApproachesTheExactGrowthAtSmallDt) {
  // sanity link between the two truths: at z -> 0, R(z)^n -> e^{lambda T}
  const double lam = 0.1, T = 10.0, dt = 5e-4;
  const int n = static_cast<int>(T / dt);
  EXPECT_NEAR(rk4(lam * dt, n, lam, T) / std::exp(lam * T), 1.0, 1e-10);
}

}  // namespace
