#include "fitting/report/ps_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "common/histogram.hpp"

namespace lf::fitting::report {

namespace {
void check(std::span<const double> edges, std::span<const double> density) {
  if (edges.size() < 2 || edges.size() != density.size() + 1)
    throw std::invalid_argument("histogram: edges must number one more than densities (and at least 2)");
}

// The CDF of a histogram whose mass is uniform inside each bin, at x.
double histogram_cdf(std::span<const double> edges, std::span<const double> density, double scale, double x) {
  double F = 0;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const double lo = scale * edges[i], hi = scale * edges[i + 1];
    if (x <= lo) break;
    const double m = density[i] * (edges[i + 1] - edges[i]);
    F += x >= hi ? m : m * (x - lo) / (hi - lo);
  }
  return F;
}

template <class Cdf>
double l1_against(std::span<const double> edges, std::span<const double> density, Cdf cdf) {
  double l1 = 0, inside = 0;
  double F0 = cdf(edges[0]);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const double F1 = cdf(edges[i + 1]);
    const double q = F1 - F0;
    l1 += std::abs(density[i] * (edges[i + 1] - edges[i]) - q);
    inside += q;
    F0 = F1;
  }
  return l1 + std::max(0.0, 1.0 - inside);
}
}  // namespace

double l1_to_distribution(std::span<const double> edges, std::span<const double> density,
                          const stationary::Distribution& P, double scale) {
  check(edges, density);
  return l1_against(edges, density, [&](double a) { return a <= 0 ? 0.0 : P.cdf(a / scale); });
}

double l1_between(std::span<const double> edges_a, std::span<const double> density_a,
                  std::span<const double> edges_b, std::span<const double> density_b, double scale_b) {
  check(edges_a, density_a);
  check(edges_b, density_b);
  // b's total mass may fall short of 1 (samples outside its range): normalise to what it holds
  double mb = 0;
  for (std::size_t i = 0; i < density_b.size(); ++i) mb += density_b[i] * (edges_b[i + 1] - edges_b[i]);
  if (!(mb > 0)) return std::numeric_limits<double>::quiet_NaN();
  return l1_against(edges_a, density_a,
                    [&](double a) { return histogram_cdf(edges_b, density_b, scale_b, a) / mb; });
}

double l1_noise_floor(std::span<const double> edges, std::span<const double> density, double n_eff) {
  check(edges, density);
  std::vector<double> m(density.size());
  for (std::size_t i = 0; i < density.size(); ++i) m[i] = std::clamp(density[i] * (edges[i + 1] - edges[i]), 0.0, 1.0);
  return lf::l1_noise_floor(m, n_eff);
}

double histogram_mean(std::span<const double> edges, std::span<const double> density) {
  check(edges, density);
  double mass = 0, first = 0;
  for (std::size_t i = 0; i < density.size(); ++i) {
    const double m = density[i] * (edges[i + 1] - edges[i]);
    mass += m;
    first += m * 0.5 * (edges[i] + edges[i + 1]);
  }
  return mass > 0 ? first / mass : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace lf::fitting::report
