// The collision rules one at a time, against their closed forms, with the spheres placed
// by hand (Simulation::place):
//  - a pair of equal spheres: v' = v -+ (1 + r)/2 (w.n) n, w the relative velocity and n
//    the unit normal at contact (oblique, and across the periodic seams, where n needs
//    the minimum image);
//  - the TC model for the pair: elastic when either sphere collided less than t_c ago;
//  - dissipative walls: |v_k| = r_w^k |v_0| at the k-th wall hit;
//  - a static floor with floor.restitution != particles.restitution;
//  - the checking mode refusing impossible states, with a message that names the fault.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "granular/simulation.hpp"
#include "helpers.hpp"

namespace lf::granular {
namespace {

using P = Simulation::Placement;

// The spheres' velocities just after each event of one kind.
struct After : Observer {
  explicit After(EventKind k) : kind(k) {}
  EventKind kind;
  struct Hit {
    double t;
    std::int32_t i, j;
    std::array<double, 3> vi, vj;
  };
  std::vector<Hit> hits;
  std::string name() const override { return "after"; }
  bool wants_events() const override { return true; }
  void on_event(const EventInfo& e, const State& s) override {
    if (e.kind != kind) return;
    Hit h{e.t, e.i, e.j, {s.p[e.i].vx, s.p[e.i].vy, s.p[e.i].vz}, {0, 0, 0}};
    if (e.j >= 0) h.vj = {s.p[e.j].vx, s.p[e.j].vy, s.p[e.j].vz};
    hits.push_back(h);
  }
};

// A gravity-free box, periodic along the dimensions named in `pbc` ("xyz", "yz"...),
// walls (x_boundary `xb`) elsewhere; n spheres.
Scene free_box(int n, const std::string& xb, double r, double tc, double L = 10.0,
               double r_w = 0.9) {
  return test::scene({"box.x_boundary=\"" + xb + "\"", "box.y_boundary=\"pbc\"",
                      "box.z_boundary=\"pbc\"", "gravity.g=0.0", "box.lx=" + std::to_string(L),
                      "box.ly=" + std::to_string(L), "box.lz=" + std::to_string(L),
                      "particles.n=" + std::to_string(n), "particles.restitution=" + std::to_string(r),
                      "particles.tc=" + std::to_string(tc), "cells.size=1.0",
                      "box.wall_restitution=" + std::to_string(r_w)});
}

double wrap(double d, double L) { return d - L * std::round(d / L); }

// Places two spheres, finds their contact by brute force (independent of the engine's
// solver), and checks the engine's pair event against the closed-form rule.
void expect_pair_rule(const P& a, const P& b, double r, double L) {
  Simulation sim(free_box(2, "pbc", r, 0.0, L));
  sim.place({a, b});
  sim.set_checking(true, 0.01);
  After pairs(EventKind::Pair);
  sim.attach(pairs);
  auto sep = [&](double t) {
    return std::array<double, 3>{wrap(a.x + a.vx * t - b.x - b.vx * t, L),
                                 wrap(a.y + a.vy * t - b.y - b.vy * t, L),
                                 wrap(a.z + a.vz * t - b.z - b.vz * t, L)};
  };
  auto gap = [&](double t) {
    const auto d = sep(t);
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - 1.0;
  };
  const double tc = test::brute_contact(gap, 0.0, 20.0, 1e-4);
  ASSERT_TRUE(std::isfinite(tc)) << "the test's spheres never touch";
  sim.run_until(tc + 1e-6);
  ASSERT_EQ(pairs.hits.size(), 1u);
  const auto& h = pairs.hits[0];
  EXPECT_NEAR(h.t, tc, 1e-9);
  const auto d = sep(tc);
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const std::array<double, 3> n{d[0] / len, d[1] / len, d[2] / len};  // from b to a
  const std::array<double, 3> va{a.vx, a.vy, a.vz}, vb{b.vx, b.vy, b.vz};
  double wn = 0;
  for (int k = 0; k < 3; ++k) wn += (va[k] - vb[k]) * n[k];
  ASSERT_LT(wn, 0.0);
  // the event's sphere i may be a or b (whichever predicted the pair)
  const bool a_first = h.i == 0;
  for (int k = 0; k < 3; ++k) {
    const double ea = va[k] - 0.5 * (1.0 + r) * wn * n[k];
    const double eb = vb[k] + 0.5 * (1.0 + r) * wn * n[k];
    EXPECT_NEAR(a_first ? h.vi[k] : h.vj[k], ea, 1e-7) << "sphere a, component " << k;
    EXPECT_NEAR(a_first ? h.vj[k] : h.vi[k], eb, 1e-7) << "sphere b, component " << k;
  }
  EXPECT_NEAR(sim.energy().residual(), 0.0, 1e-12);
}

TEST(PairRule, ObliqueInelasticImpact) {
  expect_pair_rule({3.0, 5.0, 5.0, 1.0, 0.2, -0.1}, {5.0, 5.6, 5.3, -0.5, 0.0, 0.1}, 0.7, 10.0);
}

TEST(PairRule, ObliqueImpactAcrossTheXSeam) {
  expect_pair_rule({0.6, 5.0, 5.0, -1.0, 0.3, 0.1}, {9.2, 5.3, 4.9, 0.4, 0.0, 0.0}, 0.6, 10.0);
}

TEST(PairRule, ObliqueImpactAcrossAllThreeSeams) {
  expect_pair_rule({0.5, 0.4, 9.8, -0.5, -0.3, 0.4}, {9.6, 9.7, 0.3, 0.3, 0.2, -0.2}, 0.8, 10.0);
}

// Sphere Y runs into a wall of restitution 0 at t = 0.75 and stops at x = 0.5; sphere X,
// following it at unit speed, hits it at t = 1.75 head on. (The numbers are exact in
// binary, so both spheres predict the pair at the same time and the calendar's tie goes
// to the lower index: with X = 0 the event is X's, Y its partner, whose clock then
// decides; with X = 1 it is the other way round.)
void expect_tc_rule(bool x_first, double tc, bool elastic) {
  const double r = 0.5;
  Simulation sim(free_box(2, "dbc", r, tc, 10.0, 0.0));
  const P X{3.25, 5.0, 5.0, -1.0, 0.0, 0.0}, Y{1.25, 5.0, 5.0, -1.0, 0.0, 0.0};
  sim.place(x_first ? std::vector<P>{X, Y} : std::vector<P>{Y, X});
  After pairs(EventKind::Pair);
  sim.attach(pairs);
  sim.run_until(1.8);
  // (at 1.75 Y is pushed into the wall again and meets X once more: the first hit counts)
  ASSERT_GE(pairs.hits.size(), 1u);
  const auto& h = pairs.hits[0];
  EXPECT_DOUBLE_EQ(h.t, 1.75);
  const std::int32_t ix = x_first ? 0 : 1;
  const auto& vx_of_X = h.i == ix ? h.vi : h.vj;
  const auto& vx_of_Y = h.i == ix ? h.vj : h.vi;
  // w.n = -1: X keeps (1 - r)/2 - 1 ... of its velocity: v_X' = -1 + (1 + r)/2
  const double rr = elastic ? 1.0 : r;
  EXPECT_NEAR(vx_of_X[0], -1.0 + 0.5 * (1.0 + rr), 1e-12)
      << (x_first ? "X = 0" : "X = 1") << ", t_c = " << tc << ", event of sphere " << h.i;
  EXPECT_NEAR(vx_of_Y[0], -0.5 * (1.0 + rr), 1e-12)
      << (x_first ? "X = 0" : "X = 1") << ", t_c = " << tc << ", event of sphere " << h.i;
}

TEST(PairRule, ElasticWhenThePartnerHitAWallLessThanTcBefore) {
  expect_tc_rule(true, 1.5, true);
  expect_tc_rule(false, 1.5, true);
}

TEST(PairRule, InelasticWhenThePartnerHitAWallMoreThanTcBefore) {
  expect_tc_rule(true, 0.5, false);
  expect_tc_rule(false, 0.5, false);
}

TEST(DissipativeWalls, SpeedFallsByRwAtEachHit) {
  const double rw = 0.8, v0 = 1.3, L = 5.0;
  Simulation sim(free_box(1, "dbc", 0.9, 0.0, L, rw));
  sim.place({{2.5, 2.5, 2.5, v0, 0.0, 0.0}});
  sim.set_checking(true, 0.5);
  After walls(EventKind::WallX);
  sim.attach(walls);
  sim.run_until(60.0);
  ASSERT_GE(walls.hits.size(), 8u);
  double t = (L - 0.5 - 2.5) / v0, v = v0;  // first hit at the far wall
  for (std::size_t k = 0; k < 8; ++k) {
    v *= rw;
    EXPECT_NEAR(walls.hits[k].t, t, 1e-10 * (1 + t)) << "hit " << k;
    EXPECT_NEAR(std::abs(walls.hits[k].vi[0]), v, 1e-12) << "hit " << k;
    EXPECT_EQ(walls.hits[k].vi[0] < 0, k % 2 == 0) << "hit " << k;  // away from the wall
    t += (L - 1.0) / v;
  }
  const double e = 0.5 * v0 * v0;  // all of it lost but what is left
  EXPECT_NEAR(sim.energy().dissipated, e - sim.energy().kinetic, 1e-12);
}

TEST(StaticFloor, FloorRestitutionIsNotTheSpheres) {
  const double rp = 0.9, rf = 0.6, z0 = 3.5;
  Simulation sim(test::scene({"box.lx=1.0", "box.ly=1.0", "particles.n=1", "drive.kind=\"none\"",
                              "particles.restitution=" + std::to_string(rp),
                              "floor.restitution=" + std::to_string(rf), "particles.tc=0.0"}));
  sim.place({{0.5, 0.5, z0, 0.0, 0.0, 0.0}});
  After floor(EventKind::Floor);
  sim.attach(floor);
  sim.run_until(8.5);  // before the collapse at v1 (1 + 2 rf / (1 - rf)) = 9.8
  ASSERT_GE(floor.hits.size(), 4u);
  const double v1 = std::sqrt(2.0 * (z0 - 0.5));
  double t = v1, v = v1;
  for (std::size_t k = 0; k < 4; ++k) {
    v *= rf;
    EXPECT_NEAR(floor.hits[k].t, t, 1e-12 * (1 + t)) << "bounce " << k;
    EXPECT_NEAR(floor.hits[k].vi[2], v, 1e-12) << "bounce " << k;
    t += 2.0 * v;
  }
}

// A small bed with walls in x and y and a static floor: a state placed by hand.
Simulation walled_pair(const P& a, const P& b) {
  Simulation sim(test::scene({"box.lx=5.0", "box.ly=5.0", "particles.n=2", "drive.kind=\"none\""}));
  sim.place({a, b});
  return sim;
}

void expect_refused(Simulation& sim, const std::string& words) {
  try {
    sim.check();
    FAIL() << "check() accepted a state with " << words;
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(CheckingMode, AcceptsAPossibleState) {
  Simulation sim = walled_pair({1.0, 1.0, 1.0, 0.1, 0.0, 0.0}, {3.0, 3.0, 2.0, 0.0, 0.2, 0.0});
  EXPECT_NO_THROW(sim.check());
}

TEST(CheckingMode, RefusesOverlap) {
  Simulation sim = walled_pair({2.0, 2.0, 2.0, 0, 0, 0}, {2.6, 2.0, 2.0, 0, 0, 0});
  expect_refused(sim, "spheres 0 and 1 overlap");
}

TEST(CheckingMode, RefusesASphereBelowTheFloor) {
  Simulation sim = walled_pair({2.0, 2.0, 0.3, 0, 0, 0}, {3.5, 3.5, 2.0, 0, 0, 0});
  expect_refused(sim, "sphere 0 below the floor");
}

TEST(CheckingMode, RefusesASphereBeyondAWall) {
  Simulation x = walled_pair({1.0, 1.0, 2.0, 0, 0, 0}, {4.8, 2.0, 2.0, 0, 0, 0});
  expect_refused(x, "sphere 1 outside the x boundary (ebc)");
  Simulation y = walled_pair({1.0, 0.2, 2.0, 0, 0, 0}, {3.0, 2.0, 2.0, 0, 0, 0});
  expect_refused(y, "sphere 0 outside the y boundary (ebc)");
}

TEST(CheckingMode, FiresDuringARun) {
  // two spheres overlapping from the start: the periodic full check stops the run
  Simulation sim = walled_pair({2.0, 2.0, 2.0, 0, 0, 0}, {2.0, 2.0, 2.7, 0, 0, 0});
  sim.set_checking(true, 0.1);
  try {
    sim.run_until(1.0);
    FAIL() << "the checking mode let an overlap run";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lf::granular
