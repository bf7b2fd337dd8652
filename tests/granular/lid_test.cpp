// One ball between a static floor and a lid (box.z_boundary = "lid"): its flights are
// parabolas, so the times and speeds of its hits on the lid and on the floor follow in
// closed form, with the lid's restitution at the lid and the floor's at the floor.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "granular/simulation.hpp"
#include "helpers.hpp"

namespace lf::granular {
namespace {

struct Hits : Observer {
  struct Hit {
    EventKind kind;
    double t, vz;
  };
  std::vector<Hit> hits;
  std::string name() const override { return "hits"; }
  bool wants_events() const override { return true; }
  void on_event(const EventInfo& e, const State& s) override {
    if (e.kind == EventKind::Floor || e.kind == EventKind::WallZ)
      hits.push_back({e.kind, e.t, s.p[e.i].vz});
  }
};

void expect_analytic_bounces(double r_lid, double r_floor) {
  const double H = 4.0, top = H - 0.5, z0 = 2.0, v0 = 3.0;  // centre between 0.5 and 3.5
  Simulation sim(test::scene(
      {"box.lx=1.0", "box.ly=1.0", "particles.n=1", "drive.kind=\"none\"", "particles.tc=0.0",
       "box.z_boundary=\"lid\"", "box.lid_height=" + std::to_string(H),
       "box.lid_restitution=" + std::to_string(r_lid),
       "floor.restitution=" + std::to_string(r_floor)}));
  sim.place({{0.5, 0.5, z0, 0.0, 0.0, v0}});
  sim.set_checking(true, 0.05);
  Hits h;
  sim.attach(h);
  sim.run_until(12.0);
  // the flights one by one (g = 1): from (t, z, v), up to the lid if it gets there, else
  // down to the floor
  double t = 0, z = z0, v = v0;
  std::size_t k = 0, lid_hits = 0;
  for (; k < h.hits.size() && k < 12; ++k) {
    double tau, v_in;
    EventKind kind;
    if (v > 0 && 0.5 * v * v > top - z) {  // reaches the lid
      tau = v - std::sqrt(v * v - 2.0 * (top - z));
      v_in = v - tau;
      kind = EventKind::WallZ;
      z = top, v = -r_lid * v_in;
      ++lid_hits;
    } else {  // z - 0.5 + v tau - tau^2 / 2 = 0
      tau = v + std::sqrt(v * v + 2.0 * (z - 0.5));
      v_in = v - tau;
      kind = EventKind::Floor;
      z = 0.5, v = -r_floor * v_in;
    }
    t += tau;
    ASSERT_EQ(h.hits[k].kind, kind) << "hit " << k << " at t = " << t;
    EXPECT_NEAR(h.hits[k].t, t, 1e-11 * (1 + t)) << "hit " << k;
    EXPECT_NEAR(h.hits[k].vz, v, 1e-11) << "hit " << k;
  }
  EXPECT_GE(k, 6u);
  EXPECT_GE(lid_hits, 2u);
  std::size_t lid_events = 0;
  for (const auto& x : h.hits) lid_events += x.kind == EventKind::WallZ;
  EXPECT_EQ(sim.events().of(EventKind::WallZ), lid_events);
  EXPECT_NEAR(sim.energy().residual(), 0.0, 1e-12);
}

TEST(Lid, ElasticBouncesAreAnalytic) { expect_analytic_bounces(1.0, 1.0); }
TEST(Lid, DissipativeLidBouncesAreAnalytic) { expect_analytic_bounces(0.8, 0.95); }

TEST(Lid, BelowTheLidIsChecked) {
  Simulation sim(test::scene({"box.lx=1.0", "box.ly=1.0", "particles.n=1", "drive.kind=\"none\"",
                              "box.z_boundary=\"lid\"", "box.lid_height=4.0"}));
  sim.place({{0.5, 0.5, 3.7, 0.0, 0.0, 0.0}});
  try {
    sim.check();
    FAIL() << "a sphere through the lid passed the check";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("sphere 0 outside the z boundary (lid)"), std::string::npos)
        << e.what();
  }
}

TEST(Lid, HeightMustLeaveRoomForASphere) {
  EXPECT_THROW(Simulation(test::scene({"box.z_boundary=\"lid\"", "box.lid_height=0.0"})), InputError);
  // the bed's initial lattice must fit under the lid
  EXPECT_THROW(Simulation(test::scene({"box.z_boundary=\"lid\"", "box.lid_height=3.0"})), InputError);
}

}  // namespace
}  // namespace lf::granular
