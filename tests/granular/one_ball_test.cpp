// One ball: on a static floor the bounce times and heights are analytic; with r < 1 and
// t_c = 0 the bounces pile up (inelastic collapse at a finite time, which the engine
// detects), with t_c > 0 it goes on; on a vibrated floor the impact times agree with an
// independent root search of the gap.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "granular/simulation.hpp"
#include "helpers.hpp"

namespace lf::granular {
namespace {

struct Bounces : Observer {
  std::vector<double> t, z, vz;
  std::string name() const override { return "bounces"; }
  bool wants_events() const override { return true; }
  void on_event(const EventInfo& e, const State& s) override {
    if (e.kind != EventKind::Floor) return;
    t.push_back(e.t);
    z.push_back(s.p[e.i].z);
    vz.push_back(s.p[e.i].vz);
  }
};

Scene one_ball(const std::string& drive, double r, double tc, double spacing = 5.0,
               double omega = 33.0) {
  return test::scene({"drive.omega=" + std::to_string(omega), "box.lx=1.0", "box.ly=1.0", "particles.n=1", "particles.temperature=0.0",
                      "particles.jitter=0.0", "drive.kind=\"" + drive + "\"",
                      "particles.restitution=" + std::to_string(r),
                      "particles.tc=" + std::to_string(tc),
                      "particles.lattice_spacing=" + std::to_string(spacing)});
}

TEST(OneBall, StaticFloorBouncesAreAnalytic) {
  const double r = 0.9;
  Simulation sim(one_ball("none", r, 0.0));
  sim.set_checking(true, 0.1);
  Bounces b;
  sim.attach(b);
  const double z0 = sim.sample().z[0];
  const double h0 = z0 - 0.5;
  sim.run_until(30.0);  // before the collapse at 19 sqrt(2 h0) = 38.5
  ASSERT_GE(b.t.size(), 10u);
  const double v1 = std::sqrt(2.0 * h0);  // g = 1
  double tk = std::sqrt(2.0 * h0), vk = v1;
  for (std::size_t k = 0; k < 10; ++k) {
    vk = (k == 0 ? v1 : vk) * r;  // speed after bounce k
    EXPECT_NEAR(b.t[k], tk, 1e-12 * (1 + tk)) << "bounce " << k;
    EXPECT_NEAR(b.vz[k], vk, 1e-12) << "bounce " << k;
    // apex of the following flight: 0.5 + v^2 / (2 g)
    EXPECT_NEAR(b.z[k] + 0.5 * b.vz[k] * b.vz[k], 0.5 + 0.5 * vk * vk, 1e-12);
    tk += 2.0 * vk;
  }
  EXPECT_NEAR(sim.energy().residual(), 0.0, 1e-12);
}

TEST(OneBall, InelasticCollapseWithoutTcIsDetected) {
  const double r = 0.8;
  Simulation sim(one_ball("none", r, 0.0));
  const double h0 = sim.sample().z[0] - 0.5;
  const double v1 = std::sqrt(2.0 * h0);
  const double t_inf = std::sqrt(2.0 * h0) + 2.0 * v1 * r / (1.0 - r);  // geometric series
  try {
    sim.run_until(t_inf + 10.0);
    FAIL() << "no collapse detected";
  } catch (const CollapseError& e) {
    EXPECT_NEAR(e.time, t_inf, 1e-6 * t_inf);
    EXPECT_EQ(e.particle, 0);
    EXPECT_NE(std::string(e.what()).find("collapse"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("particles.tc"), std::string::npos);
  }
}

TEST(OneBall, TcModelPreventsCollapse) {
  const double r = 0.8, tc = 1e-4;
  Simulation sim(one_ball("none", r, tc));
  sim.set_checking(true, 0.05);
  const double h0 = sim.sample().z[0] - 0.5;
  const double t_inf = std::sqrt(2.0 * h0) * (1 + 2.0 * r / (1.0 - r));
  EXPECT_NO_THROW(sim.run_until(t_inf + 1.0));
  EXPECT_DOUBLE_EQ(sim.time(), t_inf + 1.0);
  // it keeps bouncing (elastic micro-bounces shorter than t_c), above the floor
  EXPECT_GT(sim.events().of(EventKind::Floor), 1000u);
  EXPECT_GE(sim.sample().z[0], 0.5 - 1e-9);
}


void vibrated_ball(const std::string& drive) {
  const double r = 0.9;
  // a gentle drive (A omega^2 = 4.9 g) so that the ball bounces often and low
  Simulation sim(one_ball(drive, r, 0.0, 3.0, 7.0));
  sim.set_checking(true, 0.05);
  Bounces b;
  sim.attach(b);
  sim.run_until(40.0);
  ASSERT_GE(b.t.size(), 8u);
  for (std::size_t k = 0; k + 1 < b.t.size(); ++k) {
    const double t0 = b.t[k], z0 = b.z[k], v0 = b.vz[k];
    auto gap = [&](double t) {
      const double s = t - t0;
      return z0 + v0 * s - 0.5 * s * s - 0.5 - sim.floor_z(t);
    };
    // start the scan just after the bounce (the gap is 0 there)
    const double start = t0 + 1e-5;
    ASSERT_GT(gap(start), 0.0);
    const double expect = test::brute_contact(gap, start, 10.0);
    EXPECT_NEAR(b.t[k + 1], expect, 1e-9) << drive << " bounce " << k;
    // the collision rule with the floor's velocity
    const double before = v0 - (b.t[k + 1] - t0);
    const double uf = sim.floor_vz(b.t[k + 1]);
    EXPECT_NEAR(b.vz[k + 1], uf - r * (before - uf), 1e-9);
  }
}

TEST(OneBall, VibratedBiParabolicImpactsAgreeWithRootSearch) { vibrated_ball("biparabolic"); }
TEST(OneBall, VibratedSineImpactsAgreeWithRootSearch) { vibrated_ball("sine"); }

}  // namespace
}  // namespace lf::granular
