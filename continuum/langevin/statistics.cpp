#include "continuum/langevin/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace lf::langevin {

namespace {
std::vector<double> bin_probabilities(const std::vector<double>& edges, const RadialReference& ref) {
  std::vector<double> F(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i) F[i] = ref.cdf(edges[i]);
  return F;
}
}  // namespace

double l1_to_exact(const std::vector<std::int64_t>& counts, std::int64_t below, std::int64_t above,
                   const std::vector<double>& edges, const RadialReference& ref) {
  const std::vector<double> F = bin_probabilities(edges, ref);
  double n = static_cast<double>(below + above);
  for (auto c : counts) n += static_cast<double>(c);
  if (n <= 0) return std::numeric_limits<double>::quiet_NaN();
  double l1 = std::fabs(below / n - F.front()) + std::fabs(above / n - (1.0 - F.back()));
  for (std::size_t i = 0; i < counts.size(); ++i) l1 += std::fabs(counts[i] / n - (F[i + 1] - F[i]));
  return l1;
}

double l1_noise_floor(const std::vector<double>& edges, const RadialReference& ref, double n_eff) {
  const std::vector<double> F = bin_probabilities(edges, ref);
  std::vector<double> p{F.front(), 1.0 - F.back()};  // the mass below and above the bins
  for (std::size_t i = 0; i + 1 < F.size(); ++i) p.push_back(F[i + 1] - F[i]);
  return lf::l1_noise_floor(p, n_eff);
}

double kde_mode(const std::vector<std::int64_t>& fine, double lo, double hi) {
  const int n = static_cast<int>(fine.size());
  const double w = (hi - lo) / n;
  double N = 0, s1 = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = lo + (i + 0.5) * w;
    N += fine[i];
    s1 += fine[i] * x;
    s2 += fine[i] * x * x;
  }
  if (N < 2) return std::numeric_limits<double>::quiet_NaN();
  const double mean = s1 / N, sd = std::sqrt(std::max(0.0, s2 / N - mean * mean));
  // Interquartile range from the cumulative counts.
  auto quant = [&](double q) {
    double acc = 0;
    for (int i = 0; i < n; ++i) {
      acc += fine[i];
      if (acc >= q * N) return lo + (i + 0.5) * w;
    }
    return hi;
  };
  const double iqr = quant(0.75) - quant(0.25);
  double spread = sd;
  if (iqr > 0) spread = std::min(sd, iqr / 1.34);
  // n^(-1/7): the rate that balances bias and noise for the mode (the derivative of the
  // density), wider than the n^(-1/5) that is optimal for the density itself.
  const double h = std::max(0.9 * spread * std::pow(N, -1.0 / 7.0), 0.5 * w);
  const int reach = static_cast<int>(std::ceil(4.0 * h / w));
  std::vector<double> kern(2 * reach + 1);
  for (int k = -reach; k <= reach; ++k) kern[k + reach] = std::exp(-0.5 * (k * w / h) * (k * w / h));
  std::vector<double> dens(n, 0.0);
  for (int i = 0; i < n; ++i) {
    if (!fine[i]) continue;
    const int a = std::max(0, i - reach), b = std::min(n - 1, i + reach);
    for (int j = a; j <= b; ++j) dens[j] += fine[i] * kern[j - i + reach];
  }
  const int im = static_cast<int>(std::max_element(dens.begin(), dens.end()) - dens.begin());
  double x = lo + (im + 0.5) * w;
  if (im > 0 && im < n - 1) {
    const double ym = dens[im - 1], y0 = dens[im], yp = dens[im + 1];
    const double den = ym - 2 * y0 + yp;
    if (den < 0) x += 0.5 * w * (ym - yp) / den;
  }
  return x;
}

double autocorrelation_time(const std::vector<std::vector<double>>& series, double dt_sample,
                            bool* window_ok) {
  std::vector<std::vector<double>> z;
  std::size_t len = std::numeric_limits<std::size_t>::max();
  for (const auto& s : series) {
    if (s.size() < 4) continue;
    const double m = std::accumulate(s.begin(), s.end(), 0.0) / s.size();
    std::vector<double> d(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) d[i] = s[i] - m;
    len = std::min(len, d.size());
    z.push_back(std::move(d));
  }
  if (window_ok) *window_ok = false;
  if (z.empty()) return std::numeric_limits<double>::quiet_NaN();
  auto cov = [&](std::size_t k) {
    double acc = 0;
    std::size_t cnt = 0;
    for (const auto& d : z) {
      const std::size_t n = d.size();
      for (std::size_t i = 0; i + k < n; ++i) acc += d[i] * d[i + k];
      cnt += n - k;
    }
    return acc / cnt;
  };
  const double c0 = cov(0);
  if (!(c0 > 0)) return std::numeric_limits<double>::quiet_NaN();
  double tau = 0.5;  // in samples
  const std::size_t kmax = len / 2;  // series are pooled, so half the length still averages many pairs
  for (std::size_t k = 1; k <= kmax; ++k) {
    tau += cov(k) / c0;
    if (static_cast<double>(k) >= 5.0 * tau) {
      if (window_ok) *window_ok = true;
      return std::max(tau, 0.5) * dt_sample;
    }
  }
  return std::max(tau, 0.5) * dt_sample;
}

double phase_l1_to_uniform(const std::vector<std::int64_t>& counts) {
  const double n = static_cast<double>(std::accumulate(counts.begin(), counts.end(), std::int64_t{0}));
  if (n <= 0) return std::numeric_limits<double>::quiet_NaN();
  const double p = 1.0 / counts.size();
  double l1 = 0;
  for (auto c : counts) l1 += std::fabs(c / n - p);
  return l1;
}

}  // namespace lf::langevin
