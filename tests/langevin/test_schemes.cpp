// One step of each scheme against formulas written out here, and the exact sub-flows of
// the splitting against a brute-force RK4 integration and the analytic OU moments.
#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.hpp"
#include "continuum/langevin/normal.hpp"
#include "continuum/langevin/schemes/euler_maruyama.hpp"
#include "continuum/langevin/schemes/heun.hpp"
#include "continuum/langevin/schemes/sra1.hpp"
#include "continuum/langevin/schemes/strang_split.hpp"
#include "continuum/langevin/schemes/tamed_euler.hpp"

using namespace lf::langevin;

namespace {
Equation eq(Model m, double eps, double D) { return Equation{m, eps, D}; }
// Drift of da/dt = eps a - |a|^(2m) a, written independently of Drift<M>.
void drift(int m, double eps, double x, double y, double& fx, double& fy) {
  const double r2m = std::pow(x * x + y * y, m);
  fx = (eps - r2m) * x;
  fy = (eps - r2m) * y;
}
}  // namespace

TEST(Schemes, EulerMaruyamaOneStep) {
  const double h = 0.3, D = 0.04, eps = 0.2, x0 = 0.7, y0 = -0.4, n1 = 0.3, n2 = -1.1;
  EulerMaruyama<Drift<2>> s(eq(Model::Quintic, eps, D), h);
  double x = x0, y = y0, fx, fy;
  s.step(x, y, n1, n2);
  drift(2, eps, x0, y0, fx, fy);
  EXPECT_DOUBLE_EQ(x, x0 + h * fx + std::sqrt(D * h) * n1);
  EXPECT_DOUBLE_EQ(y, y0 + h * fy + std::sqrt(D * h) * n2);
}

TEST(Schemes, HeunOneStep) {
  const double h = 0.3, D = 0.04, eps = -0.1, x0 = 0.7, y0 = -0.4, n1 = 0.3, n2 = -1.1;
  Heun<Drift<1>> s(eq(Model::Cubic, eps, D), h);
  double x = x0, y = y0, fx, fy, gx, gy;
  s.step(x, y, n1, n2);
  const double wx = std::sqrt(D * h) * n1, wy = std::sqrt(D * h) * n2;
  drift(1, eps, x0, y0, fx, fy);
  const double px = x0 + h * fx + wx, py = y0 + h * fy + wy;
  drift(1, eps, px, py, gx, gy);
  EXPECT_NEAR(x, x0 + 0.5 * h * (fx + gx) + wx, 1e-15);
  EXPECT_NEAR(y, y0 + 0.5 * h * (fy + gy) + wy, 1e-15);
}

TEST(Schemes, SRA1OneStep) {
  // Roessler's tableau applied by hand: H = a + (3/4) h f(a) + (3/2) g I10/h,
  // a' = a + h (f(a) + 2 f(H))/3 + g dW, I10 = (h/2)(dW + dU/sqrt 3).
  const double h = 0.3, D = 0.04, eps = 0.1, x0 = 0.7, y0 = -0.4;
  const double n1 = 0.3, n2 = -1.1, n3 = 0.8, n4 = 0.25;
  SRA1<Drift<2>> s(eq(Model::Quintic, eps, D), h);
  double x = x0, y = y0, fx, fy, gx, gy;
  s.step(x, y, n1, n2, n3, n4);
  const double g = std::sqrt(D), dWx = std::sqrt(h) * n1, dWy = std::sqrt(h) * n2;
  const double Ix = 0.5 * h * (dWx + std::sqrt(h) * n3 / std::sqrt(3.0));
  const double Iy = 0.5 * h * (dWy + std::sqrt(h) * n4 / std::sqrt(3.0));
  drift(2, eps, x0, y0, fx, fy);
  const double Hx = x0 + 0.75 * h * fx + 1.5 * g * Ix / h, Hy = y0 + 0.75 * h * fy + 1.5 * g * Iy / h;
  drift(2, eps, Hx, Hy, gx, gy);
  EXPECT_NEAR(x, x0 + h * (fx / 3 + 2 * gx / 3) + g * dWx, 1e-15);
  EXPECT_NEAR(y, y0 + h * (fy / 3 + 2 * gy / 3) + g * dWy, 1e-15);
}

