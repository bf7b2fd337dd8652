// Weak order of every scheme from four or five dt, for the cubic (eps = 0, D = 1e-3) and the
// quintic (eps = 0.1, D = 1e-3): the error of the stationary <|a|^2> against the exact value
// from P_s, fitted as C dt^p, 1.6e7 samples per point. In a finite dt range the next order
// contaminates the slope (the quintic Heun's h^2 coefficient is small: slope ~2.8), so the
// test asks for the slope to fall in its order's class: [0.7, 1.6] for weak order 1,
// [1.7, 3.0] for weak order 2 (disjoint: an order-1 scheme cannot pass as order 2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "continuum/langevin/ensemble.hpp"
#include "continuum/langevin/reference.hpp"

using namespace lf::langevin;

namespace {
double abs2_error(Model m, double eps, Scheme s, double dt) {
  EnsembleConfig c;
  c.eq = {m, eps, 1e-3};
  c.scheme = s;
  c.dt = dt;
  c.init = Init::Stationary;
  const double tau = c.eq.relaxation_time();
  c.t_burn = 4 * tau;
  c.t_sample = dt * std::max(1.0, std::round(0.5 * tau / dt));
  c.t_end = c.t_burn + 200 * c.t_sample;
  c.realisations = 80000;
  c.seed = 6;
  c.acf_realisations = 0;
  const auto r = run_ensemble(c);
  EXPECT_EQ(r.diverged, 0u);
  return r.mean_abs2 / RadialReference(c.eq).mean_abs2() - 1.0;
}
void check(Model m, double eps, Scheme s, std::vector<double> dts) {
  std::vector<double> err;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (double dt : dts) {
    err.push_back(abs2_error(m, eps, s, dt));
    const double x = std::log(dt), y = std::log(std::fabs(err.back()));
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double n = dts.size(), p = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("%s %s: fitted weak order %.2f; dt/err:", name(m), name(s), p);
  for (std::size_t i = 0; i < dts.size(); ++i) std::printf(" %g/%.2e", dts[i], err[i]);
  std::printf("\n");
  if (weak_order(s) == 1) {
    EXPECT_GE(p, 0.7) << name(m) << " " << name(s);
    EXPECT_LE(p, 1.6) << name(m) << " " << name(s);
  } else {
    EXPECT_GE(p, 1.7) << name(m) << " " << name(s);
    EXPECT_LE(p, 3.0) << name(m) << " " << name(s);
  }
}
}  // namespace

TEST(WeakOrderLong, Cubic) {
  check(Model::Cubic, 0.0, Scheme::EulerMaruyama, {0.25, 0.5, 1, 2, 4});
  check(Model::Cubic, 0.0, Scheme::Tamed, {0.25, 0.5, 1, 2, 4});
  check(Model::Cubic, 0.0, Scheme::Heun, {1, 1.5, 2, 3, 4});
  check(Model::Cubic, 0.0, Scheme::Split, {1, 1.5, 2, 3, 4});
  check(Model::Cubic, 0.0, Scheme::SRA1, {1, 1.5, 2, 3, 4});
}
TEST(WeakOrderLong, Quintic) {
  check(Model::Quintic, 0.1, Scheme::EulerMaruyama, {0.05, 0.1, 0.2, 0.4});
  check(Model::Quintic, 0.1, Scheme::Tamed, {0.3, 0.6, 0.9, 1.35});
  check(Model::Quintic, 0.1, Scheme::Heun, {0.6, 0.9, 1.35, 2});
  check(Model::Quintic, 0.1, Scheme::Split, {0.3, 0.6, 0.9, 1.35});
  check(Model::Quintic, 0.1, Scheme::SRA1, {0.6, 0.9, 1.35, 2});
}
