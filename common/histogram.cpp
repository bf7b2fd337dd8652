#include "common/histogram.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace lf {

std::ptrdiff_t uniform_bin(double v, double lo, double hi, std::size_t bins) {
  if (v < lo) return -1;
  if (v > hi) return static_cast<std::ptrdiff_t>(bins);
  const auto i = static_cast<std::ptrdiff_t>((v - lo) / (hi - lo) * static_cast<double>(bins));
  return std::min(i, static_cast<std::ptrdiff_t>(bins) - 1);  // v == hi: the closed top bin
}

std::vector<double> histogram_density(std::span<const std::int64_t> counts, std::span<const double> edges,
                                      std::int64_t below, std::int64_t above) {
  const double n = static_cast<double>(std::accumulate(counts.begin(), counts.end(), std::int64_t{0}) + below + above);
  std::vector<double> d(counts.size(), 0.0);
  if (n <= 0) return d;
  for (std::size_t i = 0; i < counts.size(); ++i)
    d[i] = static_cast<double>(counts[i]) / (n * (edges[i + 1] - edges[i]));
  return d;
}

double l1_noise_floor(std::span<const double> p, double n_eff) {
  if (!(n_eff > 0)) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (double q : p) s += std::sqrt(2.0 * std::clamp(q * (1.0 - q), 0.0, 0.25) / (std::numbers::pi * n_eff));
  return s;
}

std::int64_t Histogram::total() const {
  return std::accumulate(counts.begin(), counts.end(), std::int64_t{0}) + below + above;
}

std::vector<double> Histogram::centres() const {
  std::vector<double> c;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) c.push_back(0.5 * (edges[i] + edges[i + 1]));
  return c;
}

std::vector<double> Histogram::density() const { return histogram_density(counts, edges, below, above); }

Histogram histogram(std::span<const double> x, double lo, double hi, std::size_t bins) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || bins == 0)
    throw std::invalid_argument("histogram: need finite lo < hi and at least one bin");
  Histogram h;
  h.edges.resize(bins + 1);
  for (std::size_t i = 0; i <= bins; ++i)
    h.edges[i] = i == bins ? hi : lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(bins);
  h.counts.assign(bins, 0);
  for (double v : x) {
    if (std::isnan(v)) continue;
    const auto i = uniform_bin(v, lo, hi, bins);
    if (i < 0) ++h.below;
    else if (i >= static_cast<std::ptrdiff_t>(bins)) ++h.above;
    else ++h.counts[static_cast<std::size_t>(i)];
  }
  return h;
}

Histogram histogram_from_zero(std::span<const double> x, std::size_t bins) {
  double top = 0;
  for (double v : x)
    if (std::isfinite(v)) top = std::max(top, v);
  return histogram(x, 0.0, top > 0 ? top : 1.0, bins);
}

}  // namespace lf
