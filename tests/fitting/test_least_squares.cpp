// Recovery of known eta, sigma and omega_c from synthetic <A_c>(omega) made from the exact
// modes with 2% noise: each estimate within 3 standard errors and 5% of the truth, and the
// information criteria prefer the model the data came from.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "fitting/fit_summary.hpp"
#include "fitting/selection.hpp"
#include "synthetic.hpp"

using namespace lf;
using namespace lf::fitting;
using lf::fitting::testing::in_eps;
using lf::fitting::testing::synthetic_sweep;

namespace {

struct Truth {
  Model model;
  double D;
};

void expect_recovers(const ModeFit& f, double D, double omega_c, bool with_omega_c) {
  EXPECT_LT(std::abs(f.D - D), 3 * f.D_err) << "D = " << f.D << " +- " << f.D_err;
  EXPECT_LT(std::abs(f.D - D), 0.05 * D) << "D = " << f.D;
  if (with_omega_c) {
    EXPECT_LT(std::abs(f.omega_c - omega_c), 3 * f.omega_c_err)
        << "omega_c = " << f.omega_c << " +- " << f.omega_c_err;
    EXPECT_LT(std::abs(f.omega_c - omega_c), 0.05 * omega_c);
  }
}

}  // namespace

class Recovery : public ::testing::TestWithParam<std::tuple<Truth, std::uint64_t>> {};

TEST_P(Recovery, FreeOmegaC) {
  const auto [truth, seed] = GetParam();
  const double wc = 33.4;
  const auto d = synthetic_sweep(truth.model, truth.D, wc, 0.02, seed);
  FitOptions o;
  o.free_omega_c = true;
  const auto fits = fit_amplitudes(d, {Model::Cubic, Model::Quintic}, o, 0, 1);
  const ModeFit& f = fits.fits[truth.model == Model::Cubic ? 0 : 1];
  expect_recovers(f, truth.D, wc, true);
  EXPECT_EQ(fits.preferred, stationary::name(truth.model));
  EXPECT_EQ(f.dof, 21 - 2);
  // chi2/dof of the true model is ~1 for correctly weighted data: within 5 sigma of 1.
  EXPECT_LT(std::abs(f.chi2 / f.dof - 1.0), 5 * std::sqrt(2.0 / f.dof));
}

TEST_P(Recovery, GivenOmegaCAndEps) {
  const auto [truth, seed] = GetParam();
  const double wc = 33.4;
  const auto dw = synthetic_sweep(truth.model, truth.D, wc, 0.02, seed + 100);
  FitOptions o;
  o.omega_c = wc;
  const auto fw = fit_mode(dw, truth.model, o);
  expect_recovers(fw, truth.D, wc, false);
  // The same data expressed in eps gives the same fit.
  const auto fe = fit_mode(in_eps(dw, wc), truth.model, FitOptions{});
  EXPECT_NEAR(fe.D, fw.D, 1e-6 * fw.D);
  EXPECT_NEAR(fe.D_err, fw.D_err, 1e-4 * fw.D_err);
}

INSTANTIATE_TEST_SUITE_P(
    PaperValues, Recovery,
    ::testing::Combine(::testing::Values(Truth{Model::Cubic, 1e-4}, Truth{Model::Quintic, 8e-4},
                                         Truth{Model::Quintic, 6e-4}),
                       ::testing::Values(1u, 2u, 3u)));

TEST(LeastSquares, ExactDataGivesExactParameters) {
  const auto d = synthetic_sweep(Model::Quintic, 7e-4, 33.0, 0.0, 1);
  auto dd = d;
  dd.A_err.clear();  // unweighted
  FitOptions o;
  o.free_omega_c = true;
  const auto f = fit_mode(dd, Model::Quintic, o);
  EXPECT_NEAR(f.D, 7e-4, 1e-9);
  EXPECT_NEAR(f.omega_c, 33.0, 1e-8);
  EXPECT_LT(f.chi2, 1e-20);
}

TEST(LeastSquares, JacobianErrorMatchesScatterOverRepeats) {
  // The standard error should describe the spread of the estimate over independent data
  // sets: the rms of (D - D_true)/D_err over 40 data sets is 1 within sampling error.
  double s2 = 0;
  const int R = 40;
  for (int r = 0; r < R; ++r) {
    const auto d = synthetic_sweep(Model::Cubic, 1e-4, 33.4, 0.02, 1000 + r);
    FitOptions o;
    o.free_omega_c = true;
    const auto f = fit_mode(d, Model::Cubic, o);
    const double z = (f.D - 1e-4) / f.D_err;
    s2 += z * z;
  }
  const double rms = std::sqrt(s2 / R);
  EXPECT_GT(rms, 0.7);
  EXPECT_LT(rms, 1.35);
}

TEST(LeastSquares, UnweightedErrorsScaleWithScatter) {
  // Homoscedastic data (one absolute noise sigma for every point): the unweighted fit must
  // estimate sigma from the scatter, so that its errors agree with those of the weighted
  // fit given the true sigma. 201 points: the scatter's estimate of sigma is then good to
  // about 5% (sqrt(1 / 2 dof)), well inside the 15% allowed.
  const double D = 8e-4, omega_c = 33.4;
  auto d = synthetic_sweep(Model::Quintic, D, omega_c, 0.0, 7, 30.0, 38.0, 201);
  double a_max = 0;
  for (double a : d.A) a_max = std::max(a_max, a);
  const double sigma = 0.02 * a_max;
  Rng rng(17, 0);
  for (std::size_t i = 0; i < d.A.size(); ++i) {
    d.A[i] += sigma * rng.normal();
    d.A_err[i] = sigma;
  }
  FitOptions o;
  o.free_omega_c = true;
  const auto weighted = fit_mode(d, Model::Quintic, o);
  d.A_err.clear();
  const auto f = fit_mode(d, Model::Quintic, o);
  EXPECT_TRUE(weighted.weighted);
  EXPECT_FALSE(f.weighted);
  EXPECT_NEAR(f.D, weighted.D, 1e-4 * D);  // equal weights: the same minimum
  EXPECT_NEAR(f.D_err / weighted.D_err, 1.0, 0.15) << f.D_err << " vs " << weighted.D_err;
  EXPECT_NEAR(f.omega_c_err / weighted.omega_c_err, 1.0, 0.15)
      << f.omega_c_err << " vs " << weighted.omega_c_err;
  EXPECT_LT(std::abs(f.D - D), 3 * f.D_err);
}

