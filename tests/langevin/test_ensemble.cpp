// The ensemble engine: thread-count independence, divergence bookkeeping, input checks,
// and the statistics (autocorrelation time, KDE mode, L1) on inputs with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "continuum/langevin/ensemble.hpp"
#include "continuum/langevin/statistics.hpp"

using namespace lf::langevin;

namespace {
EnsembleConfig small(Scheme s, int threads) {
  EnsembleConfig c;
  c.eq = {Model::Quintic, 0.05, 1e-3};
  c.scheme = s;
  c.dt = 0.2;
  c.t_end = 60;
  c.realisations = 3000;  // several blocks
  c.seed = 17;
  c.threads = threads;
  return c;
}
}  // namespace

TEST(Ensemble, SameSeedSameResultForAnyThreadCount) {
  for (Scheme s : {Scheme::EulerMaruyama, Scheme::Split}) {
    const auto a = run_ensemble(small(s, 1));
    const auto b = run_ensemble(small(s, 3));
    EXPECT_EQ(a.counts, b.counts);
    EXPECT_EQ(a.phase_counts, b.phase_counts);
    EXPECT_EQ(a.mean_abs2, b.mean_abs2);  // bit-identical
    EXPECT_EQ(a.trace_mean_abs, b.trace_mean_abs);
    ASSERT_EQ(a.series.size(), b.series.size());
    EXPECT_EQ(a.series[0], b.series[0]);
    auto c = small(s, 1);
    c.seed = 18;
    EXPECT_NE(run_ensemble(c).counts, a.counts);
  }
}

TEST(Ensemble, InterleavingLanesChangesNothing) {
  // Four realisations in lockstep must do exactly what each would do alone (M = 3001 also
  // exercises the remainder that runs one at a time).
  for (Scheme s : {Scheme::Heun, Scheme::Split}) {
    auto c = small(s, 1);
    c.realisations = 3001;
    const auto a = run_ensemble(c);
    c.interleave = false;
    const auto b = run_ensemble(c);
    EXPECT_EQ(a.counts, b.counts);
    EXPECT_EQ(a.mean_abs2, b.mean_abs2);
    EXPECT_EQ(a.series, b.series);
  }
}

TEST(Ensemble, DivergenceIsDetectedAndExcluded) {
  // Quintic Euler-Maruyama from |a| = P_s samples with dt = 40: dt |a|^4 >> 2 for the
  // upper tail, which overshoots and blows up; the tamed and split schemes survive.
  EnsembleConfig c;
  c.eq = {Model::Quintic, 0.1, 1e-3};
  c.dt = 40;
  c.t_end = 4000;
  c.realisations = 2000;
  c.init = Init::Stationary;
  c.scheme = Scheme::EulerMaruyama;
  const auto r = run_ensemble(c);
  ASSERT_GT(r.diverged, 0u);
  EXPECT_TRUE(std::isfinite(r.first_divergence_time));
  EXPECT_GT(r.first_divergence_time, 0.0);
  EXPECT_EQ(std::fmod(r.first_divergence_time, c.dt), 0.0);  // on the step grid
  // Survivors only: every binned sample is finite and the count matches survivors.
  std::int64_t n = r.below + r.above;
  for (auto k : r.counts) n += k;
  EXPECT_EQ(n, r.samples);
  const auto per_real = (r.steps - r.burn_steps) / r.sample_every;
  EXPECT_EQ(r.samples, static_cast<std::int64_t>(c.realisations - r.diverged) * per_real);
  EXPECT_TRUE(r.samples == 0 || std::isfinite(r.mean_abs2));
  for (Scheme s : {Scheme::Tamed, Scheme::Split}) {
    c.scheme = s;
    EXPECT_EQ(run_ensemble(c).diverged, 0u) << name(s);
  }
}

TEST(Ensemble, RejectsBadInput) {
  EnsembleConfig c;
  c.eq = {Model::Cubic, 0.1, -1.0};
  EXPECT_THROW(resolve(c), lf::InputError);
  c.eq = {Model::Linear, 0.1, 1e-3};  // not stationary
  EXPECT_THROW(resolve(c), lf::InputError);
  c.eq = {Model::Cubic, 0.1, 1e-3};
  c.dt = 0;
  EXPECT_THROW(resolve(c), lf::InputError);
  c.dt = 0.1;
  c.t_burn = 200;
  c.t_end = 100;
  EXPECT_THROW(resolve(c), lf::InputError);
  EXPECT_THROW(scheme_from_name("rk4"), lf::InputError);
  EXPECT_THROW(model_from_name("septic"), lf::InputError);
}

TEST(Ensemble, TraceStartsAtTheInitialCondition) {
  auto c = small(Scheme::Split, 1);
  c.init = Init::Mode;
  const auto r = run_ensemble(c);
  EXPECT_EQ(r.trace_t.front(), 0.0);
  EXPECT_NEAR(r.trace_mean_abs.front(), c.eq.mode(), 1e-12);
  EXPECT_NEAR(r.trace_t.back(), c.t_end, c.dt);
}

TEST(Statistics, AutocorrelationTimeOfAR1) {
  // x_k = phi x_{k-1} + noise: tau_int = (1 + phi) / (2 (1 - phi)) samples.
  const double phi = 0.9;
  lf::Rng rng(3, 0);
  std::vector<std::vector<double>> s(8, std::vector<double>(50000));
  for (auto& v : s) {
    double x = 0;
    for (auto& e : v) e = x = phi * x + rng.normal();
  }
  bool ok = false;
  const double tau = autocorrelation_time(s, 0.5, &ok);
  EXPECT_TRUE(ok);
  EXPECT_NEAR(tau / (0.5 * (1 + phi) / (2 * (1 - phi))), 1.0, 0.06);
}

TEST(Statistics, KdeModeOfAKnownDensity) {
  // Gamma(k = 5, theta = 0.1): mode (k - 1) theta = 0.4.
  std::mt19937_64 g(1);
  std::gamma_distribution<double> gam(5.0, 0.1);
  std::vector<std::int64_t> fine(2000, 0);
  const double lo = 0, hi = 2;
  for (int i = 0; i < 1'000'000; ++i) {
    const double x = gam(g);
    if (x < hi) fine[static_cast<int>(x / hi * 2000)]++;
  }
  EXPECT_NEAR(kde_mode(fine, lo, hi), 0.4, 0.01);
}

TEST(Statistics, L1OfExactBinProbabilitiesIsZero) {
  const RadialReference ref(Equation{Model::Cubic, 0.02, 1e-3});
  std::vector<double> edges;
  for (int i = 0; i <= 20; ++i) edges.push_back(0.5 * i / 20);
  const double N = 1e12;
  std::vector<std::int64_t> counts;
  for (int i = 0; i < 20; ++i) counts.push_back(std::llround(N * (ref.cdf(edges[i + 1]) - ref.cdf(edges[i]))));
  const auto above = std::llround(N * (1 - ref.cdf(0.5)));
  EXPECT_LT(l1_to_exact(counts, 0, above, edges, ref), 1e-9);
  const auto d = lf::histogram_density(counts, edges);
  double integral = 0;
  for (int i = 0; i < 20; ++i) integral += d[i] * (edges[i + 1] - edges[i]);
  EXPECT_NEAR(integral, 1.0, 1e-12);
}
