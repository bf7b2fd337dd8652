// Measured weak order of each scheme: the error of the stationary <|a|^2> against the
// exact value from P_s, at three dt, fitted as err = C dt^p (log-log least squares).
// (tests/langevin/long/test_weak_order_long.cpp: five dt, both models, more samples.)
// Cubic, eps = 0, D = 1e-3 (relaxation time ~ 11), started from P_s so the burn-in is short.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "continuum/langevin/ensemble.hpp"
#include "continuum/langevin/reference.hpp"

using namespace lf::langevin;

namespace {
double abs2_error(Scheme s, double dt, std::uint64_t M, double t_run) {
  EnsembleConfig c;
  c.eq = {Model::Cubic, 0.0, 1e-3};
  c.scheme = s;
  c.dt = dt;
  c.init = Init::Stationary;
  c.t_burn = 40;
  c.t_sample = dt * std::max(1.0, std::round(5.0 / dt));
  c.t_end = c.t_burn + t_run;
  c.realisations = M;
  c.seed = 5;
  c.acf_realisations = 0;
  const auto r = run_ensemble(c);
  EXPECT_EQ(r.diverged, 0u);
  return r.mean_abs2 / RadialReference(c.eq).mean_abs2() - 1.0;
}
double fitted_order(const std::vector<double>& dt, const std::vector<double>& err) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = dt.size();
  for (std::size_t i = 0; i < dt.size(); ++i) {
    const double x = std::log(dt[i]), y = std::log(std::fabs(err[i]));
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}
void check_order(Scheme s, const std::vector<double>& dts) {
  std::vector<double> err;
  for (double dt : dts) err.push_back(abs2_error(s, dt, 40000, 500));
  const double p = fitted_order(dts, err);
  std::printf("%s: dt %g %g %g  rel. error of <|a|^2> %.3e %.3e %.3e  fitted order %.2f\n", name(s),
              dts[0], dts[1], dts[2], err[0], err[1], err[2], p);
  // In a finite dt range the next order contaminates the slope (Heun's and SRA1's h^2
  // coefficients are small: slopes ~2.3-2.6), so the slope must fall in its order's class,
  // [0.7, 1.6] for weak order 1 and [1.7, 3.0] for weak order 2 (disjoint classes).
  const double lo = weak_order(s) == 1 ? 0.7 : 1.7, hi = weak_order(s) == 1 ? 1.6 : 3.0;
  EXPECT_GE(p, lo) << name(s);
  EXPECT_LE(p, hi) << name(s);
  // The error has one sign and grows with dt: a real bias, not noise.
  EXPECT_GT(std::fabs(err[2]), 2 * std::fabs(err[0]));
}
}  // namespace

TEST(WeakOrder, EulerMaruyama) { check_order(Scheme::EulerMaruyama, {0.5, 1.0, 2.0}); }
TEST(WeakOrder, TamedEuler) { check_order(Scheme::Tamed, {0.5, 1.0, 2.0}); }
TEST(WeakOrder, Heun) { check_order(Scheme::Heun, {1.25, 2.5, 5.0}); }
TEST(WeakOrder, StrangSplit) { check_order(Scheme::Split, {1.5, 3.0, 6.0}); }
TEST(WeakOrder, SRA1) { check_order(Scheme::SRA1, {1.25, 2.5, 5.0}); }
