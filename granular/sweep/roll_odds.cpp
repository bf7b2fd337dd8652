#include "granular/sweep/roll_odds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gsl/gsl_multimin.h>
#include <gsl/gsl_vector.h>

namespace lf::granular::sweep {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The runs in centred, scaled frequency x = (omega - mean) / spread, so that the logit
// a + b x is well conditioned for BFGS.
struct Runs {
  std::vector<double> x;
  std::vector<double> y;  // 1: rolls
};

double softplus(double z) { return z > 0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z)); }
double logistic(double z) { return z >= 0 ? 1.0 / (1.0 + std::exp(-z)) : std::exp(z) / (1.0 + std::exp(z)); }

// minus the Bernoulli log-likelihood, and its gradient in (a, b)
void nll_fdf(const gsl_vector* p, void* data, double* f, gsl_vector* g) {
  const auto& r = *static_cast<const Runs*>(data);
  const double a = gsl_vector_get(p, 0), b = gsl_vector_get(p, 1);
  double s = 0, ga = 0, gb = 0;
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    const double z = a + b * r.x[i];
    s += softplus(z) - r.y[i] * z;
    const double d = logistic(z) - r.y[i];
    ga += d;
    gb += d * r.x[i];
  }
  if (f) *f = s;
  if (g) {
    gsl_vector_set(g, 0, ga);
    gsl_vector_set(g, 1, gb);
  }
}
double nll_f(const gsl_vector* p, void* data) {
  double f = 0;
  nll_fdf(p, data, &f, nullptr);
  return f;
}
void nll_df(const gsl_vector* p, void* data, gsl_vector* g) { nll_fdf(p, data, nullptr, g); }
}  // namespace

RollOdds roll_odds(std::span<const double> omega, std::span<const int> rolls) {
  RollOdds out;
  out.omega_half = out.omega_half_err = out.width = out.width_err = kNaN;
  std::vector<double> w;
  std::vector<double> y;
  for (std::size_t i = 0; i < omega.size() && i < rolls.size(); ++i)
    if (std::isfinite(omega[i])) {
      w.push_back(omega[i]);
      y.push_back(rolls[i] != 0 ? 1.0 : 0.0);
    }
  out.runs = static_cast<int>(w.size());
  out.with_rolls = static_cast<int>(std::count(y.begin(), y.end(), 1.0));
  if (out.with_rolls == 0 || out.with_rolls == out.runs) return out;
  // overlap: some run with rolls lies below some run without (else the MLE does not exist)
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < w.size(); ++i) (y[i] > 0 ? lo = std::min(lo, w[i]) : hi = std::max(hi, w[i]));
  if (!(lo < hi)) return out;

  double mean = 0;
  for (double v : w) mean += v;
  mean /= static_cast<double>(w.size());
  double spread = 0;
  for (double v : w) spread += (v - mean) * (v - mean);
  spread = std::sqrt(spread / static_cast<double>(w.size()));
  Runs r{{}, y};
  for (double v : w) r.x.push_back((v - mean) / spread);

  gsl_multimin_function_fdf fn{&nll_f, &nll_df, &nll_fdf, 2, &r};
  gsl_vector* p = gsl_vector_alloc(2);
  // start: the band's centre, with P rising across the band's width
  const double b0 = 2.0 * spread / (hi - lo);
  gsl_vector_set(p, 0, -b0 * (0.5 * (lo + hi) - mean) / spread);
  gsl_vector_set(p, 1, b0);
  gsl_multimin_fdfminimizer* m = gsl_multimin_fdfminimizer_alloc(gsl_multimin_fdfminimizer_vector_bfgs2, 2);
  gsl_multimin_fdfminimizer_set(m, &fn, p, 0.1, 0.1);
  // the gradient is a sum over runs: its tolerance scales with their number
  const double n = static_cast<double>(w.size());
  bool converged = false;
  for (int it = 0; it < 1000; ++it) {
    if (gsl_multimin_fdfminimizer_iterate(m) != GSL_SUCCESS) {  // no further progress
      converged = gsl_multimin_test_gradient(m->gradient, 1e-6 * n) == GSL_SUCCESS;
      break;
    }
    if (gsl_multimin_test_gradient(m->gradient, 1e-10 * n) == GSL_SUCCESS) {
      converged = true;
      break;
    }
  }
  const double a = gsl_vector_get(m->x, 0), b = gsl_vector_get(m->x, 1);
  gsl_multimin_fdfminimizer_free(m);
  gsl_vector_free(p);
  if (!converged || !(b > 0) || !std::isfinite(a)) return out;

  // inverse Fisher information of (a, b), then the delta method for (omega_half, width)
  double i00 = 0, i01 = 0, i11 = 0;
  for (double x : r.x) {
    const double q = logistic(a + b * x);
    const double v = q * (1 - q);
    i00 += v;
    i01 += v * x;
    i11 += v * x * x;
  }
  const double det = i00 * i11 - i01 * i01;
  if (!(det > 0)) return out;
  const double caa = i11 / det, cab = -i01 / det, cbb = i00 / det;
  out.ok = true;
  out.omega_half = mean - spread * a / b;
  out.width = spread / b;
  const double ga = -spread / b, gb = spread * a / (b * b);  // d omega_half / d(a, b)
  out.omega_half_err = std::sqrt(ga * ga * caa + 2 * ga * gb * cab + gb * gb * cbb);
  out.width_err = spread / (b * b) * std::sqrt(cbb);
  return out;
}

}  // namespace lf::granular::sweep