TEST(LeastSquares, ModelGradientMatchesFiniteDifferences) {
  ModeCurve c;
  c.model = Model::Quintic;
  c.abscissa = Abscissa::Omega;
  c.free_omega_c = true;
  const double p[2] = {std::log(8e-4), 33.4};
  for (double w : {30.0, 33.0, 33.4, 34.0, 38.0}) {
    double g[2];
    c.gradient(w, p, g);
    for (int j = 0; j < 2; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(p[j]));
      double pp[2] = {p[0], p[1]}, pm[2] = {p[0], p[1]};
      pp[j] += h, pm[j] -= h;
      const double fd = (c.value(w, pp) - c.value(w, pm)) / (2 * h);
      EXPECT_NEAR(g[j], fd, 1e-6 * std::abs(fd) + 1e-10) << "omega " << w << " param " << j;
    }
  }
}

TEST(LeastSquares, NonConvergedFitIsAnInputError) {
  const auto d = synthetic_sweep(Model::Quintic, 8e-4, 33.4, 0.02, 1);
  FitOptions o;
  o.free_omega_c = true;
  o.max_iter = 1;
  o.D_start = 1e-9;
  o.omega_c_start = 30.5;
  EXPECT_THROW(fit_mode(d, Model::Quintic, o), InputError);
}

TEST(LeastSquares, TooFewPointsIsAnInputError) {
  auto d = synthetic_sweep(Model::Cubic, 1e-4, 33.4, 0.02, 1, 30, 38, 2);
  FitOptions o;
  o.free_omega_c = true;  // 2 parameters, 2 points: no degree of freedom
  EXPECT_THROW(fit_mode(d, Model::Cubic, o), InputError);
  o.free_omega_c = false;
  o.omega_c = 33.4;
  EXPECT_NO_THROW(fit_mode(d, Model::Cubic, o));  // 1 parameter, 2 points
}

TEST(Selection, InformationCriteria) {
  EXPECT_DOUBLE_EQ(aic(10.0, 2, 20, true), 14.0);
  EXPECT_DOUBLE_EQ(bic(10.0, 2, 20, true), 10.0 + 2 * std::log(20.0));
  EXPECT_DOUBLE_EQ(aic(2.0, 1, 10, false), 10 * std::log(0.2) + 2);
  EXPECT_EQ(preferred({{"cubic", 5, 6}, {"quintic", 3, 4}}), "quintic");
  EXPECT_EQ(preferred({{"cubic", 2, 6}, {"quintic", 3, 4}}), "cubic");
}

TEST(Json, KeysAsSpecified) {
  const auto d = synthetic_sweep(Model::Quintic, 8e-4, 33.4, 0.02, 1);
  FitOptions o;
  o.free_omega_c = true;
  const auto both = to_json(fit_amplitudes(d, models_from_option("both"), o, 20, 1));
  for (const char* k : {"eta", "eta_err", "chi2", "dof", "aic", "bic"})
    EXPECT_TRUE(both["cubic"].contains(k)) << k;
  for (const char* k : {"sigma", "sigma_err", "chi2", "dof", "aic", "bic"})
    EXPECT_TRUE(both["quintic"].contains(k)) << k;
  EXPECT_TRUE(both.contains("omega_c"));
  EXPECT_TRUE(both.contains("omega_c_err"));
  EXPECT_EQ(both["preferred"], "quintic");
  const auto one = to_json(fit_amplitudes(d, models_from_option("cubic"), o, 0, 1));
  EXPECT_TRUE(one.contains("cubic"));
  EXPECT_FALSE(one.contains("quintic"));
  EXPECT_THROW(models_from_option("sextic"), InputError);
}

// The free amplitude scale: data made as A_c = mode(eps, sigma) / s with s = 3 (the normal
// form's a is 3 A_c) give back s and sigma; the paper's convention (s = 1) cannot fit them.
TEST(LeastSquares, FreeScaleRecoversTheAmplitudeScale) {
  AmplitudeData d;
  d.origin = "scaled";
  d.abscissa = Abscissa::Eps;
  const double s_true = 3.0, sigma = 8e-4;
  for (double e = -0.06; e <= 0.2001; e += 0.02) {
    d.x.push_back(e);
    const double a = stationary::mode(Model::Quintic, e, sigma) / s_true;
    d.A.push_back(a);
    d.A_err.push_back(0.02 * a);
  }
  FitOptions fo;
  fo.free_scale = true;
  const auto f = fit_mode(d, Model::Quintic, fo);
  ASSERT_TRUE(f.has_scale);
  EXPECT_NEAR(f.scale, s_true, 3 * f.scale_err);
  EXPECT_NEAR(f.scale, s_true, 0.05);
  EXPECT_NEAR(f.D, sigma, 3 * f.D_err);
  EXPECT_LT(f.chi2 / f.dof, 1e-6);  // exact data
  const auto paper = fit_mode(d, Model::Quintic, FitOptions{});
  EXPECT_GT(paper.chi2 / paper.dof, 100.0);
}
