#include "fitting/power_law.hpp"

#include <cmath>

#include <gsl/gsl_fit.h>

#include "common/error.hpp"

namespace lf::fitting {

double PowerLaw::operator()(double eps) const { return c * std::pow(std::abs(eps), -xi); }

PowerLaw fit_power_law(const std::vector<double>& eps, const std::vector<double>& y,
                       const std::vector<double>& y_err) {
  std::vector<double> lx, ly, w;
  const bool weighted = !y_err.empty();
  for (std::size_t i = 0; i < eps.size(); ++i) {
    if (!std::isfinite(eps[i]) || eps[i] == 0 || !std::isfinite(y[i]) || y[i] <= 0) continue;
    if (weighted && (!std::isfinite(y_err[i]) || y_err[i] <= 0)) continue;
    lx.push_back(std::log(std::abs(eps[i])));
    ly.push_back(std::log(y[i]));
    if (weighted) w.push_back(1.0 / std::pow(y_err[i] / y[i], 2));
  }
  if (lx.size() < 3)
    throw InputError("power-law fit: " + std::to_string(lx.size()) +
                     " usable point(s) (finite, positive, eps != 0): need at least 3");
  double c0, c1, c00, c01, c11, chi2;
  if (weighted)
    gsl_fit_wlinear(lx.data(), 1, w.data(), 1, ly.data(), 1, lx.size(), &c0, &c1, &c00, &c01,
                    &c11, &chi2);
  else
    gsl_fit_linear(lx.data(), 1, ly.data(), 1, lx.size(), &c0, &c1, &c00, &c01, &c11, &chi2);
  PowerLaw p;
  p.xi = -c1;
  p.xi_err = std::sqrt(c11);
  p.c = std::exp(c0);
  p.n = lx.size();
  p.chi2 = chi2;
  return p;
}

}  // namespace lf::fitting
