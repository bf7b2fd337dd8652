#include "fitting/likelihood.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "common/error.hpp"

namespace lf::fitting {

using stationary::Distribution;
using stationary::Model;

namespace {

struct Moments {
  double e1, e2;          // E[T1], E[T2]
  double v11, v12, v22;   // Cov[T]
};

struct Integrand {
  const Distribution* dist;
  int p;  // integrate r^p P_s(r)
};

double moment_integrand(double r, void* v) {
  const auto* in = static_cast<const Integrand*>(v);
  return std::pow(r, in->p) * in->dist->pdf(r);
}

// E[r^p] under `dist`, adaptive quadrature with breakpoints at the mode and a few widths
// beyond it, where the density has its structure.
double moment(const Distribution& dist, int p, gsl_integration_workspace* ws) {
  const double hi = dist.support_max();
  std::vector<double> pts = {0.0};
  for (double c : {0.5 * dist.mode(), dist.mode(), dist.mode() + 2 * dist.stddev(),
                   dist.mode() + 6 * dist.stddev(), hi})
    if (c > pts.back() && c <= hi) pts.push_back(c);
  if (pts.back() < hi) pts.push_back(hi);
  Integrand in{&dist, p};
  gsl_function f{moment_integrand, &in};
  double val = 0, err = 0;
  gsl_integration_qagp(&f, pts.data(), pts.size(), 0.0, 1e-11, 1000, ws, &val, &err);
  return val;
}

Moments moments(const Distribution& dist, int m, gsl_integration_workspace* ws) {
  const int q = 2 * m + 2;
  const double e1 = moment(dist, 2, ws), e2 = moment(dist, q, ws);
  const double e11 = moment(dist, 4, ws), e12 = moment(dist, 2 + q, ws),
               e22 = moment(dist, 2 * q, ws);
  return {e1, e2, e11 - e1 * e1, e12 - e1 * e2, e22 - e2 * e2};
}

bool in_domain(double eps, double D) { return eps >= -1 && eps <= 1 && D >= 1e-8 && D <= 1; }

}  // namespace

double log_likelihood(const std::vector<double>& r, Model m, double eps, double D) {
  const Distribution dist(m, eps, D);
  double s = 0;
  for (double x : r) s += stationary::log_density_unnormalised(m, eps, D, x);
  return s - static_cast<double>(r.size()) * dist.log_Z();
}

namespace {

struct Newton {
  double eps = 0, D = 0, ll = 0;
  Moments mo{};
  int it = 0;
  bool converged = false;
};

// Newton's method on the natural parameters for samples r (already rescaled).
Newton solve(const std::vector<double>& r, Model model, gsl_integration_workspace* ws) {
  const int m = stationary::order(model), q = 2 * m + 2;
  const double dn = static_cast<double>(r.size());
  double S1 = 0, S2 = 0, slog = 0;
  for (double x : r) {
    S1 += x * x;
    S2 += std::pow(x, q);
    slog += std::log(x);
  }
  const double T1 = S1 / dn, T2 = S2 / dn;
  auto loglik = [&](double eps, double D) {
    const Distribution dist(model, eps, D);
    const double th1 = eps / D, th2 = -1.0 / ((m + 1) * D);
    return slog + th1 * S1 + th2 * S2 - dn * dist.log_Z();
  };
  Newton nw;
  // Start at eps = 0, where E[r^(2m+2)] = D exactly.
  nw.D = std::clamp(T2, 1e-8, 1.0);
  nw.ll = loglik(nw.eps, nw.D);
  for (; nw.it < 200; ++nw.it) {
    const Distribution dist(model, nw.eps, nw.D);
    nw.mo = moments(dist, m, ws);
    const auto& mo = nw.mo;
    const double g1 = T1 - mo.e1, g2 = T2 - mo.e2;  // gradient / n
    const double det = mo.v11 * mo.v22 - mo.v12 * mo.v12;
    const double d1 = (mo.v22 * g1 - mo.v12 * g2) / det;
    const double d2 = (mo.v11 * g2 - mo.v12 * g1) / det;
    const double decrement = dn * (g1 * d1 + g2 * d2);  // Newton decrement^2
    if (!(decrement >= 0) || !std::isfinite(decrement)) break;
    if (decrement < 1e-10) {
      nw.converged = true;
      break;
    }
    const double th1 = nw.eps / nw.D, th2 = -1.0 / ((m + 1) * nw.D);
    double step = 1.0;
    bool moved = false;
    for (int ls = 0; ls < 60; ++ls, step *= 0.5) {
      const double n1 = th1 + step * d1, n2 = th2 + step * d2;
      if (!(n2 < 0)) continue;
      const double Dn = -1.0 / ((m + 1) * n2), en = n1 * Dn;
      if (!in_domain(en, Dn)) continue;
      const double lln = loglik(en, Dn);
      if (lln >= nw.ll - 1e-12 * std::abs(nw.ll)) {
        nw.eps = en, nw.D = Dn, nw.ll = lln, moved = true;
        break;
      }
    }
    if (!moved) {
      // No ascent within the domain: converged if the decrement is already tiny
      // relative to the quadrature accuracy, else the maximum is outside the domain.
      nw.converged = decrement < 1e-6;
      break;
    }
  }
  return nw;
}

}  // namespace

SampleFit fit_samples(const std::vector<double>& raw, Model model, const std::string& origin, double n_eff) {
  const std::size_t n = raw.size();
  if (n < 3)
    throw InputError(fmt::format("{}: {} samples for the 2 parameters (eps, D) of the maximum-"
                                 "likelihood fit: need at least 3",
                                 origin, n));
  const int m = stationary::order(model);
  const int q = 2 * m + 2;
  double Sq = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(raw[i]) || raw[i] <= 0)
      throw InputError(fmt::format("{}: sample {} is |a| = {}: must be finite and > 0", origin,
                                   i + 1, raw[i]));
    Sq += std::pow(raw[i], q);
  }
  const double dn = static_cast<double>(n);
  // The family is closed under r = s r': (eps, D) on r are (eps' s^(2m), D' s^(2m+2)) on r'.
  // So the fit runs on r' = r / s, first with s such that mean r'^q = 0.01 (D' = 0.01 if eps'
  // were 0); should the maximum lie outside the domain where P_s is evaluated (far below
  // threshold eps' runs to -1), s is moved so that the last D' becomes 0.01, and again.
  double scale = std::pow(Sq / dn / 0.01, 1.0 / q);
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  gsl_integration_workspace* ws = gsl_integration_workspace_alloc(1000);
  Newton nw;
  try {
    for (int attempt = 0; attempt < 4; ++attempt) {
      std::vector<double> r(raw);
      for (double& x : r) x /= scale;
      nw = solve(r, model, ws);
      if (nw.converged) break;
      if (attempt < 3) scale *= std::pow(nw.D / 0.01, 1.0 / q);
    }
  } catch (...) {
    gsl_integration_workspace_free(ws);
    gsl_set_error_handler(old);
    throw;
  }
  gsl_integration_workspace_free(ws);
  gsl_set_error_handler(old);
  if (!nw.converged) {
    // eps' pinned at -1 after every rescaling: the likelihood climbs towards the family's
    // edge (eps, D -> infinity with eps / D fixed, the Rayleigh density r exp(eps r^2 / D)):
    // the samples' tail is heavier than any P_s of this model allows
    const std::string why = nw.eps <= -1 + 1e-9
                                ? "the samples' tail is heavier than any P_s of this model allows (the likelihood "
                                  "climbs towards the Rayleigh edge of the family, eps and D without bound)"
                                : "the maximum may lie outside eps in [-1, 1], D in [1e-8, 1] there";
    throw InputError(fmt::format(
        "{}: the {} maximum-likelihood fit did not converge after {} Newton steps (last eps = "
        "{:.6g}, D = {:.6g} on the samples divided by {:.6g}): {}",
        origin, stationary::name(model), nw.it, nw.eps, nw.D, scale, why));
  }
  const double eps = nw.eps, D = nw.D, ll = nw.ll;
  const int it = nw.it;
  const Moments& mo = nw.mo;

  SampleFit f;
  f.model = model;
  f.n = n;
  f.n_eff = n_eff > 0 && n_eff < dn ? n_eff : dn;
  f.scale = scale;
  f.iterations = it;
  // log L of the raw samples: P_r(r) = P_r'(r / s) / s
  f.log_likelihood = ll - dn * std::log(scale);
  // Cov(theta) = (n Cov[T])^-1, then through J = d(eps, D)/d(theta1, theta2); the errors of
  // correlated samples are those of n_eff independent ones
  const double det = mo.v11 * mo.v22 - mo.v12 * mo.v12;
  const double c11 = mo.v22 / det / f.n_eff, c12 = -mo.v12 / det / f.n_eff, c22 = mo.v11 / det / f.n_eff;
  const double J11 = D, J12 = eps * D * (m + 1), J21 = 0, J22 = D * D * (m + 1);
  const double ve = J11 * J11 * c11 + 2 * J11 * J12 * c12 + J12 * J12 * c22;
  const double vD = J21 * J21 * c11 + 2 * J21 * J22 * c12 + J22 * J22 * c22;
  const double ceD = J11 * J21 * c11 + (J11 * J22 + J12 * J21) * c12 + J12 * J22 * c22;
  const double se = std::pow(scale, 2 * m), sD = std::pow(scale, q);
  f.eps = eps * se;
  f.D = D * sD;
  f.eps_err = std::sqrt(ve) * se;
  f.D_err = std::sqrt(vD) * sD;
  f.corr_eps_D = ceD / (std::sqrt(ve) * std::sqrt(vD));
  f.aic = -2 * f.log_likelihood + 2 * 2;
  f.bic = -2 * f.log_likelihood + 2 * std::log(dn);
  return f;
}

}  // namespace lf::fitting
