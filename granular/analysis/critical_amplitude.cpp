#include "granular/analysis/critical_amplitude.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace lf::granular::analysis {

std::vector<double> critical_amplitude(std::span<const double> vz, std::size_t nx, double dx, std::size_t t0,
                                       std::size_t t1, double k_c, double omega) {
  if (t1 * nx > vz.size() || t0 >= t1 || !(omega > 0))
    throw std::invalid_argument("critical_amplitude: bad range or omega");
  std::vector<double> mean(nx, 0.0);
  for (std::size_t t = t0; t < t1; ++t)
    for (std::size_t j = 0; j < nx; ++j) mean[j] += vz[t * nx + j];
  for (double& m : mean) m /= static_cast<double>(t1 - t0);
  // the mode's phase factors, once
  std::vector<std::complex<double>> e(nx);
  for (std::size_t j = 0; j < nx; ++j) {
    const double x = (static_cast<double>(j) + 0.5) * dx;
    e[j] = std::polar(1.0, -2.0 * std::numbers::pi * k_c * x);
  }
  std::vector<double> A;
  A.reserve(t1 - t0);
  for (std::size_t t = t0; t < t1; ++t) {
    std::complex<double> w(0.0, 0.0);
    for (std::size_t j = 0; j < nx; ++j) w += (vz[t * nx + j] - mean[j]) * e[j];
    w /= static_cast<double>(nx);
    A.push_back(std::sqrt(3.0) * std::abs(w) / omega);
  }
  return A;
}

Histogram histogram(std::span<const double> x, std::size_t n_bins) {
  Histogram h;
  if (x.empty() || n_bins == 0) return h;
  const double top = *std::max_element(x.begin(), x.end()) * (1.0 + 1e-9) + 1e-300;
  const double w = top / static_cast<double>(n_bins);
  h.edges.resize(n_bins + 1);
  for (std::size_t i = 0; i <= n_bins; ++i) h.edges[i] = w * static_cast<double>(i);
  h.density.assign(n_bins, 0.0);
  for (double v : x) {
    auto i = static_cast<std::size_t>(std::max(0.0, v) / w);
    if (i >= n_bins) i = n_bins - 1;
    h.density[i] += 1.0;
  }
  for (double& d : h.density) d /= static_cast<double>(x.size()) * w;
  return h;
}

}  // namespace lf::granular::analysis
