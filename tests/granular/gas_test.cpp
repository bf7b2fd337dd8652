// The elastic hard-sphere gas in a periodic box: conservation laws, relaxation to Maxwell,
// and the collision frequency against the exact hard-sphere relation with the
// Carnahan-Starling contact value (Enskog): Gamma = 4 sqrt(pi) n d^2 chi sqrt(T/m).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numbers>

#include <gsl/gsl_cdf.h>

#include "common/rng.hpp"
#include "granular/simulation.hpp"
#include "helpers.hpp"

namespace lf::granular {
namespace {

double enskog_frequency(double phi, double T) {
  const double n = 6.0 * phi / std::numbers::pi;
  const double chi = (1.0 - 0.5 * phi) / std::pow(1.0 - phi, 3);
  return 4.0 * std::sqrt(std::numbers::pi) * n * chi * std::sqrt(T);
}

TEST(ElasticGas, ConservesEnergyAndMomentumOverAMillionEvents) {
  Simulation sim(test::gas(1000, 0.3));
  sim.set_checking(true, 0.5);
  const auto p0 = sim.sample();
  double px0 = 0, py0 = 0, pz0 = 0;
  for (std::size_t k = 0; k < p0.n; ++k) px0 += p0.vx[k], py0 += p0.vy[k], pz0 += p0.vz[k];
  const double e0 = sim.energy().kinetic;
  while (sim.events().total() < 1000000) sim.run(1.0);
  const auto p1 = sim.sample();
  double px = 0, py = 0, pz = 0;
  for (std::size_t k = 0; k < p1.n; ++k) px += p1.vx[k], py += p1.vy[k], pz += p1.vz[k];
  EXPECT_NEAR(sim.energy().kinetic, e0, 1e-10 * e0);
  EXPECT_NEAR(px, px0, 1e-10);
  EXPECT_NEAR(py, py0, 1e-10);
  EXPECT_NEAR(pz, pz0, 1e-10);
  EXPECT_EQ(sim.energy().dissipated, 0.0);
}

// Kolmogorov-Smirnov distance of the pooled velocity components from N(0, T).
double ks_from_gaussian(const Sample& s, double T) {
  std::vector<double> v(s.vx.begin(), s.vx.end());
  v.insert(v.end(), s.vy.begin(), s.vy.end());
  v.insert(v.end(), s.vz.begin(), s.vz.end());
  std::sort(v.begin(), v.end());
  double dmax = 0;
  const double nn = static_cast<double>(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double F = gsl_cdf_gaussian_P(v[k], std::sqrt(T));
    dmax = std::max({dmax, std::abs(F - k / nn), std::abs(F - (k + 1) / nn)});
  }
  return dmax;
}

TEST(ElasticGas, MonokineticStartRelaxesToMaxwell) {
  // every sphere at the same speed sqrt(3) in a random direction: each component is then
  // uniform on [-sqrt 3, sqrt 3], far from Gaussian; collisions alone make it Maxwellian
  Simulation sim(test::gas(2000, 0.2, 1.0, 11));
  const Sample s0 = sim.sample();
  std::vector<Simulation::Placement> start(s0.n);
  Rng dir(99, 0);
  for (std::size_t k = 0; k < s0.n; ++k) {
    const double cz = 2.0 * dir.uniform() - 1.0, phi = 2.0 * std::numbers::pi * dir.uniform();
    const double sz = std::sqrt(1.0 - cz * cz), v = std::sqrt(3.0);
    start[k] = {s0.x[k], s0.y[k], s0.z[k], v * sz * std::cos(phi), v * sz * std::sin(phi), v * cz};
  }
  sim.place(start);
  const double T0 = sim.kinetic_temperature();
  const double nn = 3.0 * static_cast<double>(s0.n);
  const double d0 = ks_from_gaussian(sim.sample(), T0);
  // Kolmogorov-Smirnov at the 1% level: D < 1.63 / sqrt(n); the start must fail it
  EXPECT_GT(d0, 1.63 / std::sqrt(nn)) << "the monokinetic start already looks Maxwellian";
  sim.run(20.0);  // ~ 80 collisions per sphere
  const double d1 = ks_from_gaussian(sim.sample(), sim.kinetic_temperature());
  EXPECT_LT(d1, 1.63 / std::sqrt(nn)) << "KS distance " << d1 << " (start " << d0 << ")";
  EXPECT_NEAR(sim.kinetic_temperature(), T0, 1e-9 * T0);  // elastic: T conserved exactly
}

void expect_enskog(double phi, int n, double duration) {
  Simulation sim(test::gas(n, phi, 1.0, 5));
  sim.run(2.0);  // equilibrate the lattice start
  const auto c0 = sim.events().of(EventKind::Pair);
  const double t0 = sim.time();
  sim.run(duration);
  const double pairs = static_cast<double>(sim.events().of(EventKind::Pair) - c0);
  const double gamma = 2.0 * pairs / (n * (sim.time() - t0));
  const double expect = enskog_frequency(phi, 1.0);
  std::printf("phi %.2f: Gamma %.5f, Enskog-CS %.5f, ratio %.4f (%.0f pair collisions)\n", phi,
              gamma, expect, gamma / expect, pairs);
  EXPECT_NEAR(gamma / expect, 1.0, 0.02) << "phi " << phi << ": Gamma " << gamma << " vs " << expect;
}

TEST(ElasticGas, CollisionFrequencyMatchesEnskogAtPhi01) { expect_enskog(0.1, 2000, 100.0); }
TEST(ElasticGas, CollisionFrequencyMatchesEnskogAtPhi03) { expect_enskog(0.3, 2000, 25.0); }

}  // namespace
}  // namespace lf::granular
