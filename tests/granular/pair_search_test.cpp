// The pair search (27 cells, candidates gathered and tested without branches) against a
// brute force over all N (N - 1) / 2 pairs, written here separately: at many stops of an
// elastic gas the next pair collision the engine processes is the earliest contact of the
// current straight-line trajectories over all pairs (no gravity, so nothing else can come
// first for a pair). A missed candidate or a wrong contact time fails it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "granular/simulation.hpp"
#include "helpers.hpp"

namespace lf::granular {
namespace {

struct FirstPair : Observer {
  bool armed = false;
  EventInfo first;
  std::string name() const override { return "first pair"; }
  bool wants_events() const override { return true; }
  void on_event(const EventInfo& e, const State&) override {
    if (armed && e.kind == EventKind::Pair) first = e, armed = false;
  }
};

struct Contact {
  double t = std::numeric_limits<double>::infinity();
  int i = -1, j = -1;
};

// Earliest contact over all pairs of a periodic cube of edge L (minimum image: the contacts
// looked for are far closer than L / 2).
Contact brute_force(const Sample& s, double L) {
  Contact best;
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::size_t j = i + 1; j < s.n; ++j) {
      double r[3] = {s.x[i] - s.x[j], s.y[i] - s.y[j], s.z[i] - s.z[j]};
      const double w[3] = {s.vx[i] - s.vx[j], s.vy[i] - s.vy[j], s.vz[i] - s.vz[j]};
      for (double& c : r) c -= L * std::round(c / L);
      const double b = r[0] * w[0] + r[1] * w[1] + r[2] * w[2];
      if (b >= 0) continue;
      const double ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
      const double c = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] - 1.0;
      const double disc = b * b - ww * c;
      if (disc < 0) continue;
      const double tau = (-b - std::sqrt(disc)) / ww;  // the smaller root, written plainly
      if (s.t + tau < best.t) best = {s.t + tau, static_cast<int>(i), static_cast<int>(j)};
    }
  return best;
}

TEST(PairSearch, NextCollisionIsTheEarliestContactOverAllPairs) {
  for (double phi : {0.1, 0.3}) {
    Simulation sim(test::gas(400, phi));
    FirstPair obs;
    sim.attach(obs);
    const double L = sim.box().lx;
    for (int stop = 1; stop <= 60; ++stop) {
      sim.run_until(0.05 * stop);
      const Contact want = brute_force(sim.sample(), L);
      ASSERT_LT(want.t, sim.time() + 1.0) << "phi " << phi << ", stop " << stop;
      obs.armed = true;
      sim.run_until(want.t + 1e-6);
      ASSERT_FALSE(obs.armed) << "no pair collision by the brute-force time, phi " << phi;
      EXPECT_NEAR(obs.first.t, want.t, 1e-9 * (1.0 + want.t)) << "phi " << phi << ", stop " << stop;
      const int a = std::min(obs.first.i, obs.first.j), b = std::max(obs.first.i, obs.first.j);
      EXPECT_EQ(a, want.i) << "phi " << phi << ", stop " << stop;
      EXPECT_EQ(b, want.j) << "phi " << phi << ", stop " << stop;
    }
  }
}

}  // namespace
}  // namespace lf::granular
