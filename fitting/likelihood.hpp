#pragma once
// Maximum-likelihood fit of (eps, D) to raw samples r_i = |a| with the exact stationary
// density P_s (continuum/stationary). The log-density is
//   log P_s(r) = log r + theta1 r^2 + theta2 r^(2m+2) - log Z(theta),
//   theta1 = eps/D, theta2 = -1/((m+1) D),
// an exponential family in (theta1, theta2) with sufficient statistics T = (r^2, r^(2m+2)):
// the log-likelihood is concave in theta, its gradient is n (mean T - E[T]) and its Hessian
// -n Cov[T]. Newton's method with a backtracking line search therefore finds the unique
// maximum; the inverse Fisher information (n Cov[T])^-1, mapped to (eps, D) by the
// Jacobian of theta -> (eps, D), gives the standard errors.
//
// The family is closed under a change of scale (r = s r': eps = eps' s^(2m), D = D' s^(2m+2)),
// so the fit runs on samples rescaled to a unit-order range and maps back: any data scale
// fits (the particles' A_c ~ 1e-2 as well as an amplitude equation's |a| ~ 0.3).
//
// The errors are those of n_eff independent samples: samples from one time series (a(t),
// A_c(t)) are correlated, and n_eff = n dt / (2 tau_int) is the caller's (0: n, i.e.
// independent samples).
#include <cstdint>
#include <string>
#include <vector>

#include "continuum/stationary/stationary.hpp"

namespace lf::fitting {

struct SampleFit {
  stationary::Model model = stationary::Model::Cubic;
  double eps = 0, eps_err = 0;
  double D = 0, D_err = 0;
  double corr_eps_D = 0;  // correlation coefficient of the two estimates
  double log_likelihood = 0;
  std::size_t n = 0;
  double n_eff = 0;  // the sample count the errors assume
  double scale = 1;  // the samples were fitted divided by this
  double aic = 0, bic = 0;  // -2 log L + 2k, -2 log L + k ln n, k = 2
  int iterations = 0;
};

// Throws InputError for fewer than 3 samples, or any sample not finite and > 0; and when
// the maximum lies outside eps' in [-1, 1], D' in [1e-8, 1] on the rescaled samples (where
// P_s is evaluated) or Newton does not converge.
SampleFit fit_samples(const std::vector<double>& r, stationary::Model m,
                      const std::string& origin = "samples", double n_eff = 0);

// Sum of log P_s(r_i) for given parameters (for tests and profiles).
double log_likelihood(const std::vector<double>& r, stationary::Model m, double eps, double D);

}  // namespace lf::fitting