TEST(Schemes, TamedEulerIncrementIsBounded) {
  // From |a| = 10 the quintic drift is 1e5; the tamed increment stays below 1.
  TamedEuler<Drift<2>> s(eq(Model::Quintic, 0.1, 1e-3), 1.0);
  double x = 10.0, y = 0.0;
  s.step(x, y, 0.0, 0.0);
  EXPECT_GT(x, 9.0);
  EXPECT_LT(x, 10.0);
  // And for a small drift it is Euler's to first order.
  TamedEuler<Drift<1>> t(eq(Model::Cubic, 0.1, 1e-3), 1e-4);
  double u = 0.5, v = 0.0, fx, fy;
  t.step(u, v, 0.0, 0.0);
  drift(1, 0.1, 0.5, 0.0, fx, fy);
  EXPECT_NEAR(u, 0.5 + 1e-4 * fx, 1e-9);
}

TEST(Schemes, RadialFlowMatchesRK4) {
  // Noise off, eps = 0: one split step is the exact flow of da/dt = -|a|^(2m) a over h.
  for (int m : {1, 2}) {
    const double h = 0.8, x0 = 1.3, y0 = 0.6;
    double x = x0, y = y0;
    if (m == 1) StrangSplit<Drift<1>>(eq(Model::Cubic, 0.0, 1e-30), h).step(x, y, 0, 0);
    else StrangSplit<Drift<2>>(eq(Model::Quintic, 0.0, 1e-30), h).step(x, y, 0, 0);
    // Brute force: RK4 with 1e5 steps.
    double u = x0, v = y0;
    const int n = 100000;
    const double k = h / n;
    for (int i = 0; i < n; ++i) {
      double a1, b1, a2, b2, a3, b3, a4, b4;
      drift(m, 0.0, u, v, a1, b1);
      drift(m, 0.0, u + 0.5 * k * a1, v + 0.5 * k * b1, a2, b2);
      drift(m, 0.0, u + 0.5 * k * a2, v + 0.5 * k * b2, a3, b3);
      drift(m, 0.0, u + k * a3, v + k * b3, a4, b4);
      u += k / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
      v += k / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
    }
    EXPECT_NEAR(x, u, 1e-12) << "m = " << m;
    EXPECT_NEAR(y, v, 1e-12) << "m = " << m;
  }
}

TEST(Schemes, FusedSplitEqualsRepeatedSteps) {
  const Equation e = eq(Model::Quintic, 0.05, 1e-3);
  StrangSplit<Drift<2>> s(e, 0.37);
  double x = 0.4, y = 0.2, u = 0.4, v = 0.2;
  const double n[6] = {0.3, -0.2, 1.5, 0.7, -0.9, 0.1};
  for (int k = 0; k < 3; ++k) s.step(x, y, n[2 * k], n[2 * k + 1]);
  s.begin(u, v);
  s.inner(u, v, n[0], n[1]);
  s.inner(u, v, n[2], n[3]);
  s.last(u, v, n[4], n[5]);
  EXPECT_NEAR(x, u, 1e-14);
  EXPECT_NEAR(y, v, 1e-14);
}

TEST(Schemes, ExactOUMomentsOneStep) {
  // From a fixed a0, one linear split step of length h must give mean e^(eps h) a0 and
  // per-component variance D (e^(2 eps h) - 1)/(2 eps), for eps of either sign.
  for (double eps : {-0.7, 0.3}) {
    const double D = 0.02, h = 1.7, x0 = 0.5;
    StrangSplit<Drift<0>> s(eq(Model::Linear, eps, D), h);
    lf::Rng rng(11, 0);
    const auto& zt = ziggurat_tables();
    const int n = 400000;
    double m = 0, q = 0;
    for (int i = 0; i < n; ++i) {
      double x = x0, y = 0;
      const double n1 = ziggurat_normal(rng, zt), n2 = ziggurat_normal(rng, zt);
      s.step(x, y, n1, n2);
      m += x;
      q += x * x;
    }
    m /= n;
    const double var = q / n - m * m;
    const double mean_exact = std::exp(eps * h) * x0;
    const double var_exact = D * (std::exp(2 * eps * h) - 1) / (2 * eps);
    EXPECT_NEAR(m, mean_exact, 5 * std::sqrt(var_exact / n));
    EXPECT_NEAR(var / var_exact, 1.0, 5 * std::sqrt(2.0 / n));
  }
}
