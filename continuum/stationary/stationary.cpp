#include "continuum/stationary/stationary.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "common/error.hpp"

namespace lf::stationary {

const char* name(Model m) { return m == Model::Cubic ? "cubic" : "quintic"; }

Model model_from_name(const std::string& s) {
  if (s == "cubic") return Model::Cubic;
  if (s == "quintic") return Model::Quintic;
  throw InputError(fmt::format("model '{}' is not one of {{cubic, quintic}}", s));
}

double log_density_unnormalised(Model m, double eps, double D, double r) {
  if (!(r > 0)) return -std::numeric_limits<double>::infinity();
  const int p = 2 * order(m) + 2;
  const double r2 = r * r;
  return std::log(r) + (2.0 / D) * (0.5 * eps * r2 - std::pow(r2, p / 2) / p);
}

namespace {

// f(u) = u^(m+1) - eps u - D/2 is convex on u >= 0 with f(0) = -D/2 < 0, so it has one positive
// root, where f' > 0. Newton started to the right of the root (f > 0) descends monotonically
// onto it, so we iterate until the iterate stops decreasing: that is the root to the last bit.
double positive_root(int m, double eps, double D) {
  auto f = [&](double u) { return std::pow(u, m + 1) - eps * u - 0.5 * D; };
  auto df = [&](double u) { return (m + 1) * std::pow(u, m) - eps; };
  double u = std::max(eps, 0.0);
  u = std::pow(u, 1.0 / m) + std::pow(0.5 * D, 1.0 / (m + 1)) + (eps < 0 ? 0.5 * D / -eps : 0.0);
  if (!(u > 0)) u = std::numeric_limits<double>::min();
  while (f(u) <= 0) u *= 2;
  for (int it = 0; it < 200; ++it) {
    const double next = u - f(u) / df(u);
    if (!(next < u) || next <= 0) break;
    u = next;
  }
  return u;
}

}  // namespace

double mode(Model m, double eps, double D) {
  if (!(D > 0) || !std::isfinite(D) || !std::isfinite(eps))
    throw InputError(fmt::format("the noise intensity must be positive and finite (got D = {}, eps = {})", D, eps));
  return std::sqrt(positive_root(order(m), eps, D));
}

ModeGradient mode_gradient(Model m, double eps, double D) {
  // u^(m+1) - eps u - D/2 = 0  =>  du = (u d_eps + dD/2) / ((m+1) u^m - eps); r = sqrt(u).
  const int k = order(m);
  const double u = positive_root(k, eps, D);
  const double fu = (k + 1) * std::pow(u, k) - eps;
  const double dr_du = 0.5 / std::sqrt(u);
  return {dr_du * u / fu, dr_du * 0.5 / fu};
}

double cubic_mode_paper(double eps, double eta) {
  return std::sqrt((eps + std::sqrt(eps * eps + 2 * eta)) / 2);  // paper eq. (a_max)
}

double quintic_mode_paper(double eps, double sigma) {
  // Paper eq. (a_max5): sigma^(1/6) sqrt(beta/Omega + Omega/3), beta = eps/sigma^(2/3),
  // Omega = (3/4)^(1/3) (9 + sqrt(3(27 - 16 beta^3)))^(1/3).
  const double beta = eps / std::pow(sigma, 2.0 / 3.0);
  const double disc = 3 * (27 - 16 * beta * beta * beta);
  if (disc < 0) return std::numeric_limits<double>::quiet_NaN();
  const double omega = std::cbrt(0.75) * std::cbrt(9 + std::sqrt(disc));
  return std::pow(sigma, 1.0 / 6.0) * std::sqrt(beta / omega + omega / 3);
}

// ---------------- Distribution ----------------

// One integrand: exp(log-density - shift) weighted by r^power, or by (r - centre)^2 when
// power == -1 (the variance without cancellation).
struct QuadratureTerm {
  Model m;
  double eps, D, shift;
  int power;
  double centre;
};

namespace {

double integrand(double r, void* p) {
  const auto* c = static_cast<const QuadratureTerm*>(p);
  const double w = std::exp(log_density_unnormalised(c->m, c->eps, c->D, r) - c->shift);
  if (c->power == -1) return (r - c->centre) * (r - c->centre) * w;
  return c->power == 0 ? w : std::pow(r, c->power) * w;
}

struct Workspace {
  gsl_integration_workspace* w;
  Workspace() : w(gsl_integration_workspace_alloc(2000)) {}
  ~Workspace() { gsl_integration_workspace_free(w); }
};

// r on one side of the mode where the log-density is `drop` below its peak (bisection; the
// log-density is monotone on each side of the mode).
double level_point(Model m, double eps, double D, double mode, double peak, double drop, bool above) {
  auto g = [&](double r) { return log_density_unnormalised(m, eps, D, r) - peak + drop; };
  double lo, hi;
  if (above) {
    lo = mode;
    double step = std::max(mode, 1e-300);
    hi = mode + step;
    while (g(hi) > 0) {
      step *= 2;
      hi = mode + step;
    }
  } else {
    lo = 0;
    hi = mode;
  }
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const bool positive = g(mid) > 0;
    if (above == positive) lo = mid;
    else hi = mid;
  }
  return above ? hi : lo;
}

}  // namespace

