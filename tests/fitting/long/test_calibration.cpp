// Calibration of the error bars over many independent data sets: the standard errors of
// the maximum-likelihood fit (inverse Fisher information) and of the unweighted least-
// squares fit (Jacobian scaled by the scatter, and its residual bootstrap) describe the
// actual spread of the estimates: rms of (estimate - truth)/error is 1 within sampling error.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "common/rng.hpp"
#include "fitting/bootstrap.hpp"
#include "fitting/likelihood.hpp"
#include "../synthetic.hpp"

using namespace lf;
using namespace lf::fitting;

TEST(Calibration, MleErrorsDescribeTheSpread) {
  const double eps = 0.03, D = 8e-4;
  const stationary::Distribution P(Model::Quintic, eps, D);
  const int R = 60, n = 2000;
  double ze = 0, zD = 0;
  for (int rep = 0; rep < R; ++rep) {
    Rng rng(2024, rep);
    std::vector<double> r(n);
    for (auto& x : r) x = P.quantile(rng.uniform_pos() * (1 - 1e-12));
    const auto f = fit_samples(r, Model::Quintic);
    ze += std::pow((f.eps - eps) / f.eps_err, 2);
    zD += std::pow((f.D - D) / f.D_err, 2);
  }
  std::printf("MLE: rms z(eps) = %.3f, rms z(D) = %.3f over %d data sets\n", std::sqrt(ze / R),
              std::sqrt(zD / R), R);
  // rms of R standard normals: 1 +- 1/sqrt(2R) = 1 +- 0.09.
  EXPECT_NEAR(std::sqrt(ze / R), 1.0, 0.3);
  EXPECT_NEAR(std::sqrt(zD / R), 1.0, 0.3);
}

TEST(Calibration, UnweightedLeastSquaresAndResidualBootstrap) {
  const int R = 60;
  double zj = 0, zb = 0;
  for (int rep = 0; rep < R; ++rep) {
    // Homoscedastic noise (0.004 on every point), the assumption of an unweighted fit; with
    // relative noise the unweighted errors are conservative, dominated by the large A.
    auto d = lf::fitting::testing::synthetic_sweep(Model::Quintic, 8e-4, 33.4, 0.0, 1);
    Rng rng(500 + rep, 0);
    for (auto& a : d.A) a += 0.004 * rng.normal();
    d.A_err.clear();  // unweighted: the error scale comes from the residuals
    FitOptions o;
    o.free_omega_c = true;
    auto f = fit_mode(d, Model::Quintic, o);
    bootstrap(d, o, f, 200, rep);
    ASSERT_GT(f.D_err_bootstrap, 0);
    zj += std::pow((f.D - 8e-4) / f.D_err, 2);
    zb += std::pow((f.D - 8e-4) / f.D_err_bootstrap, 2);
  }
  std::printf("LS unweighted: rms z(D) = %.3f (Jacobian), %.3f (bootstrap) over %d data sets\n",
              std::sqrt(zj / R), std::sqrt(zb / R), R);
  EXPECT_NEAR(std::sqrt(zj / R), 1.0, 0.35);
  EXPECT_NEAR(std::sqrt(zb / R), 1.0, 0.35);
}
