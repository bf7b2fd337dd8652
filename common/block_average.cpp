#include "common/block_average.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lf {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

MeanError block_mean(std::span<const double> x, std::size_t min_blocks) {
  MeanError r;
  if (x.empty()) return {kNaN, kNaN, 0};
  std::vector<double> b(x.begin(), x.end());
  double sum = 0;
  for (double v : b) sum += v;
  r.mean = sum / static_cast<double>(b.size());
  r.error = kNaN;
  if (min_blocks < 2) min_blocks = 2;
  while (b.size() >= min_blocks) {
    const std::size_t n = b.size();
    double m = 0, s2 = 0;
    for (double v : b) m += v;
    m /= static_cast<double>(n);
    for (double v : b) s2 += (v - m) * (v - m);
    const double err = std::sqrt(s2 / (static_cast<double>(n) * static_cast<double>(n - 1)));
    if (std::isnan(r.error) || err > r.error) {
      r.error = err;
      r.blocks = n;
    }
    for (std::size_t i = 0; i + 1 < n; i += 2) b[i / 2] = 0.5 * (b[i] + b[i + 1]);
    b.resize(n / 2);
  }
  return r;
}

MeanError over_blocks(std::span<const double> v) {
  std::size_t n = 0;
  double m = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      m += x;
      ++n;
    }
  if (n == 0) return {kNaN, kNaN, 0};
  m /= static_cast<double>(n);
  if (n < 2) return {m, kNaN, n};
  double s2 = 0;
  for (double x : v)
    if (std::isfinite(x)) s2 += (x - m) * (x - m);
  return {m, std::sqrt(s2 / static_cast<double>(n - 1) / static_cast<double>(n)), n};
}

double effective_samples(std::span<const double> x) {
  const double n = static_cast<double>(x.size());
  const auto b = block_mean(x);
  if (!(std::isfinite(b.error) && b.error > 0)) return n;
  double var = 0;
  for (double v : x) var += (v - b.mean) * (v - b.mean);
  return std::min(n, var / n / (b.error * b.error));
}

}  // namespace lf
