// The report's L1 distances (fitting/report/ps_distance.hpp) against closed forms for
// piecewise-uniform laws, and, for a histogram of n independent samples of P drawn by inverse
// transform, against the binomial law of each bin's count: E|m_hat - m| ~ sqrt(2 m (1 - m) / (pi n)).
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/histogram.hpp"
#include "common/rng.hpp"
#include "continuum/stationary/stationary.hpp"
#include "fitting/report/ps_distance.hpp"

using namespace lf;
using namespace lf::fitting::report;

namespace {
// Inverse-transform sampling of P on a fine table of its CDF (linear between nodes).
struct TableSampler {
  std::vector<double> r, F;
  explicit TableSampler(const stationary::Distribution& P, int nodes = 4000) {
    for (int j = 0; j <= nodes; ++j) {
      r.push_back(P.support_max() * j / nodes);
      F.push_back(P.cdf(r.back()));
    }
  }
  double operator()(double u) const {
    u *= F.back();
    const auto k = static_cast<std::size_t>(std::upper_bound(F.begin(), F.end(), u) - F.begin());
    if (k == 0) return r.front();
    if (k >= F.size()) return r.back();
    return r[k - 1] + (r[k] - r[k - 1]) * (u - F[k - 1]) / (F[k] - F[k - 1]);
  }
};
}  // namespace

TEST(PsDistance, PiecewiseUniformClosedForms) {
  const std::vector<double> a_e{0.0, 0.5, 1.0}, a_d{1.0, 1.0};  // uniform on [0, 1]
  // uniform on [0, 2]: half its mass on [0, 1] (|1 - 1/2| there), the other half outside
  EXPECT_NEAR(l1_between(a_e, a_d, std::vector<double>{0.0, 2.0}, std::vector<double>{0.5}), 1.0, 1e-12);
  // the same law read on half the scale is uniform on [0, 1]: no distance
  EXPECT_NEAR(l1_between(a_e, a_d, std::vector<double>{0.0, 2.0}, std::vector<double>{0.5}, 0.5), 0.0, 1e-12);
  // disjoint supports
  EXPECT_NEAR(l1_between(a_e, a_d, std::vector<double>{2.0, 3.0}, std::vector<double>{1.0}), 2.0, 1e-12);
  // all of b's mass in a's first bin: |1/2 - 1| + |1/2 - 0|
  EXPECT_NEAR(l1_between(a_e, a_d, std::vector<double>{0.0, 0.5}, std::vector<double>{2.0}), 1.0, 1e-12);
  EXPECT_NEAR(histogram_mean(a_e, a_d), 0.5, 1e-12);
}

TEST(PsDistance, SampledHistogramSitsAtTheNoiseFloorAndScalesOut) {
  const stationary::Distribution P(stationary::Model::Quintic, 0.02, 8e-4);
  const int n = 4000, reps = 40;
  const double s = 0.037;  // the samples as a = s r, the law read on that scale
  const TableSampler draw(P);
  Rng rng(11);
  double l1_sum = 0, l1_scaled_sum = 0, floor = 0;
  for (int k = 0; k < reps; ++k) {
    std::vector<double> r(n), a(n);
    for (int i = 0; i < n; ++i) {
      r[i] = draw(rng.uniform());
      a[i] = s * r[i];
    }
    const auto h = histogram(r, 0.0, 1.2 * P.support_max(), 60);
    const auto d = h.density();
    l1_sum += l1_to_distribution(h.edges, d, P);
    const auto hs = histogram(a, 0.0, 1.2 * s * P.support_max(), 60);
    l1_scaled_sum += l1_to_distribution(hs.edges, hs.density(), P, s);
    if (k == 0) {
      // the floor from the law's exact bin masses, not the sample's
      std::vector<double> exact(d.size());
      for (std::size_t i = 0; i < d.size(); ++i)
        exact[i] = (P.cdf(h.edges[i + 1]) - P.cdf(h.edges[i])) / (h.edges[i + 1] - h.edges[i]);
      floor = l1_noise_floor(h.edges, exact, n);
    }
  }
  const double mean = l1_sum / reps;
  EXPECT_NEAR(mean / floor, 1.0, 0.08) << "mean L1 " << mean << " against the binomial expectation " << floor;
  EXPECT_NEAR(l1_scaled_sum / reps / floor, 1.0, 0.08);
  // another law is far above the floor
  const stationary::Distribution Q(stationary::Model::Quintic, 0.05, 8e-4);
  std::vector<double> r(n);
  for (auto& x : r) x = draw(rng.uniform());
  const auto h = histogram(r, 0.0, 1.2 * P.support_max(), 60);
  EXPECT_GT(l1_to_distribution(h.edges, h.density(), Q), 5 * floor);
}