Distribution::Distribution(Model m, double eps, double D) : m_(m), eps_(eps), D_(D) {
  if (!(D > 0) || !std::isfinite(D))
    throw InputError(fmt::format("noise intensity D = {} must be positive and finite", D));
  if (!std::isfinite(eps)) throw InputError("eps must be finite");
  mode_ = stationary::mode(m, eps, D);
  log_peak_ = log_density_unnormalised(m, eps, D, mode_);
  // Breakpoints at fixed drops of the log-density on both sides, so the adaptive quadrature
  // sees the peak however narrow it is (D = 1e-8 gives widths of 1e-4 around |a| ~ 1).
  const double drops[] = {700, 100, 20, 2};
  std::vector<double> pts;
  for (double d : drops) pts.push_back(level_point(m, eps, D, mode_, log_peak_, d, false));
  pts.push_back(mode_);
  for (int i = 3; i >= 0; --i) pts.push_back(level_point(m, eps, D, mode_, log_peak_, drops[i], true));
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  r_lo_ = pts.front();
  r_hi_ = pts.back();
  breaks_ = pts;

  QuadratureTerm c{m, eps, D, log_peak_, 0, 0};
  const double z = integrate(c, r_lo_, r_hi_);
  log_z_ = log_peak_ + std::log(z);
  c.power = 1;
  mean_ = integrate(c, r_lo_, r_hi_) / z;
  c.power = -1;
  c.centre = mean_;
  std_ = std::sqrt(integrate(c, r_lo_, r_hi_) / z);
}

double Distribution::integrate(const QuadratureTerm& c, double a, double b) const {
  if (!(b > a)) return 0.0;
  std::vector<double> pts{a};
  for (double p : breaks_)
    if (p > a && p < b) pts.push_back(p);
  pts.push_back(b);
  static thread_local Workspace ws;
  gsl_function f{&integrand, const_cast<QuadratureTerm*>(&c)};
  double result = 0, err = 0;
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  const int st = gsl_integration_qagp(&f, pts.data(), pts.size(), 0.0, 1e-12, 2000, ws.w, &result, &err);
  if (st != GSL_SUCCESS && st != GSL_EROUND) {
    // Fall back to a looser tolerance rather than fail: report only if that fails too.
    const int st2 = gsl_integration_qagp(&f, pts.data(), pts.size(), 0.0, 1e-9, 2000, ws.w, &result, &err);
    gsl_set_error_handler(old);
    if (st2 != GSL_SUCCESS && st2 != GSL_EROUND)
      throw RunError(fmt::format("P_s quadrature failed ({}) for {} eps = {} D = {}", gsl_strerror(st2),
                                 name(m_), eps_, D_));
    return result;
  }
  gsl_set_error_handler(old);
  return result;
}

double Distribution::log_pdf(double r) const { return log_density_unnormalised(m_, eps_, D_, r) - log_z_; }
double Distribution::pdf(double r) const { return r > 0 ? std::exp(log_pdf(r)) : 0.0; }

double Distribution::cdf(double r) const {
  if (r <= r_lo_) return 0.0;
  if (r >= r_hi_) return 1.0;
  QuadratureTerm c{m_, eps_, D_, log_z_, 0, 0};
  return std::min(1.0, integrate(c, r_lo_, r));
}

double Distribution::quantile(double p) const {
  if (!(p >= 0 && p <= 1)) throw InputError(fmt::format("quantile: probability {} is not in [0, 1]", p));
  if (p == 0) return r_lo_;
  if (p == 1) return r_hi_;
  // Safeguarded Newton on cdf(r) - p: the bracket [lo, hi] always holds the root, a Newton
  // step (cdf' = pdf) is taken when it stays inside, bisection otherwise.
  double lo = r_lo_, hi = r_hi_;
  double r = mode_;
  for (int it = 0; it < 100; ++it) {
    const double f = cdf(r) - p;
    if (f > 0) hi = r;
    else lo = r;
    const double d = pdf(r);
    double next = (d > 0) ? r - f / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - r) <= 1e-15 * std::max(1.0, r) || hi - lo <= 1e-15 * hi) return next;
    r = next;
  }
  return r;
}

void Distribution::table(int n, std::vector<double>& r, std::vector<double>& p) const {
  r.resize(n);
  p.resize(n);
  for (int i = 0; i < n; ++i) {
    r[i] = r_hi_ * i / (n - 1);
    p[i] = pdf(r[i]);
  }
}

}  // namespace lf::stationary
