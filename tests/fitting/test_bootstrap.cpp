// The residual bootstrap's error agrees with the Jacobian's for a well-specified fit
// (both estimate the same spread), and is reproducible from its seed.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "fitting/bootstrap.hpp"
#include "synthetic.hpp"

using namespace lf;
using namespace lf::fitting;

TEST(Bootstrap, AgreesWithJacobianError) {
  const auto d = lf::fitting::testing::synthetic_sweep(Model::Quintic, 8e-4, 33.4, 0.02, 11);
  FitOptions o;
  o.free_omega_c = true;
  auto f = fit_mode(d, Model::Quintic, o);
  bootstrap(d, o, f, 400, 5);
  EXPECT_GE(f.bootstrap_samples, 390);
  std::printf("bootstrap/jacobian: D %.3f omega_c %.3f\n", f.D_err_bootstrap / f.D_err,
              f.omega_c_err_bootstrap / f.omega_c_err);
  // 400 replicates estimate a standard deviation to ~4%; the linearisation is good to a
  // few per cent at 2% noise: 15% is a loose but failing-when-wrong bound.
  EXPECT_NEAR(f.D_err_bootstrap / f.D_err, 1.0, 0.15);
  EXPECT_NEAR(f.omega_c_err_bootstrap / f.omega_c_err, 1.0, 0.15);
  auto g = fit_mode(d, Model::Quintic, o);
  bootstrap(d, o, g, 400, 5);
  EXPECT_EQ(g.D_err_bootstrap, f.D_err_bootstrap);  // same seed, same numbers
}
