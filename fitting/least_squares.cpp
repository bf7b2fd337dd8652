#include "fitting/least_squares.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include "common/error.hpp"
#include "fitting/selection.hpp"

namespace lf::fitting {

namespace {

struct Problem {
  const AmplitudeData* d;
  const ModeCurve* curve;
};

int residual_f(const gsl_vector* x, void* params, gsl_vector* f) {
  const auto* pr = static_cast<const Problem*>(params);
  const double* p = x->data;
  if (pr->curve->free_omega_c && !(p[1] > 0)) return GSL_EDOM;
  for (std::size_t i = 0; i < pr->d->size(); ++i) {
    const double v = pr->curve->value(pr->d->x[i], p);
    if (!std::isfinite(v)) return GSL_EDOM;
    gsl_vector_set(f, i, v - pr->d->A[i]);  // weights applied by GSL (winit)
  }
  return GSL_SUCCESS;
}

int residual_df(const gsl_vector* x, void* params, gsl_matrix* J) {
  const auto* pr = static_cast<const Problem*>(params);
  const double* p = x->data;
  if (pr->curve->free_omega_c && !(p[1] > 0)) return GSL_EDOM;
  double g[3];
  for (std::size_t i = 0; i < pr->d->size(); ++i) {
    pr->curve->gradient(pr->d->x[i], p, g);
    for (int j = 0; j < pr->curve->n_params(); ++j) gsl_matrix_set(J, i, j, g[j]);
  }
  return GSL_SUCCESS;
}

double chi2_at(const AmplitudeData& d, const ModeCurve& c, const double* p) {
  double s = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double r = (c.value(d.x[i], p) - d.A[i]) / (d.weighted() ? d.A_err[i] : 1.0);
    s += r * r;
  }
  return s;
}

// Coarse grid over log D (and omega_c across the data range): a start inside the basin
// of the global minimum, so LM never has to cross a plateau of the mode curve. A free scale
// is set at each grid point to its best value for that curve (the curve is linear in 1/s).
std::vector<double> grid_start(const AmplitudeData& d, const ModeCurve& c) {
  double xmin = d.x[0], xmax = d.x[0];
  for (double v : d.x) xmin = std::min(xmin, v), xmax = std::max(xmax, v);
  const int nd = 73, nw = c.free_omega_c ? 61 : 1;
  std::vector<double> best(c.n_params()), p(c.n_params());
  double best_chi2 = std::numeric_limits<double>::infinity();
  for (int iw = 0; iw < nw; ++iw) {
    if (c.free_omega_c) p[1] = xmin + (xmax - xmin) * (nw == 1 ? 0.5 : double(iw) / (nw - 1));
    for (int id = 0; id < nd; ++id) {
      p[0] = std::log(1e-12) + (std::log(1.0) - std::log(1e-12)) * id / (nd - 1);
      if (c.free_scale) {
        p[c.scale_index()] = 0.0;
        double num = 0, den = 0;  // A ~ m / s: 1/s = sum w A m / sum w m^2
        for (std::size_t i = 0; i < d.size(); ++i) {
          const double m = c.value(d.x[i], p.data()), w = d.weighted() ? 1.0 / (d.A_err[i] * d.A_err[i]) : 1.0;
          num += w * d.A[i] * m;
          den += w * m * m;
        }
        if (!(num > 0 && den > 0)) continue;
        p[c.scale_index()] = -std::log(num / den);
      }
      const double s = chi2_at(d, c, p.data());
      if (s < best_chi2) best_chi2 = s, best = p;
    }
  }
  return best;
}

}  // namespace

double ModeFit::value_at_eps(double eps) const { return stationary::mode(model, eps, D) / scale; }

