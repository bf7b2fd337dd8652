#include "fitting/selection.hpp"

#include <algorithm>
#include <cmath>

namespace lf::fitting {

namespace {
double minus_two_log_l(double chi2, std::size_t n, bool weighted) {
  if (weighted) return chi2;
  const double rss = std::max(chi2, 1e-300);  // a perfect fit must not give -inf
  return static_cast<double>(n) * std::log(rss / static_cast<double>(n));
}
}  // namespace

double aic(double chi2, int k, std::size_t n, bool weighted) {
  return minus_two_log_l(chi2, n, weighted) + 2.0 * k;
}

double bic(double chi2, int k, std::size_t n, bool weighted) {
  return minus_two_log_l(chi2, n, weighted) + k * std::log(static_cast<double>(n));
}

std::string preferred(const std::vector<Candidate>& c) {
  if (c.empty()) return "";
  const Candidate* best = &c[0];
  for (const auto& x : c)
    if (x.aic < best->aic || (x.aic == best->aic && x.bic < best->bic)) best = &x;
  return best->name;
}

}  // namespace lf::fitting
