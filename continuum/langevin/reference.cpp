#include "continuum/langevin/reference.hpp"

#include <algorithm>
#include <cmath>

namespace lf::langevin {

RadialReference::RadialReference(const Equation& eq) : eq_(eq) {
  eq_.validate();
  if (eq_.model != Model::Linear)
    dist_ = std::make_unique<stationary::Distribution>(to_stationary(eq_.model), eq_.eps, eq_.D);
}
RadialReference::~RadialReference() = default;
RadialReference::RadialReference(RadialReference&&) noexcept = default;

namespace {
double rayleigh_s(const Equation& e) { return e.D / std::fabs(e.eps); }
}  // namespace

double RadialReference::pdf(double r) const {
  if (dist_) return dist_->pdf(r);
  if (r <= 0) return 0.0;
  const double s = rayleigh_s(eq_);
  return 2.0 * r / s * std::exp(-r * r / s);
}
double RadialReference::cdf(double r) const {
  if (r <= 0) return 0.0;
  if (dist_) return dist_->cdf(r);
  return -std::expm1(-r * r / rayleigh_s(eq_));
}
double RadialReference::mode() const { return dist_ ? dist_->mode() : std::sqrt(rayleigh_s(eq_) / 2); }
double RadialReference::mean() const {
  return dist_ ? dist_->mean() : 0.5 * std::sqrt(M_PI * rayleigh_s(eq_));
}
double RadialReference::mean_abs2() const {
  if (!dist_) return rayleigh_s(eq_);
  return dist_->stddev() * dist_->stddev() + dist_->mean() * dist_->mean();
}
double RadialReference::quantile(double p) const {
  if (dist_) return dist_->quantile(p);
  return std::sqrt(-rayleigh_s(eq_) * std::log1p(-p));
}

RadialReference::Sampler RadialReference::sampler(int n) const {
  Sampler s;
  const double hi = quantile(1.0 - 1e-12);
  s.r_.resize(n + 1);
  s.F_.resize(n + 1);
  // Cumulative trapezoid of the pdf, renormalised: monotone by construction.
  double acc = 0.0, prev = pdf(0.0);
  s.r_[0] = 0.0;
  s.F_[0] = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double r = hi * i / n, p = pdf(r);
    acc += 0.5 * (p + prev) * (hi / n);
    prev = p;
    s.r_[i] = r;
    s.F_[i] = acc;
  }
  for (auto& F : s.F_) F /= acc;
  return s;
}

double RadialReference::Sampler::operator()(double u) const {
  const auto it = std::upper_bound(F_.begin(), F_.end(), u);
  if (it == F_.begin()) return r_.front();
  if (it == F_.end()) return r_.back();
  const std::size_t i = static_cast<std::size_t>(it - F_.begin());
  const double f0 = F_[i - 1], f1 = F_[i];
  const double w = f1 > f0 ? (u - f0) / (f1 - f0) : 0.0;
  return r_[i - 1] + w * (r_[i] - r_[i - 1]);
}

}  // namespace lf::langevin
