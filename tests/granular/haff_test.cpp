// Homogeneous cooling of a granular gas (r = 0.95, phi = 0.1, no gravity): Haff's law
// T(t) = T0 / (1 + t/t0)^2 with 1/t0 = (1 - r^2) Gamma0 / 6, Gamma0 the Enskog collision
// frequency at T0, followed until T has fallen tenfold.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "granular/simulation.hpp"
#include "helpers.hpp"

namespace lf::granular {
namespace {

struct Temperature : Observer {
  std::vector<double> t, T;
  std::string name() const override { return "temperature"; }
  double sample_interval() const override { return 1.0; }
  void on_sample(const Sample& s) override {
    double sq = 0;
    for (std::size_t k = 0; k < s.n; ++k) sq += s.vx[k] * s.vx[k] + s.vy[k] * s.vy[k] + s.vz[k] * s.vz[k];
    t.push_back(s.t);
    T.push_back(sq / (3.0 * s.n));  // the total momentum is 0
  }
};

TEST(HomogeneousCooling, FollowsHaffsLawUntilTemperatureFallsTenfold) {
  const double r = 0.95, phi = 0.1;
  Simulation sim(test::gas(2000, phi, r, 3));
  sim.set_checking(true, 5.0);
  Temperature obs;
  sim.attach(obs);
  const double n = 6.0 * phi / std::numbers::pi;
  const double chi = (1.0 - 0.5 * phi) / std::pow(1.0 - phi, 3);
  const double gamma0 = 4.0 * std::sqrt(std::numbers::pi) * n * chi;  // T0 = 1
  const double t0 = 6.0 / ((1.0 - r * r) * gamma0);
  const double t_tenfold = t0 * (std::sqrt(10.0) - 1.0);
  sim.run_until(t_tenfold + 2.0);
  ASSERT_GT(obs.t.size(), 10u);
  double worst = 0;
  for (std::size_t k = 0; k < obs.t.size(); ++k) {
    const double haff = 1.0 / std::pow(1.0 + obs.t[k] / t0, 2);
    worst = std::max(worst, std::abs(obs.T[k] / haff - 1.0));
    EXPECT_NEAR(obs.T[k] / haff, 1.0, 0.05) << "t = " << obs.t[k];
  }
  std::printf("Haff: t0 = %.3f, T(%.1f) = %.4f, worst relative deviation %.4f\n", t0, obs.t.back(),
              obs.T.back(), worst);
  EXPECT_LT(obs.T.back(), 0.1);
  // the energy lost is exactly the energy dissipated
  EXPECT_NEAR(sim.energy().residual(), 0.0, 1e-9 * sim.energy().initial);
}

}  // namespace
}  // namespace lf::granular