ModeFit fit_mode(const AmplitudeData& d, Model m, const FitOptions& o) {
  ModeFit r;
  r.model = m;
  r.curve.model = m;
  r.curve.abscissa = d.abscissa;
  r.curve.free_omega_c = o.free_omega_c;
  r.curve.omega_c = o.omega_c;
  r.curve.free_scale = o.free_scale;
  if (o.free_omega_c && d.abscissa != Abscissa::Omega)
    throw InputError(d.origin + ": omega_c can only be fitted to data in omega");
  if (d.abscissa == Abscissa::Omega && !o.free_omega_c && !(o.omega_c > 0))
    throw InputError(d.origin + ": data in omega needs omega_c > 0 (got " +
                     fmt::format("{}", o.omega_c) + ")");
  const std::size_t n = d.size();
  const int k = r.curve.n_params();
  if (n < static_cast<std::size_t>(k) + 1)
    throw InputError(fmt::format("{}: {} data points for {} parameter(s) of the {} fit: need at "
                                 "least {} (one degree of freedom)",
                                 d.origin, n, k, stationary::name(m), k + 1));
  r.n = n;
  r.dof = static_cast<int>(n) - k;
  r.weighted = d.weighted();

  std::vector<double> p0;
  if (o.D_start) {
    p0 = {std::log(*o.D_start)};
    if (o.free_omega_c) p0.push_back(o.omega_c_start.value_or(o.omega_c));
    if (o.free_scale) p0.push_back(std::log(o.scale_start.value_or(1.0)));
  } else {
    p0 = grid_start(d, r.curve);
  }

  Problem prob{&d, &r.curve};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residual_f;
  fdf.df = residual_df;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = k;
  fdf.params = &prob;
  gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
  fp.trs = gsl_multifit_nlinear_trs_lm;
  fp.scale = gsl_multifit_nlinear_scale_more;
  gsl_multifit_nlinear_workspace* w =
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, k);
  gsl_vector_view x0 = gsl_vector_view_array(p0.data(), k);
  std::vector<double> wts(n, 1.0);
  if (d.weighted())
    for (std::size_t i = 0; i < n; ++i) wts[i] = 1.0 / (d.A_err[i] * d.A_err[i]);
  gsl_vector_view wv = gsl_vector_view_array(wts.data(), n);

  gsl_error_handler_t* old = gsl_set_error_handler_off();
  int status = gsl_multifit_nlinear_winit(&x0.vector, &wv.vector, &fdf, w);
  int info = 0;
  if (status == GSL_SUCCESS)
    status = gsl_multifit_nlinear_driver(o.max_iter, 1e-12, 1e-12, 1e-14, nullptr, nullptr,
                                         &info, w);
  r.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
  const gsl_vector* x = gsl_multifit_nlinear_position(w);
  const gsl_vector* f = gsl_multifit_nlinear_residual(w);
  const gsl_matrix* J = gsl_multifit_nlinear_jac(w);
  r.p.assign(x->data, x->data + k);
  double chi2 = 0;
  gsl_blas_ddot(f, f, &chi2);
  // No progress from a point where the gradient already vanishes is convergence too (it
  // happens on exact data, where the residual cannot shrink further).
  bool converged = status == GSL_SUCCESS;
  if (status == GSL_ENOPROG) {
    gsl_vector* g = gsl_vector_alloc(k);
    gsl_blas_dgemv(CblasTrans, 1.0, J, f, 0.0, g);
    double gmax = 0;
    for (int j = 0; j < k; ++j) gmax = std::max(gmax, std::abs(g->data[j]) * std::max(1.0, std::abs(r.p[j])));
    gsl_vector_free(g);
    converged = gmax <= 1e-8 * std::max(chi2, 1e-300) || chi2 < 1e-24;
  }
  gsl_matrix* cov = gsl_matrix_alloc(k, k);
  gsl_multifit_nlinear_covar(J, 0.0, cov);
  r.cov.assign(k, std::vector<double>(k));
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) r.cov[a][b] = gsl_matrix_get(cov, a, b);
  gsl_matrix_free(cov);
  gsl_multifit_nlinear_free(w);
  gsl_set_error_handler(old);

  if (!converged)
    throw InputError(fmt::format("{}: the {} fit did not converge ({} after {} iterations); "
                                 "check the data, or give omega_c instead of fitting it",
                                 d.origin, stationary::name(m), gsl_strerror(status),
                                 r.iterations));
  if (!d.weighted() && r.dof > 0) {
    const double s2 = chi2 / r.dof;  // error scale estimated from the scatter
    for (auto& row : r.cov)
      for (auto& c : row) c *= s2;
  }
  for (int a = 0; a < k; ++a)
    if (!std::isfinite(r.cov[a][a]) || r.cov[a][a] < 0)
      throw InputError(fmt::format("{}: the {} fit leaves its parameters undetermined (singular "
                                   "Jacobian): the data does not constrain {}",
                                   d.origin, stationary::name(m), noise_name(m)));
  r.chi2 = chi2;
  r.D = std::exp(r.p[0]);
  r.D_err = r.D * std::sqrt(r.cov[0][0]);
  r.has_omega_c = o.free_omega_c;
  r.omega_c = o.free_omega_c ? r.p[1] : (d.abscissa == Abscissa::Omega ? o.omega_c : 0.0);
  r.omega_c_err = o.free_omega_c ? std::sqrt(r.cov[1][1]) : 0.0;
  r.has_scale = o.free_scale;
  if (o.free_scale) {
    const int si = r.curve.scale_index();
    r.scale = std::exp(r.p[si]);
    r.scale_err = r.scale * std::sqrt(r.cov[si][si]);  // delta method, as D_err
  }
  r.aic = aic(chi2, k, n, d.weighted());
  r.bic = bic(chi2, k, n, d.weighted());
  r.fitted.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.fitted[i] = r.curve.value(d.x[i], r.p.data());
  return r;
}

}  // namespace lf::fitting
